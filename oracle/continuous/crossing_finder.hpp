// The crossings of find_crossings (crossings.hpp: same definition, same exact answer, same order;
// the same times, except those certified by pair_contact.hpp's step 4, within 2^-44 of them)
// for a caller that asks again and again on one mesh moving a little each time: the continuous
// oracle, once per substep. It keeps its buffers, the mesh's edges and its candidate pairs from
// one call to the next, so after warm-up a call allocates nothing unless the candidates grow or a
// pair needs rational arithmetic (the exact check, or a certified contact's exact timing).
//
// Candidates (a Verlet list): at a rebuild every vertex gets a cached box, its swept box of that
// call extended kAhead steps further along its motion and grown by a margin (a share of the mean
// edge plus its own motion), and a triangle's or an edge's cached box is the union of its
// vertices'. The pairs whose cached boxes overlap, less the pairs that share a vertex, are kept:
// each vertex's box against a uniform grid of the faces' (BoxGrid: each box binned in the cells
// it covers, a pair reported from one cell only; exact comparisons), the edges' among themselves
// by OverlapFinder. A later call reuses them while every vertex's start and
// end position lie in its cached box (exact comparisons): then every swept box lies in its cached
// box, so no pair whose swept boxes overlap is missing from the list. When a few vertices leave
// their boxes (at most kPartialShare of them since the last full rebuild), only those get new
// boxes, with their faces and edges, and only the pairs of those primitives are found again
// (partial rebuild): against the others through the grids built at the full rebuild, against
// the ones changed since by brute force; the list then holds again every non-adjacent pair whose cached boxes overlap.
// Otherwise the list is rebuilt in full.
//
// Each call: the swept boxes in floats, rounded outward (lower bounds down, upper bounds up, so a
// float box holds its double box and the float test never drops an overlapping pair), stored
// axis by axis; one branch-free pass over the list keeps the pairs whose float boxes overlap; each
// of those is decided by pair_contact.hpp (certified tests first, the exact check last), in
// parallel over the kept pairs, with what decided the same pair last time as a hint.
//
// Temporal coherence (still apart): every vertex carries a certified upper bound on the distance
// it has travelled since the last full rebuild (m_travel: per call, the jump from the previous
// call's end to this start plus this call's motion, each bounded from above, summed rounding
// upward). When a separating axis decides a pair, its certified gap along that axis at t = 1
// (separation_filter.hpp, separation_margin_*) plus its four vertices' travel so far, rounded
// down, is kept as the pair's threshold; in a later call, while the four vertices' travel
// (rounded up) stays below it, their displacements since that end sum to less than the gap, so
// the pair is still apart on the whole call: no contact, without a test. Exact: the same answer
// the other steps would give. A pair found never coplanar gets one the same way from its normal
// at t = 1 when that separates its points at t = 1 (stacked layers). The same certificate keeps
// the pair's shape at t = 1 (its other three vertices less its first, in floats): while the
// shape's change since stays below the gap (less the rounding) at both ends of a call, the pair
// is still apart too, whatever common translation the four vertices made (the travel counts
// that; the shape does not). A full rebuild restarts the travel and drops the thresholds, and
// carries the shape certificates of the pairs it finds again.
#pragma once

#include "core/types.hpp"
#include "oracle/aabb_grid.hpp"
#include "oracle/continuous/crossings.hpp"
#include "oracle/continuous/pair_contact.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace fixdec::oracle {

struct CrossingFinderStats {
    std::uint64_t calls = 0;
    std::uint64_t rebuilds = 0;                // calls that rebuilt the candidate list in full
    std::uint64_t partial_rebuilds = 0;        // calls that rebuilt the pairs of a few vertices
    std::uint64_t vertex_face_candidates = 0;  // in the current list
    std::uint64_t edge_edge_candidates = 0;
    // All calls: the candidate pairs scanned, those whose swept boxes overlap, and the step of
    // pair_contact.hpp that decided each of those, or the margin of an earlier separating
    // axis (still_apart; the last nine add up to box_overlaps).
    std::uint64_t scanned = 0;
    std::uint64_t box_overlaps = 0;
    std::uint64_t never_coplanar = 0;
    std::uint64_t separating_axis = 0;
    std::uint64_t touching_at_start = 0;
    std::uint64_t filter_apart = 0;
    std::uint64_t certified_crossings = 0;   // crossings whose time the filter certified
    std::uint64_t exact_time_crossings = 0;  // crossings the filter certified, timed exactly (root_time.hpp)
    std::uint64_t contact_at_end = 0;
    std::uint64_t exact_checks = 0;       // left to the exact rational check
    std::uint64_t still_apart = 0;        // decided by an earlier separating axis's margin (coherence)
    std::uint64_t still_apart_shape = 0;  // of those, by the change of the pair's shape (not travel)
    std::uint64_t carried_over = 0;       // shape certificates a full rebuild kept for pairs it found again
    // Wall time of all calls, ms: candidate rebuilds; cache check, swept boxes and box tests;
    // the pair decisions.
    double rebuild_ms = 0.0, scan_ms = 0.0, decide_ms = 0.0;
};

class CrossingFinder {
public:
    // margin: the cached boxes grow by margin x the mean edge length (plus the largest motion
    // of the rebuilding call); 0 rebuilds every call.
    // 0.15: on crumple-squeeze (32 x 32) a rebuild every ~9 substeps; 0.5 keeps lists 2x longer
    // for 3x fewer rebuilds and costs more, 0.05 rebuilds every ~4 substeps and costs more too.
    explicit CrossingFinder(double margin = 0.15) : m_margin(margin) {}

    // Writes to `out` (cleared first) what find_crossings(x_t0, x_t1, F) returns; the same
    // InputError for the same bad input. start_contacts false leaves out the contacts at t = 0
    // (for a caller that reported them at the end of the previous step), the rest unchanged.
    void find(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F, std::vector<Crossing>& out,
              bool start_contacts = true);

    const CrossingFinderStats& stats() const { return m_stats; }

    // The share of vertices that may have left their boxes since the last full rebuild before a
    // full one, and how many steps of its own motion a vertex's cached box reaches ahead.
    static constexpr std::size_t kPartialShare = 32;  // 1 / 32
    // kAhead 6 against 2: 4% fewer instructions in the oracle on crumple-squeeze 64 x 64
    // (callgrind, 240 frames), fewer full rebuilds for a longer list.
    static constexpr double kAhead = 6.0;

private:
    using Edge = std::array<std::uint32_t, 2>;
    // A uniform grid of boxes (CSR: the boxes overlapping each cell), built at a full rebuild.
    struct BoxGrid {
        std::array<double, 3> origin{0, 0, 0};
        double inv_cell = 1.0;
        std::array<int, 3> dims{1, 1, 1};
        std::vector<std::uint32_t> begin, items, fill;
        void build(const std::vector<Aabb>& boxes);
        int cell(int k, double x) const;
        // f(j) once for every j with !skip[j] whose box overlaps b (closed boxes).
        template <class F>
        void query(const Aabb& b, const std::vector<Aabb>& boxes, const std::vector<std::uint8_t>& skip, F&& f) const;
    };
    // Boxes (a few: the changed primitives) by their lower x bound, with the largest x extent:
    // f(j) once for every listed j whose box overlaps b (closed boxes, exact comparisons).
    struct SortedBoxes {
        std::vector<std::pair<double, std::uint32_t>> items;
        double width = 0.0;
        void build(const std::vector<std::uint32_t>& ids, const std::vector<Aabb>& boxes);
        template <class F>
        void query(const Aabb& b, const std::vector<Aabb>& boxes, F&& f) const;
    };
    // A float box, rounded outward from the double one: lo[0..2], hi[0..2] (lanes 3 unused,
    // 0), one 32-byte record per primitive so that a pair's test reads two records.
    struct alignas(32) FloatBox {
        float lo[4];
        float hi[4];
    };
    using FloatBoxes = std::vector<FloatBox>;
    template <class Pairs>
    void keep_overlapping(const Pairs& pairs, const FloatBoxes& a, const FloatBoxes& b,
                          std::vector<std::uint32_t>& kept);
    // This call's swept float boxes of the vertices, then of the triangles and the edges.
    void swept_boxes(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F);
    void set_mesh(std::size_t n, const std::vector<Triangle>& F);
    // The vertices that left their cached boxes (m_escaped); false when the cache is not valid.
    bool find_escaped(const Positions& x_t0, const Positions& x_t1);
    Aabb cached_box(const Positions& x_t0, const Positions& x_t1, std::size_t v) const;
    void rebuild(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F);
    void partial_rebuild(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F);
    // Adds this call's travel bounds (after a full rebuild: restarts from 0).
    void update_travel(const Positions& x_t0, const Positions& x_t1, bool restart);

    double m_margin;
    CrossingFinderStats m_stats;
    // The mesh the cache belongs to.
    std::size_t m_vertices = 0;
    std::vector<Triangle> m_triangles;
    std::vector<Edge> m_edges;  // each mesh edge once, (low, high), sorted
    double m_mean_edge = 0.0;   // at the last rebuild
    bool m_cache_valid = false;
    // Per vertex, its faces and its edges (CSR).
    std::vector<std::uint32_t> m_vertex_face_begin, m_vertex_faces, m_vertex_edge_begin, m_vertex_edges;
    // Grids of the cached boxes at the last full rebuild; the primitives whose cached boxes
    // changed since (dirty: their grid entries are stale), as flags and lists; and those changed
    // by the current partial rebuild (flags).
    BoxGrid m_vertex_grid, m_face_grid, m_edge_grid;
    std::vector<std::uint8_t> m_dirty_vertex, m_dirty_face, m_dirty_edge;
    std::vector<std::uint32_t> m_dirty_vertices, m_dirty_faces, m_dirty_edges;
    std::vector<std::uint8_t> m_now_vertex, m_now_face, m_now_edge;
    std::vector<std::uint32_t> m_escaped, m_now_faces, m_now_edges;
    SortedBoxes m_sorted_dirty_vertices, m_sorted_dirty_faces, m_sorted_dirty_edges;
    // Cached boxes (vertices, triangles, edges) and the candidate pairs they give.
    std::vector<Aabb> m_cached_vertex, m_cached_face, m_cached_edge;
    std::vector<IndexPair> m_vf, m_ee;  // (vertex, face), (edge, edge) with first < second
    OverlapFinder m_ee_finder;
    // Per candidate: what decided it when its boxes last overlapped (pair_contact.hpp).
    std::vector<PairHint> m_vf_hint, m_ee_hint;
    // Per vertex, its travel since the last full rebuild (an upper bound), and the previous
    // call's end positions; per candidate, its still-apart certificate (threshold 0: none).
    std::vector<double> m_travel;
    Positions m_prev_x1;
    bool m_continued = false;  // this call starts where the previous one ended, every vertex
    struct StillApart {
        double threshold = 0.0;       // the gap plus the four vertices' travel then (rounded down)
        double budget = 0.0;          // the certified gap at t = 1 of the call that found it, less rounding
                                      // and the floats' distance from the shape
        float shape[9] = {};          // then: the pair's other three vertices less its first, at t = 1 (floats)
        std::uint64_t confirmed = 0;  // the last call it kept the pair apart in (or was made in)
    };
    static_assert(sizeof(StillApart) == 64, "one cache line per certificate");
    std::vector<StillApart> m_vf_apart, m_ee_apart;
    // A full rebuild's previous list, and carry_over's buffers.
    std::vector<IndexPair> m_old_vf, m_old_ee;
    std::vector<StillApart> m_old_vf_apart, m_old_ee_apart;
    std::vector<PairHint> m_old_vf_hint, m_old_ee_hint;
    std::vector<std::uint32_t> m_carry_begin, m_carry_order;
    std::uint64_t carry_over(const std::vector<IndexPair>& old, const std::vector<StillApart>& old_apart,
                             const std::vector<PairHint>& old_hint, std::size_t firsts,
                             const std::vector<IndexPair>& now, std::vector<StillApart>& apart,
                             std::vector<PairHint>& hint);
    // This call's swept boxes, the candidates (indices into m_vf, m_ee) whose boxes overlap, and
    // their results (-1: no contact) and deciding steps (ContactPath).
    FloatBoxes m_vertex_box, m_face_box, m_edge_box;
    std::vector<std::uint32_t> m_vf_kept, m_ee_kept;
    std::vector<double> m_vf_hit, m_ee_hit;
    std::vector<std::uint8_t> m_vf_path, m_ee_path;
    // One kind's crossings: their vertex ids, the pair, the time.
    struct Hit {
        std::array<std::uint32_t, 4> ids;
        IndexPair pair;
        double t;
    };
    std::vector<Hit> m_hits;
};

}  // namespace fixdec::oracle
