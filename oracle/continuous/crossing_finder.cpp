#include "oracle/continuous/crossing_finder.hpp"

#include "oracle/continuous/pair_contact.hpp"
#include "oracle/continuous/separation_filter.hpp"
#include "oracle/details/float_lanes.hpp"
#include "oracle/details/ulp.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <tuple>

namespace fixdec::oracle {
namespace {

using lanes::LaneMask;
using lanes::Lanes;
using lanes::load;
using lanes::store;

void extend(Aabb& a, const Aabb& b)
{
    for (int k = 0; k < 3; ++k) {
        a.lo[k] = std::min(a.lo[k], b.lo[k]);
        a.hi[k] = std::max(a.hi[k], b.hi[k]);
    }
}

bool contains(const Aabb& box, const Positions& x, Eigen::Index v)
{
    for (int k = 0; k < 3; ++k)
        if (!(box.lo[k] <= x(k, v) && x(k, v) <= box.hi[k])) return false;
    return true;
}

// The boxes of the triangles and edges as unions of their vertices' boxes.
void primitive_boxes(const std::vector<Aabb>& vertex, const std::vector<Triangle>& F,
                     const std::vector<std::array<std::uint32_t, 2>>& E, std::vector<Aabb>& face,
                     std::vector<Aabb>& edge)
{
    face.resize(F.size());
    for (std::size_t f = 0; f < F.size(); ++f) {
        face[f] = vertex[F[f][0]];
        extend(face[f], vertex[F[f][1]]);
        extend(face[f], vertex[F[f][2]]);
    }
    edge.resize(E.size());
    for (std::size_t e = 0; e < E.size(); ++e) {
        edge[e] = vertex[E[e][0]];
        extend(edge[e], vertex[E[e][1]]);
    }
}

Vec3 col(const Positions& x, std::uint32_t i) { return x.col(i); }

// An upper bound on |b - a| (coordinates within 1e150, check_crossing_input: no overflow).
// Relative errors: 2^-53 in each difference, 3 * 2^-53 in the sum of squares, 1.5 * 2^-53 more
// in the square root, 2^-53 in the product, all covered by 1 + 1e-15; underflowing squares (a
// difference below 1e-154) by the absolute 1e-150. 0 when a == b.
double distance_above(const Positions& xa, const Positions& xb, Eigen::Index v)
{
    const double dx = xb(0, v) - xa(0, v), dy = xb(1, v) - xa(1, v), dz = xb(2, v) - xa(2, v);
    if (dx == 0.0 && dy == 0.0 && dz == 0.0) return 0.0;
    return std::sqrt(dx * dx + dy * dy + dz * dz) * (1.0 + 1e-15) + 1e-150;
}

// Sums of four nonnegative doubles rounded up (the true sum at most fl(sum) (1 + 3 * 2^-53))
// and, with a gap, down (fl(fl(s) + gap) at most (s + gap)(1 + 4 * 2^-53), times 1 - 1e-15 with
// its rounding: below s + gap). Both finite for finite arguments.
double sum_above(double a, double b, double c, double d) { return (a + b + c + d) * (1.0 + 1e-15); }
double gap_plus_sum_below(double gap, double a, double b, double c, double d)
{
    return (gap + (a + b + c + d)) * (1.0 - 1e-15);
}

// Still apart by the change of the pair's shape since a certificate (gap g along a fixed unit
// axis u at its positions c, shape R_m(c) = x_m(c) - x_0(c), m = 1..3): at positions x, for
// vertices i of one primitive and j of the other, u . (x_j - x_i) = u . (x_j(c) - x_i(c)) +
// u . (D_j - D_i) with D_m = (x_m - x_0) - R_m(c) (D_0 = 0: a common translation cancels), so
// the gap at x is at least g - |D_i| - |D_j| >= g - sum_m |D_m|_1. Along a call's linear
// motion each D_m is affine in t, so the sum is convex and its largest value is at x_t0 or
// x_t1: both below g keep the pair apart on the whole call.
//
// The shape is kept in floats b (64-byte certificates): R_m(c) = b + (b's distance from it),
// and the certificate's budget is the gap less that distance's certified sum (shape_budget:
// the double difference r's own rounding, u |r|, and |b - r|), so the test below bounds the
// change against b as if b were the exact shape.
//
// Rounding (u = 2^-53), per component: a = fl(x_m - x_0), the stored b, d = fl(a - b): |D| <=
// |d| (1 + 2u) + 1.0001 u (|a| + |b|), and |a| <= |d| (1 + u) + |b|, so |D| <= |d| (1 + 3.01 u)
// + 2.0002 u |b|. With S = fl(sum |d|) and B = fl(sum |b|) (nine terms each: true sums within
// 1 + 8.08 u), sum |D| <= S (1 + 11.2 u) + 2.0002 u (1 + 9e-16) B. So shape_budget keeps
// g - 2.3e-16 B - 1e-300 rounded down (the last term for underflowing products), and the test
// is fl(S (1 + 1.5e-15)) < budget. Coordinates are finite and within 1e150
// (check_crossing_input): nothing overflows; a difference that underflows is exact.
double shape_budget(const Positions& x, const std::array<std::uint32_t, 4>& ids, double gap, float* shape)
{
    double B = 0.0, C = 0.0, R = 0.0;
    for (int m = 0; m < 3; ++m)
        for (int k = 0; k < 3; ++k) {
            const double r = x(k, ids[m + 1]) - x(k, ids[0]);
            if (!(std::abs(r) <= 1e30)) return 0.0;  // beyond what a float holds: no certificate
            shape[3 * m + k] = static_cast<float>(r);
            const double b = shape[3 * m + k];
            B += std::abs(b);
            C += std::abs(b - r);
            R += std::abs(r);
        }
    // sum |b - R_exact| <= C (1 + 2u) + u (1 + 2u) R, each sum of nine within 1 + 8.08 u.
    const double stored = (C * (1.0 + 3e-16) + 1.12e-16 * R) * (1.0 + 1e-15) + 1e-300;
    const double budget = (gap - stored - 2.3e-16 * B - 1e-300) * (1.0 - 1e-15);
    return budget > 0.0 ? budget : 0.0;
}

// `start` false: the start positions need no test. They are the end positions of the previous
// call, and that call found the pair apart by this certificate (by its travel threshold or its
// shape, or made it there): separated along the certificate's axis at that end. Separation
// along one fixed axis at both ends of a linear motion holds in between (each vertex pair's
// projected distance is linear in t), so the end's test alone decides the call.
bool shape_still_apart(const Positions& x_t0, const Positions& x_t1, const std::array<std::uint32_t, 4>& ids,
                       const float* shape, double budget, bool start)
{
    for (const Positions* x : {&x_t0, &x_t1}) {
        if (x == &x_t0 && !start) continue;
        double S = 0.0;
        for (int m = 0; m < 3; ++m)
            for (int k = 0; k < 3; ++k) S += std::abs(((*x)(k, ids[m + 1]) - (*x)(k, ids[0])) - shape[3 * m + k]);
        if (!(S * (1.0 + 1.5e-15) < budget)) return false;
    }
    return true;
}

// No contact, in a result slot.
constexpr double kNoContact = -1.0;

// The deciding-step code of a pair decided by its still-apart threshold (after ContactPath's).
constexpr std::uint8_t kStillApart = static_cast<std::uint8_t>(ContactPath::exact) + 1;
constexpr std::uint8_t kStillApartShape = kStillApart + 1;  // by its shape's change, not travel

// The axis whose gap at t = 1 a pair decided "no contact" tries for a still-apart threshold:
// its separating axis, or for a pair never coplanar the normal at t = 1 (a vertex above a
// face, an edge above another: stacked layers); -1: none.
int margin_axis(const PairContact& c, int normal_at_end)
{
    if (c.path == ContactPath::separating_axis) return c.axis;
    if (c.path == ContactPath::never_coplanar) return normal_at_end;
    return -1;
}

// Pairs per parallel task: enough work to amortize the scheduling.
constexpr std::size_t kGrain = 64;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

void CrossingFinder::set_mesh(std::size_t n, const std::vector<Triangle>& F)
{
    if (m_cache_valid && n == m_vertices && F == m_triangles) return;
    m_vertices = n;
    m_triangles = F;
    m_cache_valid = false;
    // Nothing of another mesh's pairs is carried into the next rebuild.
    m_vf.clear();
    m_ee.clear();
    // Each mesh edge once; the (i, i) "edge" of a triangle that repeats a vertex is no edge.
    m_edges.clear();
    for (const Triangle& t : F)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (a != b) m_edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(m_edges.begin(), m_edges.end());
    m_edges.erase(std::unique(m_edges.begin(), m_edges.end()), m_edges.end());
    // Each vertex's faces and edges (a face that repeats a vertex lists it once).
    const auto csr = [n](std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& items, std::size_t count,
                         auto&& vertices_of) {
        begin.assign(n + 1, 0);
        for (std::size_t i = 0; i < count; ++i) vertices_of(i, [&](std::uint32_t v) { ++begin[v + 1]; });
        for (std::size_t v = 0; v < n; ++v) begin[v + 1] += begin[v];
        items.resize(begin[n]);
        std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
        for (std::size_t i = 0; i < count; ++i)
            vertices_of(i, [&](std::uint32_t v) { items[fill[v]++] = static_cast<std::uint32_t>(i); });
    };
    csr(m_vertex_face_begin, m_vertex_faces, F.size(), [&](std::size_t f, auto&& add) {
        const Triangle& t = F[f];
        add(t[0]);
        if (t[1] != t[0]) add(t[1]);
        if (t[2] != t[0] && t[2] != t[1]) add(t[2]);
    });
    csr(m_vertex_edge_begin, m_vertex_edges, m_edges.size(), [&](std::size_t e, auto&& add) {
        add(m_edges[e][0]);
        add(m_edges[e][1]);
    });
    m_dirty_vertices.clear();
    m_dirty_faces.clear();
    m_dirty_edges.clear();
    m_dirty_vertex.assign(n, 0);
    m_dirty_face.assign(F.size(), 0);
    m_dirty_edge.assign(m_edges.size(), 0);
    m_now_vertex.assign(n, 0);
    m_now_face.assign(F.size(), 0);
    m_now_edge.assign(m_edges.size(), 0);
}

// The certificates and hints of the pairs that a full rebuild finds again, from the list it
// replaces (grouped by first index: counting sort): a shape certificate does not depend on the
// travel, which restarts, so it holds on; its travel threshold is dropped. A hint only orders
// the steps. Returns how many certificates were carried.
std::uint64_t CrossingFinder::carry_over(const std::vector<IndexPair>& old, const std::vector<StillApart>& old_apart,
                                         const std::vector<PairHint>& old_hint, std::size_t firsts,
                                         const std::vector<IndexPair>& now, std::vector<StillApart>& apart,
                                         std::vector<PairHint>& hint)
{
    if (old.empty() || now.empty()) return 0;
    m_carry_begin.assign(firsts + 1, 0);
    for (const IndexPair& p : old) ++m_carry_begin[p.first + 1];
    for (std::size_t i = 0; i < firsts; ++i) m_carry_begin[i + 1] += m_carry_begin[i];
    m_carry_order.resize(old.size());
    for (std::uint32_t k = 0; k < old.size(); ++k) m_carry_order[m_carry_begin[old[k].first]++] = k;
    for (std::size_t i = firsts; i > 0; --i) m_carry_begin[i] = m_carry_begin[i - 1];  // back to the starts
    m_carry_begin[0] = 0;
    std::uint64_t carried = 0;
    for (std::size_t k = 0; k < now.size(); ++k)
        for (std::uint32_t i = m_carry_begin[now[k].first]; i < m_carry_begin[now[k].first + 1]; ++i) {
            const std::uint32_t o = m_carry_order[i];
            if (old[o].second != now[k].second) continue;
            hint[k] = old_hint[o];
            if (old_apart[o].budget > 0.0) {
                apart[k] = old_apart[o];
                apart[k].threshold = 0.0;
                ++carried;
            }
            break;
        }
    return carried;
}

void CrossingFinder::SortedBoxes::build(const std::vector<std::uint32_t>& ids, const std::vector<Aabb>& boxes)
{
    items.clear();
    width = 0.0;
    for (const std::uint32_t id : ids) {
        items.push_back({boxes[id].lo[0], id});
        width = std::max(width, boxes[id].hi[0] - boxes[id].lo[0]);
    }
    std::sort(items.begin(), items.end());
    // At least every box's exact width (the difference was rounded to nearest).
    width = next_up(width);
}

// A box j overlapping b along x has lo_j <= b.hi and lo_j >= b.lo - (hi_j - lo_j) >= b.lo -
// width; the key is that bound rounded down, so no such box is before it.
template <class F>
void CrossingFinder::SortedBoxes::query(const Aabb& b, const std::vector<Aabb>& boxes, F&& f) const
{
    const double key = next_down(b.lo[0] - width);
    auto it = std::lower_bound(items.begin(), items.end(), key,
                               [](const std::pair<double, std::uint32_t>& item, double x) { return item.first < x; });
    for (; it != items.end() && it->first <= b.hi[0]; ++it)
        if (boxes[it->second].overlaps(b)) f(it->second);
}

// Cells of about the mean box's largest extent over the boxes' bounds, at most 2^21 cells.
void CrossingFinder::BoxGrid::build(const std::vector<Aabb>& boxes)
{
    Aabb all = boxes.empty() ? Aabb{} : boxes[0];
    double extent = 0.0;
    for (const Aabb& b : boxes) {
        extend(all, b);
        extent += std::max({b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]});
    }
    double size = boxes.empty() ? 1.0 : extent / static_cast<double>(boxes.size());
    for (int k = 0; k < 3; ++k) size = std::max(size, (all.hi[k] - all.lo[k]) / 128.0);
    if (!(size > 0.0) || !std::isfinite(size)) size = 1.0;
    origin = all.lo;
    inv_cell = 1.0 / size;
    for (int k = 0; k < 3; ++k) dims[k] = std::clamp(static_cast<int>((all.hi[k] - all.lo[k]) * inv_cell) + 1, 1, 129);
    const std::size_t cells = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
    const auto for_cells = [&](const Aabb& b, auto&& f) {
        const int x0 = cell(0, b.lo[0]), x1 = cell(0, b.hi[0]), y0 = cell(1, b.lo[1]), y1 = cell(1, b.hi[1]);
        const int z0 = cell(2, b.lo[2]), z1 = cell(2, b.hi[2]);
        for (int z = z0; z <= z1; ++z)
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) f((static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x);
    };
    begin.assign(cells + 1, 0);
    for (const Aabb& b : boxes) for_cells(b, [&](std::size_t c) { ++begin[c + 1]; });
    for (std::size_t c = 0; c < cells; ++c) begin[c + 1] += begin[c];
    items.resize(begin[cells]);
    fill.assign(begin.begin(), begin.end() - 1);
    for (std::size_t j = 0; j < boxes.size(); ++j)
        for_cells(boxes[j], [&](std::size_t c) { items[fill[c]++] = static_cast<std::uint32_t>(j); });
}

// A monotone function of x (so a point of a box is in a cell the box was binned in).
int CrossingFinder::BoxGrid::cell(int k, double x) const
{
    const double c = (x - origin[k]) * inv_cell;
    if (!(c >= 0.0)) return 0;  // NaN cannot happen (finite input), -inf neither
    return c >= dims[k] - 1 ? dims[k] - 1 : static_cast<int>(c);
}

// Each overlapping box once: from the cell holding the lower corner of the two boxes'
// intersection (a point of both, so in a cell both were binned in or visit).
template <class F>
void CrossingFinder::BoxGrid::query(const Aabb& b, const std::vector<Aabb>& boxes,
                                    const std::vector<std::uint8_t>& skip, F&& f) const
{
    const int x0 = cell(0, b.lo[0]), x1 = cell(0, b.hi[0]), y0 = cell(1, b.lo[1]), y1 = cell(1, b.hi[1]);
    const int z0 = cell(2, b.lo[2]), z1 = cell(2, b.hi[2]);
    for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const std::size_t c = (static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x;
                for (std::uint32_t i = begin[c]; i < begin[c + 1]; ++i) {
                    const std::uint32_t j = items[i];
                    if (skip[j] || !boxes[j].overlaps(b)) continue;
                    if (cell(0, std::max(b.lo[0], boxes[j].lo[0])) != x ||
                        cell(1, std::max(b.lo[1], boxes[j].lo[1])) != y ||
                        cell(2, std::max(b.lo[2], boxes[j].lo[2])) != z)
                        continue;
                    f(j);
                }
            }
}

bool CrossingFinder::find_escaped(const Positions& x_t0, const Positions& x_t1)
{
    m_escaped.clear();
    if (!m_cache_valid) return false;
    for (Eigen::Index v = 0; v < x_t0.cols(); ++v) {
        const Aabb& box = m_cached_vertex[static_cast<std::size_t>(v)];
        if (!contains(box, x_t0, v) || !contains(box, x_t1, v)) m_escaped.push_back(static_cast<std::uint32_t>(v));
    }
    return true;
}

// The swept box, reaching kAhead steps further along the motion, grown by the margin and the
// vertex's own motion (each bound rounded outward: inflated()).
Aabb CrossingFinder::cached_box(const Positions& x_t0, const Positions& x_t1, std::size_t v) const
{
    const Vec3 a = x_t0.col(static_cast<Eigen::Index>(v)), b = x_t1.col(static_cast<Eigen::Index>(v));
    Aabb box = aabb_of(a, b);
    if (m_margin <= 0.0) return box;
    const Vec3 d = b - a;
    const Vec3 ahead = b + kAhead * d;
    for (int k = 0; k < 3; ++k) {
        box.lo[k] = std::min(box.lo[k], ahead[k]);
        box.hi[k] = std::max(box.hi[k], ahead[k]);
    }
    return inflated(box, m_margin * m_mean_edge + d.cwiseAbs().maxCoeff());
}

void CrossingFinder::rebuild(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F)
{
    ++m_stats.rebuilds;
    const std::size_t n = m_vertices;
    double edge_sum = 0.0;
    for (const Edge& e : m_edges) edge_sum += (x_t0.col(e[0]) - x_t0.col(e[1])).norm();
    m_mean_edge = m_edges.empty() ? 0.0 : edge_sum / static_cast<double>(m_edges.size());
    m_cached_vertex.resize(n);
    for (std::size_t v = 0; v < n; ++v) m_cached_vertex[v] = cached_box(x_t0, x_t1, v);
    primitive_boxes(m_cached_vertex, F, m_edges, m_cached_face, m_cached_edge);
    // The list being replaced, for carry_over.
    m_old_vf.swap(m_vf);
    m_old_ee.swap(m_ee);
    m_old_vf_apart.swap(m_vf_apart);
    m_old_ee_apart.swap(m_ee_apart);
    m_old_vf_hint.swap(m_vf_hint);
    m_old_ee_hint.swap(m_ee_hint);
    // The grids (for this search and later partial rebuilds), and nothing dirty.
    tbb::parallel_invoke([&] { m_vertex_grid.build(m_cached_vertex); }, [&] { m_face_grid.build(m_cached_face); },
                         [&] { m_edge_grid.build(m_cached_edge); });
    for (const std::uint32_t v : m_dirty_vertices) m_dirty_vertex[v] = 0;
    for (const std::uint32_t f : m_dirty_faces) m_dirty_face[f] = 0;
    for (const std::uint32_t e : m_dirty_edges) m_dirty_edge[e] = 0;
    m_dirty_vertices.clear();
    m_dirty_faces.clear();
    m_dirty_edges.clear();

    // Vertex-face (the vertex is no corner of the face): each vertex's box against the face
    // grid; edge-edge (no shared vertex, each unordered pair once as (low, high)): one
    // OverlapFinder pass over the edge boxes (a grid query per edge would meet each pair from
    // both sides, and costs twice its instructions). Side by side.
    tbb::parallel_invoke(
        [&] {
            m_vf.clear();
            for (std::uint32_t v = 0; v < n; ++v)
                m_face_grid.query(m_cached_vertex[v], m_cached_face, m_dirty_face, [&](std::uint32_t f) {
                    const Triangle& t = F[f];
                    if (v != t[0] && v != t[1] && v != t[2]) m_vf.push_back({v, f});
                });
        },
        [&] {
            m_ee_finder.self_pairs(m_cached_edge, m_ee);
            m_ee.erase(std::remove_if(m_ee.begin(), m_ee.end(),
                                      [&](const IndexPair& p) {
                                          const Edge& a = m_edges[p.first];
                                          const Edge& b = m_edges[p.second];
                                          return a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1];
                                      }),
                       m_ee.end());
            for (IndexPair& p : m_ee)
                if (p.first > p.second) std::swap(p.first, p.second);
        });
    m_vf_hint.assign(m_vf.size(), PairHint{});
    m_ee_hint.assign(m_ee.size(), PairHint{});
    m_vf_apart.assign(m_vf.size(), StillApart{});
    m_ee_apart.assign(m_ee.size(), StillApart{});
    m_stats.carried_over +=
        carry_over(m_old_vf, m_old_vf_apart, m_old_vf_hint, n, m_vf, m_vf_apart, m_vf_hint) +
        carry_over(m_old_ee, m_old_ee_apart, m_old_ee_hint, m_edges.size(), m_ee, m_ee_apart, m_ee_hint);
    // Not sorted: find() orders its (few) crossings itself.
    m_stats.vertex_face_candidates = m_vf.size();
    m_stats.edge_edge_candidates = m_ee.size();
    m_cache_valid = true;
}

void CrossingFinder::partial_rebuild(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F)
{
    ++m_stats.partial_rebuilds;
    // The escaped vertices' new boxes, and their faces' and edges'; all of them dirty.
    m_now_faces.clear();
    m_now_edges.clear();
    for (const std::uint32_t v : m_escaped) {
        m_cached_vertex[v] = cached_box(x_t0, x_t1, v);
        m_now_vertex[v] = 1;
        if (!m_dirty_vertex[v]) m_dirty_vertices.push_back(v);
        m_dirty_vertex[v] = 1;
    }
    for (const std::uint32_t v : m_escaped) {
        for (std::uint32_t i = m_vertex_face_begin[v]; i < m_vertex_face_begin[v + 1]; ++i) {
            const std::uint32_t f = m_vertex_faces[i];
            if (m_now_face[f]) continue;
            m_now_face[f] = 1;
            m_now_faces.push_back(f);
            const Triangle& t = F[f];
            m_cached_face[f] = m_cached_vertex[t[0]];
            extend(m_cached_face[f], m_cached_vertex[t[1]]);
            extend(m_cached_face[f], m_cached_vertex[t[2]]);
            if (!m_dirty_face[f]) m_dirty_faces.push_back(f);
            m_dirty_face[f] = 1;
        }
        for (std::uint32_t i = m_vertex_edge_begin[v]; i < m_vertex_edge_begin[v + 1]; ++i) {
            const std::uint32_t e = m_vertex_edges[i];
            if (m_now_edge[e]) continue;
            m_now_edge[e] = 1;
            m_now_edges.push_back(e);
            m_cached_edge[e] = m_cached_vertex[m_edges[e][0]];
            extend(m_cached_edge[e], m_cached_vertex[m_edges[e][1]]);
            if (!m_dirty_edge[e]) m_dirty_edges.push_back(e);
            m_dirty_edge[e] = 1;
        }
    }
    // Drop the changed primitives' pairs (with their hints and certificates): each one's place
    // taken by the list's last pair, so only the dropped ones cost a move (the list's order
    // does not matter: find() orders its crossings itself).
    const auto drop = [](auto& pairs, auto& apart, auto& hint, auto&& dropped) {
        for (std::size_t k = 0; k < pairs.size();) {
            if (!dropped(pairs[k])) {
                ++k;
                continue;
            }
            pairs[k] = pairs.back();
            apart[k] = apart.back();
            hint[k] = hint.back();
            pairs.pop_back();
            apart.pop_back();
            hint.pop_back();
        }
    };
    drop(m_vf, m_vf_apart, m_vf_hint,
         [&](const IndexPair& p) { return m_now_vertex[p.first] || m_now_face[p.second]; });
    drop(m_ee, m_ee_apart, m_ee_hint, [&](const IndexPair& p) { return m_now_edge[p.first] || m_now_edge[p.second]; });
    // Their pairs again: against the clean primitives through the grids, against the dirty ones
    // (sorted by their lower x bound) directly. A pair of two changed primitives is found from
    // one side only.
    m_sorted_dirty_vertices.build(m_dirty_vertices, m_cached_vertex);
    m_sorted_dirty_faces.build(m_dirty_faces, m_cached_face);
    m_sorted_dirty_edges.build(m_dirty_edges, m_cached_edge);
    const auto add_vf = [&](std::uint32_t v, std::uint32_t f) {
        const Triangle& t = F[f];
        if (v == t[0] || v == t[1] || v == t[2]) return;
        m_vf.push_back({v, f});
        m_vf_hint.push_back(PairHint{});
        m_vf_apart.push_back(StillApart{});
    };
    for (const std::uint32_t v : m_escaped) {  // against every face
        const Aabb& box = m_cached_vertex[v];
        m_face_grid.query(box, m_cached_face, m_dirty_face, [&](std::uint32_t f) { add_vf(v, f); });
        m_sorted_dirty_faces.query(box, m_cached_face, [&](std::uint32_t f) { add_vf(v, f); });
    }
    for (const std::uint32_t f : m_now_faces) {  // against every vertex that did not escape
        const Aabb& box = m_cached_face[f];
        m_vertex_grid.query(box, m_cached_vertex, m_dirty_vertex, [&](std::uint32_t v) { add_vf(v, f); });
        m_sorted_dirty_vertices.query(box, m_cached_vertex, [&](std::uint32_t v) {
            if (!m_now_vertex[v]) add_vf(v, f);
        });
    }
    const auto add_ee = [&](std::uint32_t e, std::uint32_t g) {
        const Edge& a = m_edges[e];
        const Edge& b = m_edges[g];
        if (a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1]) return;
        m_ee.push_back({std::min(e, g), std::max(e, g)});
        m_ee_hint.push_back(PairHint{});
        m_ee_apart.push_back(StillApart{});
    };
    for (const std::uint32_t e : m_now_edges) {
        const Aabb& box = m_cached_edge[e];
        m_edge_grid.query(box, m_cached_edge, m_dirty_edge, [&](std::uint32_t g) { add_ee(e, g); });
        m_sorted_dirty_edges.query(box, m_cached_edge, [&](std::uint32_t g) {
            if (!m_now_edge[g] || e < g) add_ee(e, g);
        });
    }
    for (const std::uint32_t v : m_escaped) m_now_vertex[v] = 0;
    for (const std::uint32_t f : m_now_faces) m_now_face[f] = 0;
    for (const std::uint32_t e : m_now_edges) m_now_edge[e] = 0;
    m_stats.vertex_face_candidates = m_vf.size();
    m_stats.edge_edge_candidates = m_ee.size();
}

void CrossingFinder::update_travel(const Positions& x_t0, const Positions& x_t1, bool restart)
{
    const std::size_t n = m_vertices;
    if (restart || m_travel.size() != n || m_prev_x1.cols() != x_t0.cols()) {
        m_travel.assign(n, 0.0);
    } else {
        // Each step's bound added, the sum rounded up by one ulp (at least the exact sum).
        for (std::size_t v = 0; v < n; ++v) {
            const auto i = static_cast<Eigen::Index>(v);
            const double step = distance_above(m_prev_x1, x_t0, i) + distance_above(x_t0, x_t1, i);
            if (step > 0.0) m_travel[v] = next_up(m_travel[v] + step);
        }
    }
    m_prev_x1 = x_t1;
}

// The indices of the pairs (i into a, j into b) whose boxes overlap (closed boxes), in order.
// Branch-free: every pair is written, and the count advances only past the overlapping ones.
template <class Pairs>
void CrossingFinder::keep_overlapping(const Pairs& pairs, const FloatBoxes& a, const FloatBoxes& b,
                                      std::vector<std::uint32_t>& kept)
{
    kept.resize(pairs.size());
    std::size_t count = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const FloatBox& p = a[pairs[k].first];
        const FloatBox& q = b[pairs[k].second];
        const LaneMask m = (load(p.lo) <= load(q.hi)) & (load(q.lo) <= load(p.hi));
        kept[count] = static_cast<std::uint32_t>(k);
        count += (m[0] & m[1] & m[2]) != 0 ? 1 : 0;
    }
    kept.resize(count);
}

// A linear trajectory stays inside the box of its end points; a triangle's or an edge's box is
// the union of its vertices' (min and max are exact in floats).
void CrossingFinder::swept_boxes(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F)
{
    const std::size_t n = m_vertices;
    m_vertex_box.resize(n);
    // Two coordinates at a time, (x, y) and (z, 0): lane 3 gets the bounds of 0, which are 0.
    const double* start = x_t0.data();
    const double* end = x_t1.data();
    for (std::size_t v = 0; v < n; ++v) {
        using lanes::Doubles;
        const Doubles pxy{start[3 * v], start[3 * v + 1]}, qxy{end[3 * v], end[3 * v + 1]};
        const Doubles pz{start[3 * v + 2], 0.0}, qz{end[3 * v + 2], 0.0};
        FloatBox& box = m_vertex_box[v];
        lanes::store(box.lo, lanes::floats_at_or_below(lanes::min(pxy, qxy)));
        lanes::store(box.lo + 2, lanes::floats_at_or_below(lanes::min(pz, qz)));
        lanes::store(box.hi, lanes::floats_at_or_above(lanes::max(pxy, qxy)));
        lanes::store(box.hi + 2, lanes::floats_at_or_above(lanes::max(pz, qz)));
    }
    // Lane-wise min and max (no NaN: finite input, outward rounding keeps infinities ordered).
    const auto join = [](FloatBox& out, const FloatBox& a, const FloatBox& b) {
        const Lanes alo = load(a.lo), blo = load(b.lo), ahi = load(a.hi), bhi = load(b.hi);
        store(out.lo, alo < blo ? alo : blo);
        store(out.hi, ahi > bhi ? ahi : bhi);
    };
    m_face_box.resize(F.size());
    m_edge_box.resize(m_edges.size());
    const FloatBoxes& vb = m_vertex_box;
    tbb::parallel_invoke(
        [&] {
            for (std::size_t f = 0; f < F.size(); ++f) {
                join(m_face_box[f], vb[F[f][0]], vb[F[f][1]]);
                join(m_face_box[f], m_face_box[f], vb[F[f][2]]);
            }
        },
        [&] {
            for (std::size_t e = 0; e < m_edges.size(); ++e) join(m_edge_box[e], vb[m_edges[e][0]], vb[m_edges[e][1]]);
        });
}

void CrossingFinder::find(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F,
                          std::vector<Crossing>& out, bool start_contacts)
{
    out.clear();
    check_crossing_input(x_t0, x_t1, F);
    ++m_stats.calls;
    const std::size_t n = static_cast<std::size_t>(x_t0.cols());
    if (n == 0 || F.empty()) return;
    set_mesh(n, F);
    const Clock::time_point scan_start = Clock::now();
    const bool valid = find_escaped(x_t0, x_t1);
    bool full_rebuild = false;
    if (!valid || !m_escaped.empty()) {
        const Clock::time_point rebuild_start = Clock::now();
        if (valid && m_margin > 0.0 && m_dirty_vertices.size() + m_escaped.size() <= n / kPartialShare) {
            partial_rebuild(x_t0, x_t1, F);
        } else {
            rebuild(x_t0, x_t1, F);
            full_rebuild = true;
        }
        m_stats.rebuild_ms += ms_since(rebuild_start);
    }
    // Every vertex starts where the previous call ended (a substep after the one before).
    m_continued = m_prev_x1.cols() == x_t0.cols() && m_prev_x1 == x_t0;
    update_travel(x_t0, x_t1, full_rebuild);

    swept_boxes(x_t0, x_t1, F);
    tbb::parallel_invoke([&] { keep_overlapping(m_vf, m_vertex_box, m_face_box, m_vf_kept); },
                         [&] { keep_overlapping(m_ee, m_edge_box, m_edge_box, m_ee_kept); });
    m_stats.scanned += m_vf.size() + m_ee.size();
    m_stats.box_overlaps += m_vf_kept.size() + m_ee_kept.size();
    m_stats.scan_ms += ms_since(scan_start);

    // The kept pairs' decisions; results land by index, so the output does not depend on
    // scheduling.
    const Clock::time_point decide_start = Clock::now();
    m_vf_hit.resize(m_vf_kept.size());
    m_vf_path.resize(m_vf_kept.size());
    m_ee_hit.resize(m_ee_kept.size());
    m_ee_path.resize(m_ee_kept.size());
    auto record = [](const PairContact& c, double& hit, std::uint8_t& path, PairHint& hint) {
        hit = c.t ? *c.t : kNoContact;
        path = static_cast<std::uint8_t>(c.path);
        hint = {c.path, c.axis};
    };
    const std::vector<double>& travel = m_travel;
    const std::uint64_t call = m_stats.calls;
    const bool continued = m_continued;
    // The still-apart step, the same for both kinds (ids: the pair's four vertices, the first
    // one the shape's origin): the path that kept the pair apart without a test, or 0.
    using Ids = std::array<std::uint32_t, 4>;
    const auto still_apart = [&](StillApart& apart, const Ids& ids) -> std::uint8_t {
        const bool by_travel =
            sum_above(travel[ids[0]], travel[ids[1]], travel[ids[2]], travel[ids[3]]) < apart.threshold;
        if (!by_travel && !(apart.budget > 0.0 && shape_still_apart(x_t0, x_t1, ids, apart.shape, apart.budget,
                                                                    !continued || apart.confirmed + 1 != call)))
            return 0;
        apart.confirmed = call;
        return by_travel ? kStillApart : kStillApartShape;
    };
    // A new certificate from a decided pair's certified gap at t = 1 (none for gap 0).
    const auto certify = [&](StillApart& apart, const Ids& ids, double gap) {
        apart.threshold = apart.budget = 0.0;
        if (!(gap > 0.0)) return;
        apart.threshold = gap_plus_sum_below(gap, travel[ids[0]], travel[ids[1]], travel[ids[2]], travel[ids[3]]);
        apart.budget = shape_budget(x_t1, ids, gap, apart.shape);
        apart.confirmed = call;
    };
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, m_vf_kept.size(), kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t k = r.begin(); k < r.end(); ++k) {
                const std::uint32_t c = m_vf_kept[k];
                const auto [v, f] = m_vf[c];
                const Triangle& t = F[f];
                StillApart& apart = m_vf_apart[c];
                const Ids ids{v, t[0], t[1], t[2]};
                if (const std::uint8_t kept = still_apart(apart, ids)) {
                    m_vf_hit[k] = kNoContact;
                    m_vf_path[k] = kept;
                    continue;
                }
                const Vec3 p0 = col(x_t0, v), a0 = col(x_t0, t[0]), b0 = col(x_t0, t[1]), c0 = col(x_t0, t[2]);
                const Vec3 p1 = col(x_t1, v), a1 = col(x_t1, t[0]), b1 = col(x_t1, t[1]), c1 = col(x_t1, t[2]);
                const PairContact contact = vertex_face_contact(p0, a0, b0, c0, p1, a1, b1, c1, m_vf_hint[c]);
                record(contact, m_vf_hit[k], m_vf_path[k], m_vf_hint[c]);
                const int axis = margin_axis(contact, kVertexFaceNormalAtEnd);
                certify(apart, ids,
                        axis >= 0 ? separation_margin_vertex_face(p0, a0, b0, c0, p1, a1, b1, c1, axis) : 0.0);
            }
        });
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, m_ee_kept.size(), kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t k = r.begin(); k < r.end(); ++k) {
                const std::uint32_t c = m_ee_kept[k];
                const auto [e, g] = m_ee[c];
                const Edge& p = m_edges[e];
                const Edge& q = m_edges[g];
                StillApart& apart = m_ee_apart[c];
                const Ids ids{p[0], p[1], q[0], q[1]};
                if (const std::uint8_t kept = still_apart(apart, ids)) {
                    m_ee_hit[k] = kNoContact;
                    m_ee_path[k] = kept;
                    continue;
                }
                const Vec3 p0 = col(x_t0, p[0]), p1 = col(x_t0, p[1]), q0 = col(x_t0, q[0]), q1 = col(x_t0, q[1]);
                const Vec3 r0 = col(x_t1, p[0]), r1 = col(x_t1, p[1]), s0 = col(x_t1, q[0]), s1 = col(x_t1, q[1]);
                const PairContact contact = edge_edge_contact(p0, p1, q0, q1, r0, r1, s0, s1, m_ee_hint[c]);
                record(contact, m_ee_hit[k], m_ee_path[k], m_ee_hint[c]);
                const int axis = margin_axis(contact, kEdgeEdgeNormalAtEnd);
                certify(apart, ids,
                        axis >= 0 ? separation_margin_edge_edge(p0, p1, q0, q1, r0, r1, s0, s1, axis) : 0.0);
            }
        });
    std::uint64_t paths[kStillApartShape + 1] = {};
    for (const std::uint8_t p : m_vf_path) ++paths[p];
    for (const std::uint8_t p : m_ee_path) ++paths[p];
    m_stats.never_coplanar += paths[static_cast<int>(ContactPath::never_coplanar)];
    m_stats.separating_axis += paths[static_cast<int>(ContactPath::separating_axis)];
    m_stats.touching_at_start += paths[static_cast<int>(ContactPath::touching_at_start)];
    m_stats.filter_apart += paths[static_cast<int>(ContactPath::filter_apart)];
    m_stats.certified_crossings += paths[static_cast<int>(ContactPath::certified_crossing)];
    m_stats.exact_time_crossings += paths[static_cast<int>(ContactPath::certified_exact_time)];
    m_stats.contact_at_end += paths[static_cast<int>(ContactPath::contact_at_end)];
    m_stats.exact_checks += paths[static_cast<int>(ContactPath::exact)];
    m_stats.still_apart += paths[kStillApart] + paths[kStillApartShape];
    m_stats.still_apart_shape += paths[kStillApartShape];

    // find_crossings' order: by kind ("edge_edge" first), then by ids, and triangles with the same
    // corners by index (the pair's order breaks ties: sorting by (ids, pair) is sorting by pair
    // and then stably by ids).
    const auto by_ids = [](const Hit& a, const Hit& b) { return std::tie(a.ids, a.pair) < std::tie(b.ids, b.pair); };
    m_hits.clear();
    const auto wanted = [start_contacts](double t) { return t != kNoContact && (start_contacts || t != 0.0); };
    for (std::size_t k = 0; k < m_ee_kept.size(); ++k)
        if (wanted(m_ee_hit[k])) {
            const IndexPair pair = m_ee[m_ee_kept[k]];
            const Edge& p = m_edges[pair.first];
            const Edge& q = m_edges[pair.second];
            m_hits.push_back({{p[0], p[1], q[0], q[1]}, pair, m_ee_hit[k]});
        }
    std::sort(m_hits.begin(), m_hits.end(), by_ids);
    for (const Hit& h : m_hits) out.push_back({"edge_edge", {h.ids[0], h.ids[1], h.ids[2], h.ids[3]}, h.t});
    m_hits.clear();
    for (std::size_t k = 0; k < m_vf_kept.size(); ++k)
        if (wanted(m_vf_hit[k])) {
            const IndexPair pair = m_vf[m_vf_kept[k]];
            const Triangle& f = F[pair.second];
            m_hits.push_back({{pair.first, f[0], f[1], f[2]}, pair, m_vf_hit[k]});
        }
    std::sort(m_hits.begin(), m_hits.end(), by_ids);
    for (const Hit& h : m_hits) out.push_back({"vertex_face", {h.ids[0], h.ids[1], h.ids[2], h.ids[3]}, h.t});
    m_stats.decide_ms += ms_since(decide_start);
}

}  // namespace fixdec::oracle
