// Oracle "libccd", an inexact cross-check (cross_check.hpp): libccd's GJK (ccdGJKIntersect) and
// MPR (ccdMPRIntersect) on each cross-check pair, a triangle given to libccd by its support
// function (the vertex farthest along the direction) and its centroid (details/libccd_backend.hpp).
// Each method that disagrees with CGAL's exact verdict gives one "oracle_disagreement" record (ids
// {ta, tb}, the 6 vertices) with detail "gjk miss" / "mpr miss" (CGAL: intersecting, libccd: not)
// or "gjk false hit" / "mpr false hit" (the reverse), counted in oracle_disagreements. libccd's
// tolerances are absolute (dist_tolerance 1e-6, mpr_tolerance 1e-4 by default), so it misses
// real intersections of small (cloth-scale) triangles: the records show where.
#pragma once

#include "oracle/cross_check.hpp"
#include "oracle/oracle.hpp"

#include <memory>
#include <vector>

namespace fixdec::oracle {

// libccd on one pair of triangles, with libccd's default tolerances.
bool ccd_gjk_intersect(const Vec3 ta[3], const Vec3 tb[3]);
bool ccd_mpr_intersect(const Vec3 ta[3], const Vec3 tb[3]);

// Every cross-check pair with libccd's two verdicts (methods "gjk" then "mpr", distance 0), for
// tests and benchmarks.
std::vector<CrossCheckComparison> compare_ccd_with_cgal(const Positions& V, const std::vector<Triangle>& F);

std::unique_ptr<Oracle> make_ccd_oracle();

}  // namespace fixdec::oracle
