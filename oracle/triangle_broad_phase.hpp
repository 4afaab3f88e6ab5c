// The triangle broad phase the exact triangle oracle (cgal) and the cross-checks (fcl, libccd)
// share: every pair of triangles of a mesh whose closed bounding boxes overlap, found with the
// oracles' box grid (aabb_grid.hpp: exact comparisons, touching counts, no pair lost), split by
// whether a triangle has zero area (exact, triangle_is_degenerate): a pair of two
// non-degenerate triangles is judged by the plane filter and the adjacency rule, a pair with a
// zero-area triangle as the segment or point it is, and the cross-checks compare only the former.
#pragma once

#include "core/types.hpp"
#include "oracle/aabb_grid.hpp"
#include "oracle/details/slab_overlap.hpp"
#include "oracle/details/worker_pool.hpp"

#include <cstdint>
#include <vector>

namespace fixdec::oracle {

struct TriangleCandidates {
    std::vector<char> is_degenerate;        // per triangle: 1 when it has zero area
    std::vector<std::uint32_t> degenerate;  // ids of the zero-area triangles, ascending
    // (a < b) pairs whose boxes overlap, each once, in an order that depends only on the input
    // and the thread count:
    std::vector<IndexPair> regular;    // both triangles non-degenerate
    std::vector<IndexPair> collapsed;  // at least one of zero area
    std::uint64_t size() const { return regular.size() + collapsed.size(); }
};

// Buffers kept from one call to the next (the cgal oracle keeps one), so that a caller that runs
// every frame allocates nothing once they have grown; holds no result.
class TriangleBroadPhase {
public:
    // Fills `out` (cleared first), the per-triangle work and the search of the non-degenerate
    // boxes spread over `pool`. V and F must be valid (validate_mesh).
    void find(const Positions& V, const std::vector<Triangle>& F, TriangleCandidates& out,
              WorkerPool& pool = serial_pool());

private:
    std::vector<Aabb> m_triangle_boxes;         // per triangle
    std::vector<Aabb> m_boxes;                  // of the non-degenerate triangles
    std::vector<std::uint32_t> m_box_triangle;  // the triangle of each box
    std::vector<Aabb> m_degenerate_boxes;       // of the zero-area triangles, in `degenerate` order
    std::vector<IndexPair> m_pairs;             // box index pairs of one search
    OverlapFinder m_finder;
    SlabOverlapFinder m_slab_finder;  // the non-degenerate boxes
};

// The box of triangle t.
Aabb triangle_box(const Positions& V, const Triangle& t);

}  // namespace fixdec::oracle
