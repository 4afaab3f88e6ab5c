// Oracle "fcl", an inexact cross-check (cross_check.hpp): the mesh goes into an FCL
// BVHModel<OBBRSS> and each cross-check pair is measured with FCL's triangle-triangle distance
// (TriangleDistance::triDistance, which returns 0 for intersecting triangles; details/fcl_backend.hpp).
// FCL "intersects" when that distance is <= 0. A pair where FCL and CGAL's exact verdict differ,
// or where FCL's distance is not finite, is an "oracle_disagreement" (ids {ta, tb}, the 6
// vertices, distance = FCL's distance as the margin), counted in oracle_disagreements: a fault
// of the inexact library, never an engine error.
#pragma once

#include "oracle/cross_check.hpp"
#include "oracle/oracle.hpp"

#include <memory>
#include <vector>

namespace fixdec::oracle {

// Every cross-check pair with FCL's verdict (method "fcl", distance = FCL's distance, 0 when it
// was not finite), for tests and benchmarks.
std::vector<CrossCheckComparison> compare_fcl_with_cgal(const Positions& V, const std::vector<Triangle>& F);

std::unique_ptr<Oracle> make_fcl_oracle();

}  // namespace fixdec::oracle
