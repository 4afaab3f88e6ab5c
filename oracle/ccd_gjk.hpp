// Oracle "libccd", an inexact cross-check: libccd's GJK (ccdGJKIntersect) and MPR
// (ccdMPRIntersect) on each cross-check pair (cross_check_pairs.hpp), a triangle given to libccd
// by its support function (the vertex farthest along the direction) and its centroid. Each
// method that disagrees with CGAL's exact verdict gives one "oracle_disagreement" record (ids
// {ta, tb}, the 6 vertices) with detail "gjk miss" / "mpr miss" (CGAL: intersecting, libccd: not)
// or "gjk false hit" / "mpr false hit" (the reverse), counted in oracle_disagreements. libccd's
// tolerances are absolute (dist_tolerance 1e-6, mpr_tolerance 1e-4 by default), so it misses
// real intersections of small (cloth-scale) triangles: the records show where.
#pragma once

#include "oracle/oracle.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace fixdec::oracle {

struct CcdComparison {
    std::uint32_t a = 0, b = 0;
    bool cgal_intersect = false;
    bool gjk_intersect = false;
    bool mpr_intersect = false;
};

// libccd on one pair of triangles, with libccd's default tolerances.
bool ccd_gjk_intersect(const Vec3 ta[3], const Vec3 tb[3]);
bool ccd_mpr_intersect(const Vec3 ta[3], const Vec3 tb[3]);

// Every cross-check pair with the three verdicts (for tests and benchmarks).
std::vector<CcdComparison> compare_ccd_with_cgal(const Positions& V, const std::vector<Triangle>& F);

std::unique_ptr<Oracle> make_ccd_oracle();

}  // namespace fixdec::oracle
