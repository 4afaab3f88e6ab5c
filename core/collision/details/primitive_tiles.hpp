// The FixDeC cull of the primitive broad phase (core/collision/primitive_broadphase.hpp,
// PrimitiveCull::tiles): the seed's fixed clusters over patches of cloth, for triangles, edges and
// vertices instead of particles.
//
// Tiles. Fixed for a mesh: triangles are grouped into patches of up to kTileTriangles by growing
// each patch breadth-first over triangles that share a vertex (seeds in index order); each edge
// belongs to the tile of the lowest-index triangle holding it, each vertex to the tile of the
// lowest-index triangle holding it, and vertices of no triangle to tiles of their own (runs of
// consecutive ids). So every primitive is in exactly one tile, and every pair of primitives in
// exactly one tile pair (a tile with itself, or two tiles once).
//
// Spheres and boxes, measured each call from the boxes of the members: a tile's box is the union
// of its members' boxes, its centre c the middle of that box, and its radius R the largest
// distance from c to a corner of a member box (each member box lies in the ball), rounded up.
// Soundness: two primitive boxes that overlap share a point, which lies in both tiles' balls and
// boxes, so their tiles' boxes overlap and |ca - cb| <= Ra + Rb; and a primitive box overlapping a
// member of tile B overlaps B's box and comes within R_B of c_B. Tile pairs are kept when their
// boxes overlap (a sweep over the boxes' low x) and their spheres do; in each kept pair, each
// side's primitives are filtered against the other tile's box and sphere, and the survivors are
// tested box against box, exactly as the grid does: in floats first, four boxes a step
// (box_lanes.hpp: a float test that rejects is exact), the doubles deciding those that pass.
// Every sphere test that rejects is widened by 2^-30 relative (the rounding of the distances is
// far below that), so no overlapping pair is lost. A tile with a non-finite box or a radius above
// 2^500 (a NaN or flung vertex) is `wide`: paired with every tile and filtering nothing, so a
// non-finite coordinate changes only the cost; the box tests decide those pairs as they would
// elsewhere (a NaN overlaps nothing).
#pragma once

#include "core/collision/details/box_lanes.hpp"
#include "core/collision/primitive_candidates.hpp"

#include <bit>
#include <cstdint>
#include <vector>

namespace fixdec::primitive_details {

inline constexpr std::uint32_t kTileTriangles = 32;

class PrimitiveTiles {
public:
    PrimitiveTiles(const std::vector<Triangle>& triangles, const std::vector<Edge>& edges, std::uint32_t vertices,
                   std::uint32_t tile_triangles = kTileTriangles);

    // Appends to vf and ee every vertex-face pair (vertex not a corner of the face) and edge-edge
    // pair (no shared vertex, e0 < e1) whose boxes overlap, each once, in no particular order.
    void find(const std::vector<PrimitiveBox>& vbox, const std::vector<PrimitiveBox>& ebox,
              const std::vector<PrimitiveBox>& tbox, std::vector<VertexFaceCandidate>& vf,
              std::vector<EdgeEdgeCandidate>& ee);

    // After a find() on boxes that have since changed only for members of the `dirty` tiles
    // (is_dirty: one flag per tile, set for exactly those): appends every pair the same find()
    // would append that has a member of a dirty tile, each once, and no other pair. The dirty
    // tiles are measured again; every other tile's sphere, box and float boxes stay as the
    // earlier call measured them, which is why their members' boxes must not have changed.
    void find_partial(const std::vector<std::uint32_t>& dirty, const std::vector<std::uint8_t>& is_dirty,
                      const std::vector<PrimitiveBox>& vbox, const std::vector<PrimitiveBox>& ebox,
                      const std::vector<PrimitiveBox>& tbox, std::vector<VertexFaceCandidate>& vf,
                      std::vector<EdgeEdgeCandidate>& ee);
    // The tile of each vertex, edge and triangle (every primitive is in exactly one).
    std::uint32_t tile_of_vertex(std::uint32_t v) const { return m_tile_of_v[v]; }
    std::uint32_t tile_of_edge(std::uint32_t e) const { return m_tile_of_e[e]; }
    std::uint32_t tile_of_triangle(std::uint32_t f) const { return m_tile_of_t[f]; }

    std::size_t size() const { return m_tiles.size(); }
    std::uint64_t box_tests() const { return m_box_tests; }    // primitive pair box tests, last find
    std::uint64_t tile_pairs() const { return m_tile_pairs; }  // kept tile pairs (self pairs included)

private:
    struct Tile {
        PrimitiveBox box{Vec3::Zero(), Vec3::Zero()};
        FloatBox fbox;  // box in floats (box_lanes.hpp)
        Vec3 c = Vec3::Zero();
        double radius = 0.0;
        bool wide = false;
        std::uint32_t v0 = 0, v1 = 0, e0 = 0, e1 = 0, t0 = 0, t1 = 0;  // member ranges in m_v, m_e, m_t
    };
    // One side's members that pass the other tile's box and sphere, as float boxes with their ids.
    struct Survivors {
        BoxLanes v, e, t;
    };

    // The tile's box and sphere, and its members' float boxes (m_fv, m_fe, m_ft).
    void measure(Tile& tile, const std::vector<PrimitiveBox>& vbox, const std::vector<PrimitiveBox>& ebox,
                 const std::vector<PrimitiveBox>& tbox);
    void filter(const Tile& own, const Tile& other, Survivors& s, const std::vector<PrimitiveBox>& vbox,
                const std::vector<PrimitiveBox>& ebox, const std::vector<PrimitiveBox>& tbox);
    template <class Admissible, class On>
    void each_overlap(const BoxLanes& a, std::size_t a0, std::size_t a1, const std::vector<PrimitiveBox>& abox,
                      const BoxLanes& b, std::size_t b0, std::size_t b1, const std::vector<PrimitiveBox>& bbox,
                      bool later_only, Admissible&& admissible, On&& on);
    // Vertex boxes [v0, v1) of vl against triangle boxes [t0, t1) of tl, and edge boxes of a
    // against edge boxes of b (later_only as in each_overlap): the admissible pairs whose boxes
    // overlap, appended.
    void vf_overlaps(const BoxLanes& vl, std::size_t v0, std::size_t v1, const BoxLanes& tl, std::size_t t0,
                     std::size_t t1, const std::vector<PrimitiveBox>& vbox, const std::vector<PrimitiveBox>& tbox,
                     std::vector<VertexFaceCandidate>& vf);
    void ee_overlaps(const BoxLanes& a, std::size_t a0, std::size_t a1, const BoxLanes& b, std::size_t b0,
                     std::size_t b1, bool later_only, const std::vector<PrimitiveBox>& ebox,
                     std::vector<EdgeEdgeCandidate>& ee);
    void pair(const Survivors& a, const Survivors& b, const std::vector<PrimitiveBox>& vbox,
              const std::vector<PrimitiveBox>& ebox, const std::vector<PrimitiveBox>& tbox,
              std::vector<VertexFaceCandidate>& vf, std::vector<EdgeEdgeCandidate>& ee);
    // The tile pair test: both boxes and spheres meet (always, with a wide tile).
    bool tiles_meet(const Tile& a, const Tile& b) const;
    void tile_pair(const Tile& a, const Tile& b, const std::vector<PrimitiveBox>& vbox,
                   const std::vector<PrimitiveBox>& ebox, const std::vector<PrimitiveBox>& tbox,
                   std::vector<VertexFaceCandidate>& vf, std::vector<EdgeEdgeCandidate>& ee);
    void self_pair(const Tile& tile, const std::vector<PrimitiveBox>& vbox, const std::vector<PrimitiveBox>& ebox,
                   const std::vector<PrimitiveBox>& tbox, std::vector<VertexFaceCandidate>& vf,
                   std::vector<EdgeEdgeCandidate>& ee);
    // The pairs the broad phase reports at all: a vertex not a corner of the face, edges sharing
    // no vertex.
    bool admissible_vf(std::uint32_t v, std::uint32_t f) const
    {
        const Triangle& t = m_tris[f];
        return t[0] != v && t[1] != v && t[2] != v;
    }
    bool admissible_ee(std::uint32_t i, std::uint32_t j) const
    {
        const Edge& p = m_edges[i];
        const Edge& q = m_edges[j];
        return p.a != q.a && p.a != q.b && p.b != q.a && p.b != q.b;
    }

    std::vector<Triangle> m_tris;
    std::vector<Edge> m_edges;
    std::vector<Tile> m_tiles;
    std::vector<std::uint32_t> m_v, m_e, m_t;  // members, tile by tile
    std::vector<std::uint32_t> m_tile_of_v, m_tile_of_e, m_tile_of_t;
    BoxLanes m_fv, m_fe, m_ft;          // their float boxes of this call, in the same slots
    std::vector<std::uint64_t> m_bits;  // one box's float tests against a run of boxes (bits)
    // f(k) for every set bit k < count of m_bits, ascending.
    template <class F>
    void for_each_bit(std::size_t count, F&& f) const
    {
        for (std::size_t w = 0; w < (count + 63) / 64; ++w)
            for (std::uint64_t bits = m_bits[w]; bits != 0; bits &= bits - 1)
                f(64 * w + static_cast<std::size_t>(std::countr_zero(bits)));
    }
    std::vector<std::uint32_t> m_sweep, m_wide;
    Survivors m_sa, m_sb;
    std::uint64_t m_box_tests = 0, m_tile_pairs = 0;
};

}  // namespace fixdec::primitive_details
