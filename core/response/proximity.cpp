#include "core/response/proximity.hpp"

#include "core/collision/swept_ccd.hpp"

#include <algorithm>
#include <cmath>

namespace fixdec {

ProximityResponse::ProximityResponse(const std::vector<Triangle>& triangles, std::uint32_t particles, double thickness)
    : m_thickness(thickness),
      m_broadphase(triangles, particles, PrimitiveCull::tiles, true, kProximitySkinScale),
      m_certificates(particles)
{
    m_moved.assign(particles, 0);
    m_moved_ids.reserve(particles);
}

namespace {

// One pair: returns true when it was closer than h (it moved its particles, unless it found no
// direction). Not closer: `slack` is how much farther than h, less the rounding allowance.
bool repel(PrimitivePair kind, const std::array<std::uint32_t, 4>& ids, const Positions& x0, Positions& x1,
           const Eigen::VectorXd& inv_mass, double h, double& slack)
{
    PairCorners c1, c0;
    double magnitude = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
        c1[k] = x1.col(ids[k]);
        c0[k] = x0.col(ids[k]);
        magnitude = std::max(magnitude, c1[k].cwiseAbs().maxCoeff());
    }
    const ClosestPoints cp = closest_points(kind, c1);
    slack = 0.0;
    if (!(cp.dist < h)) {
        if (std::isfinite(cp.dist)) slack = cp.dist - h - 1e-9 * (magnitude + cp.dist);
        return false;
    }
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
    m_certificates.update(m_broadphase, x1, x1);
    const auto pair = [&](PrimitivePair kind, const std::array<std::uint32_t, 4>& ids, std::uint32_t source) {
        const double travel = m_certificates.travel(ids);
        const bool moved = m_moved[ids[0]] | m_moved[ids[1]] | m_moved[ids[2]] | m_moved[ids[3]];
        if (!moved && m_certificates.holds(kind, source, travel)) return;
        double slack = 0.0;
        const bool closer = repel(kind, ids, x0, x1, inv_mass, m_thickness, slack);
        // A certificate only from positions the travel accounts for (none moved in this pass).
        m_certificates.set(kind, source, moved ? 0.0 : slack, travel);
        if (!closer) return;
        ++stats.pairs;
        for (const std::uint32_t p : ids)
            if (!m_moved[p]) {
                m_moved[p] = 1;
                m_moved_ids.push_back(p);
            }
    };
    m_broadphase.for_each_pair(pair);
    for (const std::uint32_t p : m_moved_ids) m_moved[p] = 0;
    m_moved_ids.clear();
}

}  // namespace fixdec
