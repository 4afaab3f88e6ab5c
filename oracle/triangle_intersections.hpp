// Every pair of triangles of a mesh that intersect under the adjacency rule
// (exact_triangle_test.hpp), zero-area triangles included as the segments or points they are:
// the search behind the cgal oracle and `fixdec certify`. The candidates come from the shared
// triangle broad phase (triangle_broad_phase.hpp); every pair of two non-degenerate triangles
// passes the semi-static plane filter (details/plane_filter.hpp) first, which only ever
// certifies "does not count"; every other pair is decided by the rule with CGAL's exact
// predicates.
#pragma once

#include "core/types.hpp"
#include "oracle/adjacency.hpp"
#include "oracle/details/plane_filter.hpp"
#include "oracle/triangle_broad_phase.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace fixdec::oracle {

struct TriTriResult {
    // Intersecting pairs (a < b), sorted ascending, and each pair's adjacency class.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<Adjacency> adjacency;
    AdjacencyCounts by_adjacency;
    std::uint64_t degenerate_triangles = 0;
    std::vector<std::uint32_t> degenerate;  // ids of the zero-area triangles, ascending
    std::uint64_t candidate_pairs = 0;      // pairs whose boxes overlap (broad-phase output)
};

// Buffers find_intersecting_triangles reuses from one call to the next (the cgal oracle keeps
// one); holds no result.
struct TriTriWorkspace {
    std::vector<FilteredPlane> planes;  // per triangle (unused for degenerate ones)
    std::vector<char> hit;              // per regular candidate: 1 when the pair counts
    std::vector<std::size_t> offsets;   // per chunk of candidates: where its hits go
    std::vector<std::pair<std::uint32_t, std::uint32_t>> sort_tmp;
    TriangleCandidates candidates;
    TriangleBroadPhase broad_phase;
};

// Throws InputError when a triangle indexes past V or a coordinate is not finite.
TriTriResult find_intersecting_triangles(const Positions& V, const std::vector<Triangle>& F);
// The work (broad phase, planes, pair tests) spread over `pool`: the same result for every
// thread count.
TriTriResult find_intersecting_triangles(const Positions& V, const std::vector<Triangle>& F, TriTriWorkspace& work,
                                         WorkerPool& pool = serial_pool());

}  // namespace fixdec::oracle
