#include "core/response/ccd.hpp"

#include <algorithm>
#include <cmath>

namespace fixdec {

CcdResponse::CcdResponse(const std::vector<Triangle>& triangles, std::uint32_t particles, const CcdParams& params)
    : m_params(params),
      m_broadphase(triangles, particles, PrimitiveCull::tiles, true, kCcdSkinScale),
      m_certificates(particles)
{
    m_hits.reserve(4 * static_cast<std::size_t>(particles));
    m_frozen.assign(particles, 0);
    m_in_zone.assign(particles, 0);
    m_dirty.assign(particles, 0);
    m_by_zone.reserve(particles);
    m_members.reserve(particles);
    m_zones.reset(particles);
}

const std::vector<CcdResponse::Hit>& CcdResponse::detect(const Positions& x0, const Positions& x1, bool skip_still,
                                                         const std::vector<std::uint8_t>* dirty)
{
    ++m_detections;
    const double sep = m_params.separation;
    // The flagged particles are the only ones moved since the previous detection (detect's
    // contract), the broad phase's promise.
    m_broadphase.find(x0, x1, sep, dirty);
    m_certificates.update(m_broadphase, x0, x1);
    m_hits.clear();
    PairCorners c0, c1;
    const auto test = [&](PrimitivePair kind, const std::array<std::uint32_t, 4>& ids, std::uint32_t source) {
        if (dirty && !((*dirty)[ids[0]] | (*dirty)[ids[1]] | (*dirty)[ids[2]] | (*dirty)[ids[3]])) return;
        const double travel = m_certificates.travel(ids);
        if (m_certificates.holds(kind, source, travel)) return;
        bool still = skip_still;
        for (std::size_t k = 0; k < 4; ++k) {
            c0[k] = x0.col(ids[k]);
            c1[k] = x1.col(ids[k]);
            still = still && c0[k] == c1[k];
        }
        if (still) return;
        // The plane that proved the pair apart last time, on this motion first.
        const Vec3 axis = m_certificates.axis(kind, source);
        if (axis != Vec3::Zero()) {
            const double slack = plane_slack(kind, c0, c1, sep, axis);
            if (slack > 0.0) {
                m_certificates.set(kind, source, slack, travel, axis);
                return;
            }
        }
        const SweptCheck r = swept_check(kind, c0, c1, sep);
        m_certificates.set(kind, source, r.slack, travel, r.axis);
        if (r.close) m_hits.push_back({kind, ids, r.t});
    };
    m_broadphase.for_each_pair(test);
    return m_hits;
}

void CcdResponse::impulse(const Hit& h, const Positions& x0, Positions& x1, const Eigen::VectorXd& inv_mass) const
{
    const double sep = m_params.separation;
    PairCorners at_t, at_0;
    for (std::size_t k = 0; k < 4; ++k) {
        at_0[k] = x0.col(h.ids[k]);
        at_t[k] = at_0[k] + h.t * (x1.col(h.ids[k]) - at_0[k]);
    }
    const ClosestPoints cp = closest_points(h.kind, at_t);
    Vec3 n = cp.d;
    if (!(cp.dist > 1e-3 * sep)) {
        // Touching (or nearly) at the reported time: the side they came from at t = 0.
        const ClosestPoints c0 = closest_points(h.kind, at_0);
        n = c0.d;
    }
    const double len = n.norm();
    if (!(len > 0.0) || !std::isfinite(len)) return;  // no direction: left to the fail-safe
    n /= len;
    double rel1 = 0.0, denom = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
        rel1 += cp.w[k] * n.dot(x1.col(h.ids[k]));
        denom += cp.w[k] * cp.w[k] * inv_mass[h.ids[k]];
    }
    const double target = 2.0 * sep;
    if (!(rel1 < target) || !(denom > 0.0)) return;
    const double j = (target - rel1) / denom;
    if (!std::isfinite(j)) return;
    for (std::size_t k = 0; k < 4; ++k) x1.col(h.ids[k]) += (j * cp.w[k] * inv_mass[h.ids[k]]) * n;
}

void CcdResponse::keep_proven()
{
    m_proven = true;
    m_proven_at = m_detections;
}

void CcdResponse::group_by_zone(std::uint32_t n)
{
    m_by_zone.clear();
    for (std::uint32_t p = 0; p < n; ++p)
        if (m_in_zone[p]) m_by_zone.push_back((std::uint64_t{m_zones.find(p)} << 32) | p);
    std::sort(m_by_zone.begin(), m_by_zone.end());
}

void CcdResponse::apply(const Positions& x0, Positions& x1, const Eigen::VectorXd& mass,
                        const Eigen::VectorXd& inv_mass, CcdStats& stats)
{
    const auto n = static_cast<std::uint32_t>(x0.cols());
    // The same substep again (x0 as the previous call's, whose output every pair was proven apart
    // in), after something moved some x1 (a strain-limiting round, engine.cpp): only the pairs of
    // the particles whose x1 changed since can have changed, and the first detection tests only
    // those, with the broad phase's and the certificates' view of the others as they were.
    const Positions& last_x0 = m_certificates.previous_x0();  // the last detection's motion
    const Positions& last_x1 = m_certificates.previous_x1();
    const bool again = m_proven && m_detections == m_proven_at && last_x0.cols() == x0.cols() &&
                       last_x1.cols() == x1.cols() && last_x0 == x0;
    m_proven = false;
    if (again) {
        for (std::uint32_t p = 0; p < n; ++p) m_dirty[p] = x1.col(p) != last_x1.col(p) ? 1 : 0;  // NaN: changed
        detect(x0, x1, false, &m_dirty);
    } else {
        detect(x0, x1, false);
    }
    stats.colliding_pairs += m_hits.size();
    // Later detections test only the pairs with a dirty particle (one of a pair found by the
    // previous detection: the impulses move no other): every other pair kept its four x1 since a
    // detection proved it apart.
    int it = 0;
    while (!m_hits.empty() && it < m_params.iterations) {
        std::fill(m_dirty.begin(), m_dirty.end(), std::uint8_t{0});
        for (const Hit& h : m_hits) {
            for (const std::uint32_t p : h.ids) m_dirty[p] = 1;
            impulse(h, x0, x1, inv_mass);
        }
        ++it;
        detect(x0, x1, false, &m_dirty);
    }
    stats.impulse_iterations += static_cast<std::uint64_t>(it);
    if (m_hits.empty()) {
        keep_proven();
        return;
    }

    // Fail-safe: rigid impact zones.
    m_zones.reset(n);
    std::fill(m_frozen.begin(), m_frozen.end(), std::uint8_t{0});
    std::fill(m_in_zone.begin(), m_in_zone.end(), std::uint8_t{0});
    const std::uint64_t round_cap = 4 * static_cast<std::uint64_t>(n) + 8;  // the proof bounds it by 2n
    std::uint64_t rounds = 0;
    bool proven = true;
    while (!m_hits.empty()) {
        if (++rounds > round_cap) {  // unreachable by the argument in ccd.hpp; still x0 is safe
            x1 = x0;
            proven = false;  // not by a detection: the next call starts afresh
            break;
        }
        // A pair left inside a zone that moved rigidly (as the zones were before this round's
        // merges): freeze the zone. Decided for every pair before any merge of this round.
        for (const Hit& h : m_hits) {
            const std::uint32_t r0 = m_zones.find(h.ids[0]);
            bool inside = m_in_zone[h.ids[0]] != 0;
            for (std::size_t k = 1; k < 4; ++k) inside = inside && m_zones.find(h.ids[k]) == r0;
            if (inside) m_frozen[h.ids[0]] = 1;
        }
        for (const Hit& h : m_hits)
            for (std::size_t k = 0; k < 4; ++k) {
                m_in_zone[h.ids[k]] = 1;
                if (k > 0) m_zones.unite(h.ids[0], h.ids[k]);
            }
        group_by_zone(n);
        for (std::size_t b = 0; b < m_by_zone.size();) {
            std::size_t e = b;
            m_members.clear();
            bool frozen = false, kinematic = false;
            while (e < m_by_zone.size() && (m_by_zone[e] >> 32) == (m_by_zone[b] >> 32)) {
                const auto p = static_cast<std::uint32_t>(m_by_zone[e]);
                m_members.push_back(p);
                frozen = frozen || m_frozen[p] != 0;
                kinematic = kinematic || !(inv_mass[p] > 0.0);
                ++e;
            }
            if (!frozen && kinematic) frozen = !rigidify_kinematic_zone(x0, x1, mass, inv_mass, m_members);
            if (frozen) {
                for (const std::uint32_t p : m_members) {
                    x1.col(p) = x0.col(p);
                    m_frozen[p] = 1;
                }
            } else if (!kinematic) {
                rigidify_zone(x0, x1, mass, m_members);
            }
            b = e;
        }
        // The fail-safe moves only zone members, and every particle of a pair found is one.
        detect(x0, x1, true, &m_in_zone);
    }
    stats.failsafe_rounds += rounds;
    if (proven) keep_proven();
    // The zones formed: groups of members, their sizes and how many were frozen.
    group_by_zone(n);
    for (std::size_t b = 0; b < m_by_zone.size();) {
        std::size_t e = b;
        while (e < m_by_zone.size() && (m_by_zone[e] >> 32) == (m_by_zone[b] >> 32)) ++e;
        stats.impact_zones += 1;
        stats.impact_zones_frozen += m_frozen[static_cast<std::uint32_t>(m_by_zone[b])];
        stats.impact_zone_max_particles = std::max<std::uint64_t>(stats.impact_zone_max_particles, e - b);
        b = e;
    }
}

}  // namespace fixdec
