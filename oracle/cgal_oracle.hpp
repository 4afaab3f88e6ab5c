// Oracle "cgal", the exact triangle-triangle oracle: every pair of triangles of the frame that
// intersect under the adjacency rule (exact_triangle_test.hpp), found by
// find_intersecting_triangles (triangle_intersections.hpp) with CGAL's exact predicates.
#pragma once

#include "oracle/oracle.hpp"

#include <memory>

namespace fixdec::oracle {

// penetrations += intersecting pairs; one "penetration" discrepancy per pair (ids {ta, tb},
// coordinates = the 6 vertices, detail = penetration_detail) and one "degenerate_triangle"
// record per zero-area triangle (ids {t}, its 3 vertices), which is judged in the pair tests all
// the same. The search runs on options.threads threads (the same verdict, records in the same
// order, for every count).
std::unique_ptr<Oracle> make_cgal_oracle(const OracleOptions& options = {});

}  // namespace fixdec::oracle
