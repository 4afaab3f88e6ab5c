// The obvious exact pipeline for a mesh's intersecting triangle pairs, kept as the reference the
// cgal oracle (find_intersecting_triangles) is tested and benchmarked against: the triangles in
// CGAL's Exact_predicates_exact_constructions_kernel, CGAL::box_self_intersection_d with its
// default settings over their bounding boxes, and per box pair the same adjacency rule
// (details/adjacency_rule.hpp) with that kernel, zero-area triangles included as the segments or points
// they are, as the oracle does.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace fixdec::oracle {

struct ReferenceIntersections {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (a < b), sorted ascending
    std::vector<std::uint32_t> degenerate;                       // zero-area triangles, ascending
};

// Throws InputError when a triangle indexes past V or a coordinate is not finite.
ReferenceIntersections reference_self_intersections(const Positions& V, const std::vector<Triangle>& F);

}  // namespace fixdec::oracle
