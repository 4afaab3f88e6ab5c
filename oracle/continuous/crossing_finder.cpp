#include "oracle/continuous/crossing_finder.hpp"

#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/separation_filter.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intersections_3/Point_3_Triangle_3.h>
#include <CGAL/Intersections_3/Segment_3_Segment_3.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

namespace fixdec::oracle {
namespace {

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

// Resting contact, the common case of a cloth pressed flat: primitives that already touch at
// t = 0 have their first contact at t = 0 exactly. Decided by CGAL's filtered exact predicates,
// far cheaper than the rational trajectory test; false for a zero-area triangle or a zero-length
// edge (left to the exact test, whose degenerate cases these predicates do not take).
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
K::Point_3 point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

bool vertex_face_touch_at_start(const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const K::Point_3 pa = point(a), pb = point(b), pc = point(c);
    if (CGAL::collinear(pa, pb, pc)) return false;
    return CGAL::do_intersect(point(v), K::Triangle_3(pa, pb, pc));
}

bool edge_edge_touch_at_start(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    if (p0 == p1 || q0 == q1) return false;
    return CGAL::do_intersect(K::Segment_3(point(p0), point(p1)), K::Segment_3(point(q0), point(q1)));
}

// A pair's result slot: a contact time in [0, 1], or one of these.
constexpr double kNotChecked = -1.0;       // its swept boxes do not overlap, or the filter separated it
constexpr double kNoContact = -2.0;        // decided exactly: no contact
constexpr double kTouchingAtStart = -3.0;  // touching at t = 0: first contact t = 0

// Pairs per parallel task: enough work to amortize the scheduling.
constexpr std::size_t kGrain = 256;

}  // namespace

void CrossingFinder::set_mesh(std::size_t n, const std::vector<Triangle>& F)
{
    if (m_cache_valid && n == m_vertices && F == m_triangles) return;
    m_vertices = n;
    m_triangles = F;
    m_cache_valid = false;
    // Each mesh edge once; the (i, i) "edge" of a triangle that repeats a vertex is no edge.
    m_edges.clear();
    for (const Triangle& t : F)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (a != b) m_edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(m_edges.begin(), m_edges.end());
    m_edges.erase(std::unique(m_edges.begin(), m_edges.end()), m_edges.end());
}

bool CrossingFinder::cache_holds(const Positions& x_t0, const Positions& x_t1) const
{
    if (!m_cache_valid) return false;
    for (Eigen::Index v = 0; v < x_t0.cols(); ++v) {
        const Aabb& box = m_cached_vertex[static_cast<std::size_t>(v)];
        if (!contains(box, x_t0, v) || !contains(box, x_t1, v)) return false;
    }
    return true;
}

void CrossingFinder::rebuild(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F)
{
    ++m_stats.rebuilds;
    const std::size_t n = m_vertices;
    double edge_sum = 0.0;
    for (const Edge& e : m_edges) edge_sum += (x_t0.col(e[0]) - x_t0.col(e[1])).norm();
    m_mean_edge = m_edges.empty() ? 0.0 : edge_sum / static_cast<double>(m_edges.size());
    double motion = 0.0;
    for (Eigen::Index v = 0; v < x_t0.cols(); ++v)
        motion = std::max(motion, (x_t1.col(v) - x_t0.col(v)).cwiseAbs().maxCoeff());
    const double grow = m_margin > 0.0 ? m_margin * m_mean_edge + motion : 0.0;

    m_cached_vertex.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        const Aabb swept = aabb_of(x_t0.col(static_cast<Eigen::Index>(v)), x_t1.col(static_cast<Eigen::Index>(v)));
        m_cached_vertex[v] = grow > 0.0 ? inflated(swept, grow) : swept;
    }
    primitive_boxes(m_cached_vertex, F, m_edges, m_cached_face, m_cached_edge);

    // Vertex-face: the vertex is no corner of the face.
    m_finder.pairs(m_cached_vertex, m_cached_face, m_vf);
    m_vf.erase(std::remove_if(m_vf.begin(), m_vf.end(),
                              [&](const IndexPair& p) {
                                  const Triangle& t = F[p.second];
                                  return p.first == t[0] || p.first == t[1] || p.first == t[2];
                              }),
               m_vf.end());
    std::sort(m_vf.begin(), m_vf.end());
    // Edge-edge: no shared vertex, each unordered pair once as (low, high).
    m_finder.self_pairs(m_cached_edge, m_ee);
    m_ee.erase(std::remove_if(m_ee.begin(), m_ee.end(),
                              [&](const IndexPair& p) {
                                  const Edge& a = m_edges[p.first];
                                  const Edge& b = m_edges[p.second];
                                  return a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1];
                              }),
               m_ee.end());
    for (IndexPair& p : m_ee)
        if (p.first > p.second) std::swap(p.first, p.second);
    std::sort(m_ee.begin(), m_ee.end());
    m_stats.vertex_face_candidates = m_vf.size();
    m_stats.edge_edge_candidates = m_ee.size();
    m_cache_valid = true;
}

void CrossingFinder::find(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F,
                          std::vector<Crossing>& out)
{
    out.clear();
    check_crossing_input(x_t0, x_t1, F);
    ++m_stats.calls;
    const std::size_t n = static_cast<std::size_t>(x_t0.cols());
    if (n == 0 || F.empty()) return;
    set_mesh(n, F);
    if (!cache_holds(x_t0, x_t1)) rebuild(x_t0, x_t1, F);

    // This call's swept boxes: a linear trajectory stays inside the box of its end points.
    m_vertex_box.resize(n);
    for (std::size_t v = 0; v < n; ++v)
        m_vertex_box[v] = aabb_of(x_t0.col(static_cast<Eigen::Index>(v)), x_t1.col(static_cast<Eigen::Index>(v)));
    primitive_boxes(m_vertex_box, F, m_edges, m_face_box, m_edge_box);

    // Results land by index, so the output does not depend on scheduling.
    m_vf_hit.assign(m_vf.size(), kNotChecked);
    m_ee_hit.assign(m_ee.size(), kNotChecked);
    std::uint64_t exact = 0, touching = 0;
    auto for_range = [&](std::size_t n, auto&& body) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain), body);
    };
    for_range(m_vf.size(), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t k = r.begin(); k < r.end(); ++k) {
            const auto [v, f] = m_vf[k];
            if (!m_vertex_box[v].overlaps(m_face_box[f])) continue;
            const Triangle& t = F[f];
            const Vec3 v0 = col(x_t0, v), a0 = col(x_t0, t[0]), b0 = col(x_t0, t[1]), c0 = col(x_t0, t[2]);
            const Vec3 v1 = col(x_t1, v), a1 = col(x_t1, t[0]), b1 = col(x_t1, t[1]), c1 = col(x_t1, t[2]);
            if (certainly_separated_vertex_face(v0, a0, b0, c0, v1, a1, b1, c1)) continue;
            if (vertex_face_touch_at_start(v0, a0, b0, c0)) {
                m_vf_hit[k] = kTouchingAtStart;
                continue;
            }
            if (const auto hit = vertex_face_first_contact(v0, a0, b0, c0, v1, a1, b1, c1))
                m_vf_hit[k] = *hit;
            else
                m_vf_hit[k] = kNoContact;
        }
    });
    for_range(m_ee.size(), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t k = r.begin(); k < r.end(); ++k) {
            const auto [e, g] = m_ee[k];
            if (!m_edge_box[e].overlaps(m_edge_box[g])) continue;
            const Edge& p = m_edges[e];
            const Edge& q = m_edges[g];
            const Vec3 p0 = col(x_t0, p[0]), p1 = col(x_t0, p[1]), q0 = col(x_t0, q[0]), q1 = col(x_t0, q[1]);
            const Vec3 r0 = col(x_t1, p[0]), r1 = col(x_t1, p[1]), s0 = col(x_t1, q[0]), s1 = col(x_t1, q[1]);
            if (certainly_separated_edge_edge(p0, p1, q0, q1, r0, r1, s0, s1)) continue;
            if (edge_edge_touch_at_start(p0, p1, q0, q1)) {
                m_ee_hit[k] = kTouchingAtStart;
                continue;
            }
            if (const auto hit = edge_edge_first_contact(p0, p1, q0, q1, r0, r1, s0, s1))
                m_ee_hit[k] = *hit;
            else
                m_ee_hit[k] = kNoContact;
        }
    });

    // The first contact time of a pair, or nullopt; counts the pairs the filter left.
    auto first_contact = [&](double hit) -> std::optional<double> {
        if (hit == kNotChecked) return std::nullopt;
        ++exact;
        if (hit == kTouchingAtStart) {
            ++touching;
            return 0.0;
        }
        if (hit == kNoContact) return std::nullopt;
        return hit;
    };
    for (std::size_t k = 0; k < m_ee.size(); ++k) {
        const auto t = first_contact(m_ee_hit[k]);
        if (!t) continue;
        const Edge& p = m_edges[m_ee[k].first];
        const Edge& q = m_edges[m_ee[k].second];
        out.push_back({"edge_edge", {p[0], p[1], q[0], q[1]}, *t});
    }
    for (std::size_t k = 0; k < m_vf.size(); ++k) {
        const auto t = first_contact(m_vf_hit[k]);
        if (!t) continue;
        const Triangle& f = F[m_vf[k].second];
        out.push_back({"vertex_face", {m_vf[k].first, f[0], f[1], f[2]}, *t});
    }
    m_stats.exact_checks += exact;
    m_stats.touching_at_start += touching;
    // find_crossings' order: (kind, ids); the lists are nearly in that order already.
    std::stable_sort(out.begin(), out.end(), [](const Crossing& a, const Crossing& b) {
        return std::tie(a.kind, a.ids) < std::tie(b.kind, b.ids);
    });
}

}  // namespace fixdec::oracle
