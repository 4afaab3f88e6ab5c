#include "core/response/proximity.hpp"

#include "core/collision/swept_ccd.hpp"

#include <algorithm>
#include <cmath>

namespace fixdec {

ProximityResponse::ProximityResponse(const std::vector<Triangle>& triangles, std::uint32_t particles, double thickness)
    : m_thickness(thickness), m_broadphase(triangles, particles, PrimitiveCull::tiles)
{}

namespace {

// One pair: returns true when it was closer than h.
bool repel(PrimitivePair kind, const std::array<std::uint32_t, 4>& ids, const Positions& x0, Positions& x1,
           const Eigen::VectorXd& inv_mass, double h)
{
    PairCorners c1, c0;
    for (std::size_t k = 0; k < 4; ++k) {
        c1[k] = x1.col(ids[k]);
        c0[k] = x0.col(ids[k]);
    }
    const ClosestPoints cp = closest_points(kind, c1);
    if (!(cp.dist < h)) return false;
    Vec3 n = cp.d;
    if (!(cp.dist > 1e-3 * h)) n = closest_points(kind, c0).d;
    const double len = n.norm();
    if (!(len > 0.0) || !std::isfinite(len)) return true;  // no direction: left to ccd
    n /= len;
    double rel1 = 0.0, rel0 = 0.0, denom = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
        rel1 += cp.w[k] * n.dot(c1[k]);
        rel0 += cp.w[k] * n.dot(c0[k]);
        denom += cp.w[k] * cp.w[k] * inv_mass[ids[k]];
    }
    if (!(denom > 0.0)) return true;
    const double inelastic = std::max(0.0, rel0 - rel1);
    const double spring = std::min(0.25 * std::max(0.0, h - std::max(rel1, 0.0)), 0.1 * h);
    const double j = (inelastic + spring) / denom;
    if (!(j > 0.0) || !std::isfinite(j)) return true;
    for (std::size_t k = 0; k < 4; ++k) x1.col(ids[k]) += (j * cp.w[k] * inv_mass[ids[k]]) * n;
    return true;
}

}  // namespace

void ProximityResponse::apply(const Positions& x0, Positions& x1, const Eigen::VectorXd& inv_mass,
                              ProximityStats& stats)
{
    m_broadphase.find(x1, x1, kProximityBoxMargin * m_thickness);
    const auto& tris = m_broadphase.triangles();
    for (const auto& vf : m_broadphase.vertex_face()) {
        const Triangle& t = tris[vf.f];
        stats.pairs += repel(PrimitivePair::vertex_face, {vf.v, t[0], t[1], t[2]}, x0, x1, inv_mass, m_thickness);
    }
    const auto& edges = m_broadphase.edges();
    for (const auto& ee : m_broadphase.edge_edge()) {
        const Edge& p = edges[ee.e0];
        const Edge& q = edges[ee.e1];
        stats.pairs += repel(PrimitivePair::edge_edge, {p.a, p.b, q.a, q.b}, x0, x1, inv_mass, m_thickness);
    }
}

}  // namespace fixdec
