#include "core/collision/primitive_broadphase.hpp"

#include <algorithm>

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

PrimitiveBroadphase::PrimitiveBroadphase(const std::vector<Triangle>& triangles, std::uint32_t vertices)
    : m_tris(triangles), m_edges(mesh_edges(triangles))
{
    m_vbox.resize(vertices);
    m_ebox.resize(m_edges.size());
    m_tbox.resize(m_tris.size());
    m_events.reserve(m_vbox.size() + m_tbox.size() + m_ebox.size());
    m_active_a.reserve(1024);
    m_active_b.reserve(1024);
    m_vf.reserve(8 * static_cast<std::size_t>(vertices));
    m_ee.reserve(8 * static_cast<std::size_t>(vertices));
}

template <class Emit>
void PrimitiveBroadphase::sweep(const std::vector<Box>& a, const std::vector<Box>& b, bool same, Emit&& emit)
{
    const int ax = m_axis;
    m_events.clear();
    for (std::uint32_t i = 0; i < a.size(); ++i) m_events.push_back(i);
    if (!same)
        for (std::uint32_t i = 0; i < b.size(); ++i) m_events.push_back((std::uint64_t{1} << 32) | i);
    const auto box_of = [&](std::uint64_t ev) -> const Box& {
        return (ev >> 32) ? b[static_cast<std::uint32_t>(ev)] : a[static_cast<std::uint32_t>(ev)];
    };
    std::sort(m_events.begin(), m_events.end(), [&](std::uint64_t l, std::uint64_t r) {
        const double bl = box_of(l).lo[ax], br = box_of(r).lo[ax];
        return bl < br || (bl == br && l < r);
    });
    m_active_a.clear();
    m_active_b.clear();
    const auto overlap = [](const Box& p, const Box& q) {
        return p.lo.x() <= q.hi.x() && q.lo.x() <= p.hi.x() && p.lo.y() <= q.hi.y() && q.lo.y() <= p.hi.y() &&
               p.lo.z() <= q.hi.z() && q.lo.z() <= p.hi.z();
    };
    for (const std::uint64_t ev : m_events) {
        const bool in_b = (ev >> 32) != 0;
        const auto id = static_cast<std::uint32_t>(ev);
        const Box& box = in_b ? b[id] : a[id];
        auto& other = (same || in_b) ? m_active_a : m_active_b;
        const auto& other_boxes = (same || in_b) ? a : b;
        for (std::size_t k = 0; k < other.size();) {
            const Box& ob = other_boxes[other[k]];
            if (ob.hi[ax] < box.lo[ax]) {
                other[k] = other.back();
                other.pop_back();
                continue;
            }
            if (overlap(box, ob)) {
                if (in_b) {
                    emit(other[k], id);
                } else {
                    emit(id, other[k]);
                }
            }
            ++k;
        }
        (in_b ? m_active_b : m_active_a).push_back(id);
    }
}

void PrimitiveBroadphase::find(const Positions& x0, const Positions& x1, double margin)
{
    const auto n = static_cast<std::uint32_t>(m_vbox.size());
    Vec3 lo_c = Vec3::Constant(1e300), hi_c = Vec3::Constant(-1e300);
    for (std::uint32_t p = 0; p < n; ++p) {
        const Vec3 a = x0.col(p), b = x1.col(p);
        m_vbox[p].lo = a.cwiseMin(b) - Vec3::Constant(margin);
        m_vbox[p].hi = a.cwiseMax(b) + Vec3::Constant(margin);
        lo_c = lo_c.cwiseMin(a);
        hi_c = hi_c.cwiseMax(a);
    }
    const Vec3 spread = hi_c - lo_c;
    m_axis = spread.x() >= spread.y() ? (spread.x() >= spread.z() ? 0 : 2) : (spread.y() >= spread.z() ? 1 : 2);
    for (std::size_t e = 0; e < m_edges.size(); ++e) {
        const Box& p = m_vbox[m_edges[e].a];
        const Box& q = m_vbox[m_edges[e].b];
        m_ebox[e] = {p.lo.cwiseMin(q.lo), p.hi.cwiseMax(q.hi)};
    }
    for (std::size_t t = 0; t < m_tris.size(); ++t) {
        const Box& p = m_vbox[m_tris[t][0]];
        const Box& q = m_vbox[m_tris[t][1]];
        const Box& r = m_vbox[m_tris[t][2]];
        m_tbox[t] = {p.lo.cwiseMin(q.lo).cwiseMin(r.lo), p.hi.cwiseMax(q.hi).cwiseMax(r.hi)};
    }
    m_vf.clear();
    m_ee.clear();
    sweep(m_vbox, m_tbox, false, [&](std::uint32_t v, std::uint32_t f) {
        const Triangle& t = m_tris[f];
        if (t[0] != v && t[1] != v && t[2] != v) m_vf.push_back({v, f});
    });
    sweep(m_ebox, m_ebox, true, [&](std::uint32_t i, std::uint32_t j) {
        const Edge& p = m_edges[i];
        const Edge& q = m_edges[j];
        if (p.a != q.a && p.a != q.b && p.b != q.a && p.b != q.b) m_ee.push_back({std::min(i, j), std::max(i, j)});
    });
    std::sort(m_vf.begin(), m_vf.end());
    std::sort(m_ee.begin(), m_ee.end());
}

}  // namespace fixdec
