#include "core/collision/details/primitive_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fixdec::primitive_details {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr double kRelative = 1.0 + 0x1p-28;  // the widening of every rejecting test
constexpr double kAbsolute = 0x1p-1000;      // covers underflow in the squares
constexpr double kWideRadius = 0x1p+500;

// The distance from c to the farthest corner of b, squared.
double far_corner_sq(const PrimitiveBox& b, const Vec3& c)
{
    double s = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double d = std::max(std::fabs(b.lo[k] - c[k]), std::fabs(b.hi[k] - c[k]));
        s += d * d;
    }
    return s;
}

// The distance from c to the nearest point of b, squared (0 inside; NaN boxes give 0, and the box
// tests reject them).
double near_point_sq(const PrimitiveBox& b, const Vec3& c)
{
    double s = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double d = std::max({0.0, b.lo[k] - c[k], c[k] - b.hi[k]});
        s += d * d;
    }
    return s;
}

bool within(double sq, double radius) { return sq <= radius * radius * kRelative + kAbsolute; }

}  // namespace

PrimitiveTiles::PrimitiveTiles(const std::vector<Triangle>& triangles, const std::vector<Edge>& edges,
                               std::uint32_t vertices, std::uint32_t tile_triangles)
    : m_tris(triangles), m_edges(edges)
{
    const std::uint32_t cap = std::max<std::uint32_t>(1, tile_triangles);
    const auto nt = static_cast<std::uint32_t>(m_tris.size());
    // Vertex -> triangles holding it (each once), ascending.
    std::vector<std::uint32_t> off(static_cast<std::size_t>(vertices) + 1, 0), adj;
    const auto distinct = [](const Triangle& t, int k) { return (k == 0 || t[k] != t[0]) && (k < 2 || t[2] != t[1]); };
    for (const Triangle& t : m_tris)
        for (int k = 0; k < 3; ++k)
            if (distinct(t, k)) ++off[t[k] + 1];
    for (std::uint32_t v = 0; v < vertices; ++v) off[v + 1] += off[v];
    adj.resize(off[vertices]);
    {
        std::vector<std::uint32_t> at(off.begin(), off.end() - 1);
        for (std::uint32_t f = 0; f < nt; ++f)
            for (int k = 0; k < 3; ++k)
                if (distinct(m_tris[f], k)) adj[at[m_tris[f][k]]++] = f;
    }
    // Triangle patches, grown breadth-first.
    std::vector<std::uint32_t> tile_of(nt, kNone);
    m_t.reserve(nt);
    for (std::uint32_t seed = 0; seed < nt; ++seed) {
        if (tile_of[seed] != kNone) continue;
        const auto id = static_cast<std::uint32_t>(m_tiles.size());
        Tile tile;
        tile.t0 = static_cast<std::uint32_t>(m_t.size());
        m_t.push_back(seed);
        tile_of[seed] = id;
        for (std::size_t head = tile.t0; head < m_t.size() && m_t.size() - tile.t0 < cap; ++head) {
            const Triangle& t = m_tris[m_t[head]];
            for (int k = 0; k < 3; ++k)
                for (std::uint32_t a = off[t[k]]; a < off[t[k] + 1] && m_t.size() - tile.t0 < cap; ++a)
                    if (tile_of[adj[a]] == kNone) {
                        tile_of[adj[a]] = id;
                        m_t.push_back(adj[a]);
                    }
        }
        tile.t1 = static_cast<std::uint32_t>(m_t.size());
        m_tiles.push_back(tile);
    }
    // Vertices and edges: the tile of their lowest-index triangle; vertices of no triangle in
    // tiles of their own.
    std::vector<std::uint32_t> v_tile(vertices), e_tile(m_edges.size());
    std::uint32_t loose = 0;
    for (std::uint32_t v = 0; v < vertices; ++v) {
        if (off[v] < off[v + 1]) {
            v_tile[v] = tile_of[adj[off[v]]];
            continue;
        }
        if (loose % cap == 0) m_tiles.push_back(Tile{});
        ++loose;
        v_tile[v] = static_cast<std::uint32_t>(m_tiles.size() - 1);
        m_tiles.back().t0 = m_tiles.back().t1 = nt;
    }
    for (std::size_t e = 0; e < m_edges.size(); ++e) {
        const Edge& ed = m_edges[e];
        std::uint32_t best = kNone;
        for (std::uint32_t a = off[ed.a]; a < off[ed.a + 1] && best == kNone; ++a) {
            const Triangle& t = m_tris[adj[a]];
            if (t[0] == ed.b || t[1] == ed.b || t[2] == ed.b) best = adj[a];
        }
        e_tile[e] = tile_of[best];  // every mesh edge lies in a triangle
    }
    const auto bucket = [&](const std::vector<std::uint32_t>& of, std::vector<std::uint32_t>& out,
                            std::uint32_t Tile::*begin, std::uint32_t Tile::*end) {
        std::vector<std::uint32_t> count(m_tiles.size() + 1, 0);
        for (std::uint32_t t : of) ++count[t + 1];
        for (std::size_t t = 0; t < m_tiles.size(); ++t) {
            count[t + 1] += count[t];
            m_tiles[t].*begin = count[t];
            m_tiles[t].*end = count[t + 1];
        }
        out.resize(of.size());
        for (std::uint32_t i = 0; i < of.size(); ++i) out[count[of[i]]++] = i;
    };
    bucket(v_tile, m_v, &Tile::v0, &Tile::v1);
    bucket(e_tile, m_e, &Tile::e0, &Tile::e1);
    m_tile_of_v = std::move(v_tile);
    m_tile_of_e = std::move(e_tile);
    m_tile_of_t = std::move(tile_of);
    m_sweep.reserve(m_tiles.size());
    m_wide.reserve(m_tiles.size());
    // A tile holds at most cap triangles, 3 cap edges and 3 cap vertices (cap for a tile of
    // loose vertices): survivors never outgrow this.
    for (Survivors* s : {&m_sa, &m_sb}) {
        s->v.reserve(3 * static_cast<std::size_t>(cap));
        s->e.reserve(3 * static_cast<std::size_t>(cap));
        s->t.reserve(cap);
    }
    m_fv.reserve(m_v.size());
    m_fe.reserve(m_e.size());
    m_ft.reserve(m_t.size());
    m_bits.resize((3 * static_cast<std::size_t>(cap) + 63) / 64);
}

void PrimitiveTiles::measure(Tile& tile, const std::vector<PrimitiveBox>& vbox, const std::vector<PrimitiveBox>& ebox,
                             const std::vector<PrimitiveBox>& tbox)
{
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    bool finite = true;
    const auto over = [&](auto&& fn) {
        for (std::uint32_t i = tile.v0; i < tile.v1; ++i) fn(vbox[m_v[i]]);
        for (std::uint32_t i = tile.e0; i < tile.e1; ++i) fn(ebox[m_e[i]]);
        for (std::uint32_t i = tile.t0; i < tile.t1; ++i) fn(tbox[m_t[i]]);
    };
    over([&](const PrimitiveBox& b) {
        finite = finite && b.lo.allFinite() && b.hi.allFinite();
        lo = lo.cwiseMin(b.lo);
        hi = hi.cwiseMax(b.hi);
    });
    for (std::uint32_t i = tile.v0; i < tile.v1; ++i) m_fv.set(i, FloatBox::of(vbox[m_v[i]]), m_v[i]);
    for (std::uint32_t i = tile.e0; i < tile.e1; ++i) m_fe.set(i, FloatBox::of(ebox[m_e[i]]), m_e[i]);
    for (std::uint32_t i = tile.t0; i < tile.t1; ++i) m_ft.set(i, FloatBox::of(tbox[m_t[i]]), m_t[i]);
    tile.wide = !finite;
    if (tile.wide) return;
    tile.box = {lo, hi};
    tile.fbox = FloatBox::of(tile.box);
    tile.c = 0.5 * lo + 0.5 * hi;
    double r2 = 0.0;
    over([&](const PrimitiveBox& b) { r2 = std::max(r2, far_corner_sq(b, tile.c)); });
    tile.radius = std::sqrt(r2 * kRelative + kAbsolute);
    tile.wide = !(tile.radius <= kWideRadius);
}

// The float test first (it rejects exactly: box_lanes.hpp), then the double box and sphere tests.
void PrimitiveTiles::filter(const Tile& own, const Tile& other, Survivors& s, const std::vector<PrimitiveBox>& vbox,
                            const std::vector<PrimitiveBox>& ebox, const std::vector<PrimitiveBox>& tbox)
{
    s.v.clear();
    s.e.clear();
    s.t.clear();
    const auto side = [&](const BoxLanes& lanes, std::uint32_t begin, std::uint32_t end,
                          const std::vector<PrimitiveBox>& boxes, BoxLanes& out) {
        if (other.wide) {
            for (std::uint32_t i = begin; i < end; ++i) out.push_from(lanes, i);
            return;
        }
        lanes.overlap_bits(other.fbox, begin, end, m_bits.data());
        for_each_bit(end - begin, [&](std::size_t k) {
            const std::size_t i = begin + k;
            const PrimitiveBox& b = boxes[lanes.id(i)];
            if (boxes_overlap(b, other.box) && within(near_point_sq(b, other.c), other.radius)) out.push_from(lanes, i);
        });
    };
    side(m_fv, own.v0, own.v1, vbox, s.v);
    side(m_fe, own.e0, own.e1, ebox, s.e);
    side(m_ft, own.t0, own.t1, tbox, s.t);
}

// Each box [a0, a1) of `a` against the boxes [b0, b1) of `b` (with later_only, the same lanes and
// only the boxes after it): the float tests of one box in one vectorized pass, then for each that
// passed the admissibility of the pair (no shared vertex: ids only, cheaper than the boxes, and
// most pairs of neighbouring primitives that pass share one) and the double test; on(id, id) for
// the admissible pairs whose boxes overlap.
template <class Admissible, class On>
void PrimitiveTiles::each_overlap(const BoxLanes& a, std::size_t a0, std::size_t a1,
                                  const std::vector<PrimitiveBox>& abox, const BoxLanes& b, std::size_t b0,
                                  std::size_t b1, const std::vector<PrimitiveBox>& bbox, bool later_only,
                                  Admissible&& admissible, On&& on)
{
    for (std::size_t i = a0; i < a1; ++i) {
        const std::size_t begin = later_only ? i + 1 : b0;
        if (begin >= b1) continue;
        m_box_tests += b1 - begin;
        b.overlap_bits(a.box(i), begin, b1, m_bits.data());
        const std::uint32_t ia = a.id(i);
        const PrimitiveBox& p = abox[ia];
        for_each_bit(b1 - begin, [&](std::size_t k) {
            const std::uint32_t ib = b.id(begin + k);
            if (admissible(ia, ib) && boxes_overlap(p, bbox[ib])) on(ia, ib);
        });
    }
}

void PrimitiveTiles::vf_overlaps(const BoxLanes& vl, std::size_t v0, std::size_t v1, const BoxLanes& tl, std::size_t t0,
                                 std::size_t t1, const std::vector<PrimitiveBox>& vbox,
                                 const std::vector<PrimitiveBox>& tbox, std::vector<VertexFaceCandidate>& vf)
{
    each_overlap(
        vl, v0, v1, vbox, tl, t0, t1, tbox, false,
        [&](std::uint32_t v, std::uint32_t f) { return admissible_vf(v, f); },
        [&](std::uint32_t v, std::uint32_t f) {
            vf.push_back({v, f});
        });
}

void PrimitiveTiles::ee_overlaps(const BoxLanes& a, std::size_t a0, std::size_t a1, const BoxLanes& b, std::size_t b0,
                                 std::size_t b1, bool later_only, const std::vector<PrimitiveBox>& ebox,
                                 std::vector<EdgeEdgeCandidate>& ee)
{
    each_overlap(
        a, a0, a1, ebox, b, b0, b1, ebox, later_only,
        [&](std::uint32_t p, std::uint32_t q) { return admissible_ee(p, q); },
        [&](std::uint32_t p, std::uint32_t q) {
            ee.push_back({std::min(p, q), std::max(p, q)});
        });
}

void PrimitiveTiles::pair(const Survivors& a, const Survivors& b, const std::vector<PrimitiveBox>& vbox,
                          const std::vector<PrimitiveBox>& ebox, const std::vector<PrimitiveBox>& tbox,
                          std::vector<VertexFaceCandidate>& vf, std::vector<EdgeEdgeCandidate>& ee)
{
    vf_overlaps(a.v, 0, a.v.size(), b.t, 0, b.t.size(), vbox, tbox, vf);
    vf_overlaps(b.v, 0, b.v.size(), a.t, 0, a.t.size(), vbox, tbox, vf);
    ee_overlaps(a.e, 0, a.e.size(), b.e, 0, b.e.size(), false, ebox, ee);
}

void PrimitiveTiles::self_pair(const Tile& tile, const std::vector<PrimitiveBox>& vbox,
                               const std::vector<PrimitiveBox>& ebox, const std::vector<PrimitiveBox>& tbox,
                               std::vector<VertexFaceCandidate>& vf, std::vector<EdgeEdgeCandidate>& ee)
{
    vf_overlaps(m_fv, tile.v0, tile.v1, m_ft, tile.t0, tile.t1, vbox, tbox, vf);
    ee_overlaps(m_fe, tile.e0, tile.e1, m_fe, tile.e0, tile.e1, true, ebox, ee);
}

void PrimitiveTiles::find(const std::vector<PrimitiveBox>& vbox, const std::vector<PrimitiveBox>& ebox,
                          const std::vector<PrimitiveBox>& tbox, std::vector<VertexFaceCandidate>& vf,
                          std::vector<EdgeEdgeCandidate>& ee)
{
    m_box_tests = m_tile_pairs = 0;
    m_sweep.clear();
    m_wide.clear();
    for (std::uint32_t t = 0; t < m_tiles.size(); ++t) {
        measure(m_tiles[t], vbox, ebox, tbox);
        (m_tiles[t].wide ? m_wide : m_sweep).push_back(t);
    }
    std::sort(m_sweep.begin(), m_sweep.end(), [&](std::uint32_t a, std::uint32_t b) {
        const double la = m_tiles[a].box.lo.x(), lb = m_tiles[b].box.lo.x();
        return la < lb || (la == lb && a < b);
    });
    for (std::size_t i = 0; i < m_sweep.size(); ++i) {
        const Tile& a = m_tiles[m_sweep[i]];
        for (std::size_t j = i + 1; j < m_sweep.size(); ++j) {
            const Tile& b = m_tiles[m_sweep[j]];
            if (b.box.lo.x() > a.box.hi.x()) break;
            if (tiles_meet(a, b)) tile_pair(a, b, vbox, ebox, tbox, vf, ee);
        }
    }
    for (std::size_t w = 0; w < m_wide.size(); ++w)
        for (std::uint32_t t = 0; t < m_tiles.size(); ++t)
            if (t != m_wide[w] && (!m_tiles[t].wide || t > m_wide[w]))
                tile_pair(m_tiles[m_wide[w]], m_tiles[t], vbox, ebox, tbox, vf, ee);
    for (const Tile& t : m_tiles) {
        ++m_tile_pairs;
        self_pair(t, vbox, ebox, tbox, vf, ee);
    }
}

bool PrimitiveTiles::tiles_meet(const Tile& a, const Tile& b) const
{
    if (a.wide || b.wide) return true;
    return boxes_overlap(a.box, b.box) && within((a.c - b.c).squaredNorm(), a.radius + b.radius);
}

void PrimitiveTiles::tile_pair(const Tile& a, const Tile& b, const std::vector<PrimitiveBox>& vbox,
                               const std::vector<PrimitiveBox>& ebox, const std::vector<PrimitiveBox>& tbox,
                               std::vector<VertexFaceCandidate>& vf, std::vector<EdgeEdgeCandidate>& ee)
{
    ++m_tile_pairs;
    filter(a, b, m_sa, vbox, ebox, tbox);
    if (m_sa.v.empty() && m_sa.e.empty() && m_sa.t.empty()) return;
    filter(b, a, m_sb, vbox, ebox, tbox);
    pair(m_sa, m_sb, vbox, ebox, tbox, vf, ee);
}

void PrimitiveTiles::find_partial(const std::vector<std::uint32_t>& dirty, const std::vector<std::uint8_t>& is_dirty,
                                  const std::vector<PrimitiveBox>& vbox, const std::vector<PrimitiveBox>& ebox,
                                  const std::vector<PrimitiveBox>& tbox, std::vector<VertexFaceCandidate>& vf,
                                  std::vector<EdgeEdgeCandidate>& ee)
{
    m_box_tests = m_tile_pairs = 0;
    for (const std::uint32_t d : dirty) measure(m_tiles[d], vbox, ebox, tbox);
    for (const std::uint32_t d : dirty) {
        const Tile& a = m_tiles[d];
        for (std::uint32_t t = 0; t < m_tiles.size(); ++t) {
            if (t == d || (is_dirty[t] && t < d)) continue;  // two dirty tiles once, from the lower id
            const Tile& b = m_tiles[t];
            if (tiles_meet(a, b)) tile_pair(a, b, vbox, ebox, tbox, vf, ee);
        }
        ++m_tile_pairs;
        self_pair(a, vbox, ebox, tbox, vf, ee);
    }
}

}  // namespace fixdec::primitive_details
