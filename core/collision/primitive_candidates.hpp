// The primitives and candidate pairs of the primitive broad phases (core/collision/
// primitive_broadphase.hpp): a mesh's edges, vertex-face and edge-edge candidates, and the
// axis-aligned boxes they are found from.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <vector>

namespace fixdec {

struct Edge {
    std::uint32_t a = 0, b = 0;  // a < b
    friend auto operator<=>(const Edge&, const Edge&) = default;
};

// The unique edges of a triangle list, sorted; a triangle's repeated vertex gives no edge.
std::vector<Edge> mesh_edges(const std::vector<Triangle>& triangles);

// The two kinds of primitive pair; corners in this order: vertex-face (p, a, b, c), edge-edge
// (a0, a1, b0, b1).
enum class PrimitivePair : std::uint8_t { vertex_face, edge_edge };

struct VertexFaceCandidate {
    std::uint32_t v = 0, f = 0;  // vertex id, triangle index
    friend auto operator<=>(const VertexFaceCandidate&, const VertexFaceCandidate&) = default;
};
struct EdgeEdgeCandidate {
    std::uint32_t e0 = 0, e1 = 0;  // edge indices, e0 < e1
    friend auto operator<=>(const EdgeEdgeCandidate&, const EdgeEdgeCandidate&) = default;
};

// A closed axis-aligned box; two boxes overlap when they share a point (exact comparisons; a
// NaN coordinate overlaps nothing).
struct PrimitiveBox {
    Vec3 lo, hi;
};

inline bool boxes_overlap(const PrimitiveBox& p, const PrimitiveBox& q)
{
    return p.lo.x() <= q.hi.x() && q.lo.x() <= p.hi.x() && p.lo.y() <= q.hi.y() && q.lo.y() <= p.hi.y() &&
           p.lo.z() <= q.hi.z() && q.lo.z() <= p.hi.z();
}

}  // namespace fixdec
