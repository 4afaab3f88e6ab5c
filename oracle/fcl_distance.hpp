// Oracle "fcl", an inexact cross-check: the mesh goes into an FCL BVHModel<OBBRSS> and each
// cross-check pair (cross_check_pairs.hpp) is measured with FCL's triangle-triangle distance
// (TriangleDistance::triDistance, which returns 0 for intersecting triangles). FCL "intersects"
// when that distance is <= 0. A pair where FCL and CGAL's exact verdict differ is an
// "oracle_disagreement" (ids {ta, tb}, the 6 vertices, distance = FCL's distance as the margin),
// counted in oracle_disagreements: a fault of the inexact library, never an engine error.
#pragma once

#include "oracle/oracle.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace fixdec::oracle {

struct FclComparison {
    std::uint32_t a = 0, b = 0;
    bool cgal_intersect = false;
    double fcl_distance = 0.0;  // 0 when FCL returned a non-finite value (fcl_finite false)
    bool fcl_finite = true;
};

// Every cross-check pair with both verdicts (for tests and benchmarks).
std::vector<FclComparison> compare_fcl_with_cgal(const Positions& V, const std::vector<Triangle>& F);

std::unique_ptr<Oracle> make_fcl_oracle();

}  // namespace fixdec::oracle
