#include "core/collision/primitive_broadphase.hpp"

#include "core/collision/details/candidate_sort.hpp"
#include "core/collision/details/primitive_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fixdec {

std::vector<Edge> mesh_edges(const std::vector<Triangle>& triangles)
{
    std::vector<Edge> e;
    e.reserve(3 * triangles.size());
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = t[static_cast<std::size_t>(k)], v = t[static_cast<std::size_t>((k + 1) % 3)];
            if (u != v) e.push_back({std::min(u, v), std::max(u, v)});
        }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    return e;
}

PrimitiveBroadphase::PrimitiveBroadphase(const std::vector<Triangle>& triangles, std::uint32_t vertices,
                                         PrimitiveCull cull, bool verlet_list, double skin_scale)
    : m_cull(cull), m_verlet(verlet_list), m_skin_scale(skin_scale), m_tris(triangles), m_edges(mesh_edges(triangles))
{
    if (m_cull == PrimitiveCull::tiles) {
        m_tiles = std::make_unique<primitive_details::PrimitiveTiles>(m_tris, m_edges, vertices);
        m_vf_sorter = std::make_unique<VfSorter>();
        m_ee_sorter = std::make_unique<EeSorter>();
    }
    m_vbox.resize(vertices);
    m_ebox.resize(m_edges.size());
    m_tbox.resize(m_tris.size());
    m_entries.reserve(8 * (m_vbox.size() + m_tbox.size() + m_ebox.size()));
    m_cbox.resize(vertices);
    m_prev_c.setZero(3, vertices);
    m_ahead.setZero(3, vertices);
    m_vf.reserve(8 * static_cast<std::size_t>(vertices));
    m_ee.reserve(8 * static_cast<std::size_t>(vertices));
    m_cvf.reserve(16 * static_cast<std::size_t>(vertices));
    m_cee.reserve(32 * static_cast<std::size_t>(vertices));
    m_vf_src.reserve(8 * static_cast<std::size_t>(vertices));
    m_ee_src.reserve(8 * static_cast<std::size_t>(vertices));
    if (m_cull == PrimitiveCull::tiles && m_verlet) {
        m_cebox.resize(m_edges.size());
        m_ctbox.resize(m_tris.size());
        // Each vertex's triangles (a triangle repeating a vertex lists it once) and edges.
        const auto rows = [vertices](std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& items,
                                     std::size_t count, auto&& corners) {
            begin.assign(vertices + 1, 0);
            for (std::size_t i = 0; i < count; ++i) corners(i, [&](std::uint32_t v) { ++begin[v + 1]; });
            for (std::uint32_t v = 0; v < vertices; ++v) begin[v + 1] += begin[v];
            items.resize(begin[vertices]);
            std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
            for (std::size_t i = 0; i < count; ++i)
                corners(i, [&](std::uint32_t v) { items[fill[v]++] = static_cast<std::uint32_t>(i); });
        };
        rows(m_vt_begin, m_vt, m_tris.size(), [&](std::size_t f, auto&& add) {
            const Triangle& t = m_tris[f];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = t[static_cast<std::size_t>(k)];
                if (v < vertices && (k == 0 || v != t[0]) && (k < 2 || v != t[1])) add(v);
            }
        });
        rows(m_ve_begin, m_ve, m_edges.size(), [&](std::size_t e, auto&& add) {
            if (m_edges[e].a < vertices) add(m_edges[e].a);
            if (m_edges[e].b < vertices) add(m_edges[e].b);
        });
        m_tile_dirty.assign(m_tiles->size(), 0);
        m_dirty_tiles.reserve(m_tiles->size());
        m_escaped.reserve(vertices);
        m_new_vf.reserve(4 * static_cast<std::size_t>(vertices));
        m_new_ee.reserve(8 * static_cast<std::size_t>(vertices));
        m_merged_vf.reserve(m_cvf.capacity());
        m_merged_ee.reserve(m_cee.capacity());
    }
}

PrimitiveBroadphase::~PrimitiveBroadphase() = default;

std::array<std::int64_t, 3> PrimitiveBroadphase::cell_of(const Vec3& p) const
{
    constexpr double kMax = static_cast<double>((std::int64_t{1} << 20) - 1);
    std::array<std::int64_t, 3> c{};
    for (int k = 0; k < 3; ++k) {
        const double v = std::floor((p[k] - m_origin[k]) * m_inv_cell);
        c[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(v > 0.0 ? (v < kMax ? v : kMax) : 0.0);
    }
    return c;
}

template <class Emit>
void PrimitiveBroadphase::grid_pairs(const std::vector<Box>& a, const std::vector<Box>& b, bool same, Emit&& emit)
{
    constexpr std::uint32_t kSecond = 1u << 31;
    constexpr std::int64_t kMaxCells = 64;
    const auto key_of = [](const std::array<std::int64_t, 3>& c) {
        return (static_cast<std::uint64_t>(c[0]) << 40) | (static_cast<std::uint64_t>(c[1]) << 20) |
               static_cast<std::uint64_t>(c[2]);
    };
    m_entries.clear();
    m_big_a.clear();
    m_big_b.clear();
    m_is_big_a.assign(a.size(), 0);
    m_is_big_b.assign(same ? 0 : b.size(), 0);
    const auto insert = [&](const Box& box, std::uint32_t id, bool second) {
        const auto lo = cell_of(box.lo), hi = cell_of(box.hi);
        const std::int64_t cells = (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
        if (cells > kMaxCells) {
            (second ? m_big_b : m_big_a).push_back(id);
            (second ? m_is_big_b : m_is_big_a)[id] = 1;
            return;
        }
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
            for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
                for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
                    m_entries.push_back({key_of({x, y, z}), second ? (id | kSecond) : id});
    };
    for (std::uint32_t i = 0; i < a.size(); ++i) insert(a[i], i, false);
    if (!same)
        for (std::uint32_t i = 0; i < b.size(); ++i) insert(b[i], i, true);
    std::sort(m_entries.begin(), m_entries.end());
    const auto overlap = [](const Box& p, const Box& q) {
        return p.lo.x() <= q.hi.x() && q.lo.x() <= p.hi.x() && p.lo.y() <= q.hi.y() && q.lo.y() <= p.hi.y() &&
               p.lo.z() <= q.hi.z() && q.lo.z() <= p.hi.z();
    };
    for (std::size_t g = 0; g < m_entries.size();) {
        std::size_t e = g;
        while (e < m_entries.size() && m_entries[e].key == m_entries[g].key) ++e;
        const std::uint64_t cell = m_entries[g].key;
        for (std::size_t i = g; i < e; ++i)
            for (std::size_t j = i + 1; j < e; ++j) {
                std::uint32_t p = m_entries[i].id, q = m_entries[j].id;
                if (!same) {
                    if (((p ^ q) & kSecond) == 0) continue;  // both of one set
                    if (p & kSecond) std::swap(p, q);
                    q &= ~kSecond;
                }
                const Box& bp = a[p];
                const Box& bq = same ? a[q] : b[q];
                ++m_box_tests;
                if (!overlap(bp, bq)) continue;
                if (key_of(cell_of(bp.lo.cwiseMax(bq.lo))) != cell) continue;  // reported in another cell
                emit(p, q);
            }
        g = e;
    }
    // Boxes too large for the grid against every box of the other kind.
    m_box_tests += m_big_a.size() * (same ? a.size() : b.size()) + m_big_b.size() * a.size();
    if (same) {
        for (const std::uint32_t i : m_big_a)
            for (std::uint32_t j = 0; j < a.size(); ++j)
                if (j != i && (!m_is_big_a[j] || j > i) && overlap(a[i], a[j])) emit(i, j);
    } else {
        for (const std::uint32_t i : m_big_a)
            for (std::uint32_t j = 0; j < b.size(); ++j)
                if (overlap(a[i], b[j])) emit(i, j);
        for (const std::uint32_t j : m_big_b)
            for (std::uint32_t i = 0; i < a.size(); ++i)
                if (!m_is_big_a[i] && overlap(a[i], b[j])) emit(i, j);
    }
}

void PrimitiveBroadphase::box_unions(const std::vector<Box>& vbox)
{
    for (std::size_t e = 0; e < m_edges.size(); ++e) {
        const Box& p = vbox[m_edges[e].a];
        const Box& q = vbox[m_edges[e].b];
        m_ebox[e] = {p.lo.cwiseMin(q.lo), p.hi.cwiseMax(q.hi)};
    }
    for (std::size_t t = 0; t < m_tris.size(); ++t) {
        const Box& p = vbox[m_tris[t][0]];
        const Box& q = vbox[m_tris[t][1]];
        const Box& r = vbox[m_tris[t][2]];
        m_tbox[t] = {p.lo.cwiseMin(q.lo).cwiseMin(r.lo), p.hi.cwiseMax(q.hi).cwiseMax(r.hi)};
    }
}

void PrimitiveBroadphase::set_swept_box(std::uint32_t p, const Positions& x0, const Positions& x1, double margin)
{
    // Grown by the margin plus two units in the last place of each coordinate, so the rounded box
    // holds the exact one.
    const Vec3 lo = x0.col(p).cwiseMin(x1.col(p)), hi = x0.col(p).cwiseMax(x1.col(p));
    m_vbox[p].lo = lo.array() - margin - 4e-16 * lo.array().abs();
    m_vbox[p].hi = hi.array() + margin + 4e-16 * hi.array().abs();
}

bool PrimitiveBroadphase::in_cached_box(std::uint32_t p, const Vec3& shift) const
{
    // Translated back by the shift, rounded outward.
    const Eigen::Array3d err = 4e-16 * shift.array().abs();
    const Box& b = m_vbox[p];
    return (b.lo.array() - shift.array() - 4e-16 * b.lo.array().abs() - err >= m_cbox[p].lo.array()).all() &&
           (b.hi.array() - shift.array() + 4e-16 * b.hi.array().abs() + err <= m_cbox[p].hi.array()).all();
}

bool PrimitiveBroadphase::find_changed(const Positions& x0, const Positions& x1,
                                       const std::vector<std::uint8_t>& changed)
{
    const auto n = static_cast<std::uint32_t>(m_vbox.size());
    m_escaped.clear();
    for (std::uint32_t p = 0; p < n; ++p) {
        if (!changed[p]) continue;
        set_swept_box(p, x0, x1, m_cached_margin);
        // The last whole search's shift: every unflagged box lay in its cached box with it.
        if (!in_cached_box(p, m_shift)) {
            // Out of its cached box: a partial rebuild for the few, else the whole search (the
            // boxes computed so far are current).
            if (!partial_allowed()) return false;
            m_escaped.push_back(p);
        }
    }
    if (!m_escaped.empty()) {
        if (!mark_dirty_tiles()) return false;
        partial_rebuild(m_shift);
    }
    const auto unite = [&](std::uint32_t i, std::uint32_t j) {
        return Box{m_vbox[i].lo.cwiseMin(m_vbox[j].lo), m_vbox[i].hi.cwiseMax(m_vbox[j].hi)};
    };
    m_vf.clear();
    m_ee.clear();
    m_vf_src.clear();
    m_ee_src.clear();
    for (std::size_t i = 0; i < m_cvf.size(); ++i) {
        const VertexFaceCandidate c = m_cvf[i];
        const Triangle& t = m_tris[c.f];
        if (!(changed[c.v] | changed[t[0]] | changed[t[1]] | changed[t[2]])) continue;
        const Box e = unite(t[0], t[1]);
        const Box f{e.lo.cwiseMin(m_vbox[t[2]].lo), e.hi.cwiseMax(m_vbox[t[2]].hi)};
        if (boxes_overlap(m_vbox[c.v], f)) {
            m_vf.push_back(c);
            m_vf_src.push_back(static_cast<std::uint32_t>(i));
        }
    }
    for (std::size_t i = 0; i < m_cee.size(); ++i) {
        const EdgeEdgeCandidate c = m_cee[i];
        const Edge& p = m_edges[c.e0];
        const Edge& q = m_edges[c.e1];
        if (!(changed[p.a] | changed[p.b] | changed[q.a] | changed[q.b])) continue;
        if (boxes_overlap(unite(p.a, p.b), unite(q.a, q.b))) {
            m_ee.push_back(c);
            m_ee_src.push_back(static_cast<std::uint32_t>(i));
        }
    }
    return true;
}

void PrimitiveBroadphase::find(const Positions& x0, const Positions& x1, double margin,
                               const std::vector<std::uint8_t>* changed)
{
    if (changed && m_verlet && m_cached && margin == m_cached_margin && changed->size() == m_vbox.size() &&
        find_changed(x0, x1, *changed))
        return;
    const auto n = static_cast<std::uint32_t>(m_vbox.size());
    bool reuse = m_verlet && m_cached && margin == m_cached_margin;
    // The list is kept in a frame that moves with the mean of x1 (a common translation changes no
    // pair's overlap): each swept box, translated back by the mean's shift since the rebuild,
    // must lie in its cached box.
    Vec3 mean = Vec3::Zero();
    for (std::uint32_t p = 0; p < n; ++p) mean += x1.col(p);
    mean /= std::max<double>(n, 1.0);
    const Vec3 shift = mean - m_cached_mean;
    m_escaped.clear();
    for (std::uint32_t p = 0; p < n; ++p) {
        set_swept_box(p, x0, x1, margin);
        if (reuse && !in_cached_box(p, shift)) m_escaped.push_back(p);
    }
    if (m_verlet) {
        // Each box's motion since the previous whole search, less the mean's, kAheadCalls times
        // over (capped by kAheadCap skins; zero when not finite): how far a new cached box reaches
        // ahead of the box.
        const Vec3 moved = mean - m_prev_mean;
        const double cap = kAheadCap * m_skin;
        for (std::uint32_t p = 0; p < n; ++p) {
            const Vec3 c = 0.5 * (m_vbox[p].lo + m_vbox[p].hi);
            const Vec3 u = kAheadCalls * ((c - m_prev_c.col(p)) - moved);
            m_ahead.col(p) = m_have_prev && u.allFinite()
                                 ? Vec3(u.cwiseMax(Vec3::Constant(-cap)).cwiseMin(Vec3::Constant(cap)))
                                 : Vec3::Zero();
            m_prev_c.col(p) = c;
        }
        m_prev_mean = mean;
        m_have_prev = mean.allFinite();
    }
    if (reuse && (m_escaped.empty() || (partial_allowed() && mark_dirty_tiles()))) {
        m_shift = shift;
        if (!m_escaped.empty()) partial_rebuild(shift);
    } else {
        m_cached_mean = mean;
        m_shift = Vec3::Zero();
        rebuild(margin);
    }
    if (!m_verlet) {  // the cull ran on these very boxes
        m_vf.assign(m_cvf.begin(), m_cvf.end());
        m_ee.assign(m_cee.begin(), m_cee.end());
        m_vf_src.resize(m_vf.size());
        m_ee_src.resize(m_ee.size());
        std::iota(m_vf_src.begin(), m_vf_src.end(), 0u);
        std::iota(m_ee_src.begin(), m_ee_src.end(), 0u);
        return;
    }
    // The cached pairs whose swept boxes overlap now (every such pair is cached: each swept box
    // lies in its cached box).
    box_unions(m_vbox);
    const auto overlap = [](const Box& p, const Box& q) {
        return (p.lo.array() <= q.hi.array()).all() && (q.lo.array() <= p.hi.array()).all();
    };
    m_vf.clear();
    m_ee.clear();
    m_vf_src.clear();
    m_ee_src.clear();
    for (std::size_t i = 0; i < m_cvf.size(); ++i)
        if (overlap(m_vbox[m_cvf[i].v], m_tbox[m_cvf[i].f])) {
            m_vf.push_back(m_cvf[i]);
            m_vf_src.push_back(static_cast<std::uint32_t>(i));
        }
    for (std::size_t i = 0; i < m_cee.size(); ++i)
        if (overlap(m_ebox[m_cee[i].e0], m_ebox[m_cee[i].e1])) {
            m_ee.push_back(m_cee[i]);
            m_ee_src.push_back(static_cast<std::uint32_t>(i));
        }
}

// Called with a kept list (m_verlet and m_cached): with the tiles cull, a rebuild has measured
// every tile, which find_partial needs.
bool PrimitiveBroadphase::partial_allowed() const { return m_tiles != nullptr && m_skin > 0.0; }

bool PrimitiveBroadphase::mark_dirty_tiles()
{
    const auto mark = [&](std::uint32_t t) {
        if (!m_tile_dirty[t]) m_dirty_tiles.push_back(t);
        m_tile_dirty[t] = 1;
    };
    const auto clear = [&] {
        for (const std::uint32_t t : m_dirty_tiles) m_tile_dirty[t] = 0;
        m_dirty_tiles.clear();
    };
    // No tile is dirty here: partial_rebuild clears them, and so does a refusal below.
    const std::size_t limit = std::max<std::size_t>(m_tiles->size() / kPartialTileShare, kPartialTilesMin);
    for (const std::uint32_t v : m_escaped) {
        mark(m_tiles->tile_of_vertex(v));
        for (std::uint32_t i = m_vt_begin[v]; i < m_vt_begin[v + 1]; ++i) mark(m_tiles->tile_of_triangle(m_vt[i]));
        for (std::uint32_t i = m_ve_begin[v]; i < m_ve_begin[v + 1]; ++i) mark(m_tiles->tile_of_edge(m_ve[i]));
        if (m_dirty_tiles.size() > limit) {
            clear();
            return false;
        }
    }
    return true;
}

void PrimitiveBroadphase::partial_rebuild(const Vec3& shift)
{
    ++m_partial_rebuilds;
    // The escaped vertices' new cached boxes (their swept boxes translated back by the shift,
    // rounded outward as in in_cached_box, grown by the skin), then their triangles' and edges'.
    const Eigen::Array3d err = 4e-16 * shift.array().abs();
    for (const std::uint32_t v : m_escaped) {
        const Box& b = m_vbox[v];
        const Vec3 lo = b.lo.array() - shift.array() - 4e-16 * b.lo.array().abs() - err;
        const Vec3 hi = b.hi.array() - shift.array() + 4e-16 * b.hi.array().abs() + err;
        const Vec3 ahead = m_ahead.col(v);
        m_cbox[v].lo = lo.cwiseMin(lo + ahead).array() - m_skin;
        m_cbox[v].hi = hi.cwiseMax(hi + ahead).array() + m_skin;
    }
    for (const std::uint32_t v : m_escaped) {
        for (std::uint32_t i = m_vt_begin[v]; i < m_vt_begin[v + 1]; ++i) {
            const Triangle& t = m_tris[m_vt[i]];
            const Box& p = m_cbox[t[0]];
            const Box& q = m_cbox[t[1]];
            const Box& r = m_cbox[t[2]];
            m_ctbox[m_vt[i]] = {p.lo.cwiseMin(q.lo).cwiseMin(r.lo), p.hi.cwiseMax(q.hi).cwiseMax(r.hi)};
        }
        for (std::uint32_t i = m_ve_begin[v]; i < m_ve_begin[v + 1]; ++i) {
            const Edge& e = m_edges[m_ve[i]];
            m_cebox[m_ve[i]] = {m_cbox[e.a].lo.cwiseMin(m_cbox[e.b].lo), m_cbox[e.a].hi.cwiseMax(m_cbox[e.b].hi)};
        }
    }
    // Drop the pairs with a member of a dirty tile (the order stays canonical), find them again
    // (the tiles' own partial pass: primitive_tiles.hpp), and merge them in, in the canonical order.
    const primitive_details::PrimitiveTiles& tiles = *m_tiles;
    std::size_t kept = 0;
    for (const VertexFaceCandidate c : m_cvf)
        if (!m_tile_dirty[tiles.tile_of_vertex(c.v)] && !m_tile_dirty[tiles.tile_of_triangle(c.f)]) m_cvf[kept++] = c;
    m_cvf.resize(kept);
    kept = 0;
    for (const EdgeEdgeCandidate c : m_cee)
        if (!m_tile_dirty[tiles.tile_of_edge(c.e0)] && !m_tile_dirty[tiles.tile_of_edge(c.e1)]) m_cee[kept++] = c;
    m_cee.resize(kept);
    m_new_vf.clear();
    m_new_ee.clear();
    m_tiles->find_partial(m_dirty_tiles, m_tile_dirty, m_cbox, m_cebox, m_ctbox, m_new_vf, m_new_ee);
    for (const std::uint32_t t : m_dirty_tiles) m_tile_dirty[t] = 0;
    m_dirty_tiles.clear();
    const auto merge_in = [](auto& list, auto& fresh, auto& merged) {
        std::sort(fresh.begin(), fresh.end());
        if (merged.capacity() < list.size() + fresh.size())
            merged.reserve(std::max(list.size() + fresh.size(), 2 * merged.capacity()));
        merged.resize(list.size() + fresh.size());
        std::merge(list.begin(), list.end(), fresh.begin(), fresh.end(), merged.begin());
        list.swap(merged);
    };
    merge_in(m_cvf, m_new_vf, m_merged_vf);
    merge_in(m_cee, m_new_ee, m_merged_ee);
}

void PrimitiveBroadphase::rebuild(double margin)
{
    const auto n = static_cast<std::uint32_t>(m_vbox.size());
    if (m_verlet && m_skin == 0.0) {  // a quarter of the mean edge box extent of the first call
        box_unions(m_vbox);
        double extent = 0.0;
        for (const Box& b : m_ebox) extent += (b.hi - b.lo).maxCoeff();
        extent = m_ebox.empty() ? 0.0 : extent / static_cast<double>(m_ebox.size());
        m_skin = std::isfinite(extent) ? m_skin_scale * std::max(0.25 * extent, margin) : margin;
        if (!(m_skin > 0.0)) m_skin = 1e-300;
    }
    Vec3 lo_c = Vec3::Constant(1e300);
    for (std::uint32_t p = 0; p < n; ++p) {
        const Vec3 ahead = m_verlet ? Vec3(m_ahead.col(p)) : Vec3::Zero();
        m_cbox[p].lo = m_vbox[p].lo.cwiseMin(m_vbox[p].lo + ahead).array() - m_skin;
        m_cbox[p].hi = m_vbox[p].hi.cwiseMax(m_vbox[p].hi + ahead).array() + m_skin;
        lo_c = lo_c.cwiseMin(m_cbox[p].lo);
    }
    m_origin = lo_c;
    box_unions(m_cbox);
    ++m_rebuilds;
    m_cached = true;
    m_cached_margin = margin;
    // Cell edge: the mean largest extent of an edge's box (at least one box per cell side).
    double extent = 0.0;
    for (const Box& b : m_ebox) extent += (b.hi - b.lo).maxCoeff();
    extent = m_ebox.empty() ? 1.0 : extent / static_cast<double>(m_ebox.size());
    m_inv_cell = extent > 0.0 && std::isfinite(extent) ? 1.0 / extent : 1.0;
    if (!std::isfinite(m_inv_cell)) m_inv_cell = 1.0;
    m_cvf.clear();
    m_cee.clear();
    m_box_tests = 0;
    if (m_cull == PrimitiveCull::tiles) {
        m_tiles->find(m_cbox, m_ebox, m_tbox, m_cvf, m_cee);
        m_box_tests = m_tiles->box_tests();
        const auto edges = static_cast<std::uint32_t>(m_edges.size());
        m_vf_sorter->sort(m_cvf, n, static_cast<std::uint32_t>(m_tris.size()));
        m_ee_sorter->sort(m_cee, edges, edges);
        if (m_verlet) {  // the cached boxes of the edges and triangles, for the partial rebuilds
            m_cebox.assign(m_ebox.begin(), m_ebox.end());
            m_ctbox.assign(m_tbox.begin(), m_tbox.end());
        }
        return;
    }
    grid_pairs(m_cbox, m_tbox, false, [&](std::uint32_t v, std::uint32_t f) {
        const Triangle& t = m_tris[f];
        if (t[0] != v && t[1] != v && t[2] != v) m_cvf.push_back({v, f});
    });
    grid_pairs(m_ebox, m_ebox, true, [&](std::uint32_t i, std::uint32_t j) {
        const Edge& p = m_edges[i];
        const Edge& q = m_edges[j];
        if (p.a != q.a && p.a != q.b && p.b != q.a && p.b != q.b) m_cee.push_back({std::min(i, j), std::max(i, j)});
    });
}

}  // namespace fixdec
