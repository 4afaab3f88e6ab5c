// The candidate pairs of the ccd response: vertex-face and edge-edge pairs whose swept boxes
// overlap. A vertex's swept box is the box of its positions at the substep's start (x0) and end
// (x1), grown by a margin (the minimum separation); an edge's or a triangle's is the union of its
// vertices'. Every pair whose swept primitives come within the margin of each other has
// overlapping boxes, so no such pair is missed. Boxes go into a uniform grid (cell edge: the mean
// edge box extent), stored as (cell key, primitive) entries sorted by key; two boxes are compared
// in the cells they share and reported once, in the cell holding the low corner of their
// intersection (the same floor() decides both, so that cell lies in both boxes' ranges). A box
// that spans more than 64 cells (a particle moving far in one substep) is compared with every
// box of the other kind instead. Overlap is decided by exact comparisons of doubles. Vertex-face
// pairs whose vertex is a corner of the face and edge-edge pairs sharing a vertex are left out
// (the continuous oracle's rule). The order of the output is deterministic (the same input gives
// the same order). Candidates are kept from one call to the next (a Verlet list): a rebuild
// extends every vertex's swept box ahead along its motion (the box's move since the previous call,
// less the mean's, kAheadCalls times over: a steadily moving vertex stays in for a few calls),
// grows it by a skin (a quarter of the mean edge box extent of the first call) and keeps the pairs
// of these cached boxes; a later call reuses them while every vertex's
// swept box, translated back by how far the mean of x1 moved since the rebuild (a common
// translation changes no pair's overlap; rounded outward), lies in its grown box, filtered by
// the overlap of the current swept boxes. With the tiles cull, a call where a few vertices' boxes
// left their cached boxes does a partial rebuild instead (the continuous oracle's idea): only
// those vertices get new cached boxes (their swept boxes, translated back, extended ahead and
// grown by the skin), which changes the cached boxes of their edges and triangles; the tiles
// holding any of these primitives are dirty, and when they are at most 1/kPartialTileShare of the
// tiles (or kPartialTilesMin), the kept pairs with a member in a dirty tile are dropped and found
// again by the tiles' own partial pass (details/primitive_tiles.hpp, find_partial: the dirty
// tiles measured again and paired with every tile, the others as the last pass measured them,
// which is exact because none of their members' cached boxes changed); so the kept list stays
// every pair whose cached boxes overlap, in the canonical order (the pairs found again are sorted
// and merged in), and the output is the one a rebuild would give. More dirty tiles: a rebuild.
// Buffers are kept: after warm-up a call allocates nothing unless the candidates or the grid
// entries outgrow every earlier call.
//
// The cull of a rebuild (PrimitiveCull): `grid`, the uniform grid above, whose order is the grid's
// (deterministic); or `tiles`, FixDeC's fixed clusters of triangles, edges and vertices with their
// spheres and boxes (details/primitive_tiles.hpp), whose kept pairs are sorted into the canonical
// ascending order ((v, f), then (e0, e1)) so that the output order depends on the input alone,
// never on the tiles. Both find the same pair set: every pair whose boxes overlap.
// With verlet_list = false no list is kept: every call runs the cull on its own boxes (the
// benchmarks' comparison with the off-the-shelf peers on the same boxes).
#pragma once

#include "core/collision/primitive_candidates.hpp"
#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace fixdec {

namespace primitive_details {
class PrimitiveTiles;
template <class Pair, std::uint32_t Pair::*First, std::uint32_t Pair::*Second>
class CandidateSorter;
}  // namespace primitive_details

enum class PrimitiveCull { grid, tiles };

class PrimitiveBroadphase {
public:
    static constexpr std::uint32_t kPartialTileShare = 16;  // a partial rebuild for at most 1/16 of the tiles,
    static constexpr std::uint32_t kPartialTilesMin = 8;    // or 8 tiles when that is more
    static constexpr double kAheadCalls = 2.0;              // cached boxes reach two calls' motion ahead
    static constexpr double kAheadCap = 8.0;                // at most 8 skins
    PrimitiveBroadphase(const std::vector<Triangle>& triangles, std::uint32_t vertices,
                        PrimitiveCull cull = PrimitiveCull::grid, bool verlet_list = true, double skin_scale = 1.0);
    ~PrimitiveBroadphase();
    PrimitiveBroadphase(const PrimitiveBroadphase&) = delete;
    PrimitiveBroadphase& operator=(const PrimitiveBroadphase&) = delete;
    // With `changed` (one flag per vertex; the caller's promise: no unflagged vertex's x0 or x1
    // changed since the previous call, made with the same margin), the output may hold only the
    // pairs with a flagged vertex: while every flagged vertex's swept box stays in its cached
    // box, or the few that left theirs are taken in by a partial rebuild, only those pairs are
    // filtered (the others' boxes did not change); otherwise the whole search runs as without it.
    void find(const Positions& x0, const Positions& x1, double margin,
              const std::vector<std::uint8_t>* changed = nullptr);
    const std::vector<VertexFaceCandidate>& vertex_face() const { return m_vf; }
    const std::vector<EdgeEdgeCandidate>& edge_edge() const { return m_ee; }
    const std::vector<Edge>& edges() const { return m_edges; }
    const std::vector<Triangle>& triangles() const { return m_tris; }
    // Where each pair of vertex_face() / edge_edge() stands in the list the last rebuild kept
    // (an index below cached_vertex_faces() / cached_edge_edges()): a caller can keep data per
    // kept pair, valid until list_version() changes. Without a Verlet list, the output's own index.
    const std::vector<std::uint32_t>& vertex_face_source() const { return m_vf_src; }
    const std::vector<std::uint32_t>& edge_edge_source() const { return m_ee_src; }
    const std::vector<VertexFaceCandidate>& cached_vertex_faces() const { return m_cvf; }
    const std::vector<EdgeEdgeCandidate>& cached_edge_edges() const { return m_cee; }
    std::uint64_t rebuilds() const { return m_rebuilds; }
    // Calls that kept the list but found again the pairs of the few vertices whose swept boxes
    // left their cached boxes (see the partial rebuild above), and how many kept lists there have
    // been (rebuilds and partial rebuilds: the sources above are valid until it changes).
    std::uint64_t partial_rebuilds() const { return m_partial_rebuilds; }
    std::uint64_t list_version() const { return m_rebuilds + m_partial_rebuilds; }
    // Every pair of the last find(), vertex-face pairs first: f(kind, corner ids, source), the
    // corners as in PrimitivePair, source the pair's index in the kept list (as above).
    template <class F>
    void for_each_pair(F&& f) const
    {
        for (std::size_t i = 0; i < m_vf.size(); ++i) {
            const Triangle& t = m_tris[m_vf[i].f];
            f(PrimitivePair::vertex_face, std::array<std::uint32_t, 4>{m_vf[i].v, t[0], t[1], t[2]}, m_vf_src[i]);
        }
        for (std::size_t i = 0; i < m_ee.size(); ++i) {
            const Edge& p = m_edges[m_ee[i].e0];
            const Edge& q = m_edges[m_ee[i].e1];
            f(PrimitivePair::edge_edge, std::array<std::uint32_t, 4>{p.a, p.b, q.a, q.b}, m_ee_src[i]);
        }
    }
    // Primitive pairs whose boxes the last rebuild compared (the cull's candidates), and the pairs
    // it kept (its overlapping pairs at the skin-grown boxes).
    std::uint64_t box_tests() const { return m_box_tests; }
    std::uint64_t kept_pairs() const { return m_cvf.size() + m_cee.size(); }
    PrimitiveCull cull() const { return m_cull; }

private:
    using Box = PrimitiveBox;
    struct Entry {
        std::uint64_t key;
        std::uint32_t id;  // bit 31: the box is of the second set
        friend bool operator<(const Entry& l, const Entry& r)
        {
            return l.key < r.key || (l.key == r.key && l.id < r.id);
        }
    };
    using VfSorter =
        primitive_details::CandidateSorter<VertexFaceCandidate, &VertexFaceCandidate::v, &VertexFaceCandidate::f>;
    using EeSorter =
        primitive_details::CandidateSorter<EdgeEdgeCandidate, &EdgeEdgeCandidate::e0, &EdgeEdgeCandidate::e1>;
    template <class Emit>
    void grid_pairs(const std::vector<Box>& a, const std::vector<Box>& b, bool same, Emit&& emit);
    std::array<std::int64_t, 3> cell_of(const Vec3& p) const;
    void box_unions(const std::vector<Box>& vbox);
    void rebuild(double margin);
    void partial_rebuild(const Vec3& shift);
    bool partial_allowed() const;
    bool mark_dirty_tiles();
    void set_swept_box(std::uint32_t p, const Positions& x0, const Positions& x1, double margin);
    bool in_cached_box(std::uint32_t p, const Vec3& shift) const;
    bool find_changed(const Positions& x0, const Positions& x1, const std::vector<std::uint8_t>& changed);

    PrimitiveCull m_cull;
    bool m_verlet;        // false: every call rebuilds from its own boxes (no skin): the cull alone
    double m_skin_scale;  // the skin is skin_scale x max(a quarter of the mean edge box extent, the margin)
    std::vector<Triangle> m_tris;
    std::vector<Edge> m_edges;
    std::unique_ptr<primitive_details::PrimitiveTiles> m_tiles;  // PrimitiveCull::tiles
    std::unique_ptr<VfSorter> m_vf_sorter;
    std::unique_ptr<EeSorter> m_ee_sorter;
    std::vector<Box> m_vbox, m_ebox, m_tbox;
    std::vector<Entry> m_entries;
    std::vector<std::uint32_t> m_big_a, m_big_b;
    std::vector<std::uint8_t> m_is_big_a, m_is_big_b;
    std::vector<VertexFaceCandidate> m_vf, m_cvf;  // m_c*: the cached pairs
    std::vector<EdgeEdgeCandidate> m_ee, m_cee;
    std::vector<std::uint32_t> m_vf_src, m_ee_src;  // index of each output pair in m_cvf / m_cee
    std::vector<Box> m_cbox;                        // cached vertex boxes: a rebuild's swept boxes grown by the skin
    bool m_cached = false;
    double m_cached_margin = 0.0, m_skin = 0.0;
    std::uint64_t m_rebuilds = 0, m_partial_rebuilds = 0, m_box_tests = 0;
    // The partial rebuilds (tiles cull with a Verlet list): the cached boxes of the edges and
    // triangles (unions of m_cbox), each vertex's triangles and edges (compressed rows), the
    // vertices that left their boxes at this call, the tiles of their primitives (dirty: flags
    // and list), and scratch for the pairs found again.
    std::vector<Box> m_cebox, m_ctbox;
    std::vector<std::uint32_t> m_vt_begin, m_vt, m_ve_begin, m_ve;
    std::vector<std::uint8_t> m_tile_dirty;
    std::vector<std::uint32_t> m_dirty_tiles, m_escaped;
    std::vector<VertexFaceCandidate> m_new_vf, m_merged_vf;
    std::vector<EdgeEdgeCandidate> m_new_ee, m_merged_ee;
    Vec3 m_origin = Vec3::Zero();
    // The mean of x1 at the last rebuild, and the mean's shift since then at the last whole
    // search (the Verlet list's frame moves with it).
    Vec3 m_cached_mean = Vec3::Zero(), m_shift = Vec3::Zero();
    double m_inv_cell = 1.0;
    // Each box's centre at the previous whole search and the mean of x1 then; how far each new
    // cached box reaches ahead.
    Positions m_prev_c, m_ahead;
    Vec3 m_prev_mean = Vec3::Zero();
    bool m_have_prev = false;
};

}  // namespace fixdec
