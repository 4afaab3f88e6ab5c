#include "core/broadphase/details/fixdec_near_list.hpp"

#include "core/broadphase/details/fixdec_constants.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/geometry/exact_distance.hpp"

#include <algorithm>
#include <cmath>

namespace fixdec::broadphase_backends::fixdec_details {

NearListAction NearList::decide(const BroadphaseInput& in, std::string_view backend)
{
    double step = 0.0;
    const bool valid = m_valid;
    const bool still = holds(in, step, backend);
    const NearListAction action = m_rule.next(valid, still, step, m_skin * in.thickness);
    if (action != NearListAction::reuse) m_valid = false;
    return action;
}

bool NearList::holds(const BroadphaseInput& in, double& step, std::string_view backend)
{
    const Positions& x = *in.x;
    const bool comparable = m_valid && in.grid.nx == m_nx && in.grid.ny == m_ny && in.neighbour_rings == m_rings &&
                            in.thickness == m_r && in.max_spring_length == m_spring && x.cols() == m_ref.cols();
    const bool has_last = m_last.cols() == x.cols();
    double ref_sq = 0.0, last_sq = 0.0;
    const auto count = static_cast<std::uint32_t>(x.cols());
    for (std::uint32_t p = 0; p < count; ++p) {
        if (comparable) {
            if (!position_in_range(x.col(p))) reject_position(p, backend);
            ref_sq = std::max(ref_sq, (x.col(p) - m_ref.col(p)).squaredNorm());
        }
        if (has_last) last_sq = std::max(last_sq, (x.col(p) - m_last.col(p)).squaredNorm());
    }
    m_last = x;
    step = std::sqrt(last_sq);
    if (!comparable) return false;
    // sqrt(fl(|d|^2)) underestimates |d| by a few ulps at most (2^-40 covers it); the
    // absolute term covers squares that underflowed.
    const double moved = std::sqrt(ref_sq) * kRadiusInflation + 0x1p-1000;
    return moved <= m_allowance;
}

void NearList::keep(const BroadphaseInput& in, double r_near, const BroadphaseStats& stats)
{
    const double r = in.thickness;
    m_ref = *in.x;
    m_r = r;
    m_nx = in.grid.nx;
    m_ny = in.grid.ny;
    m_rings = in.neighbour_rings;
    m_spring = in.max_spring_length;
    // No kept-out pair can come closer than r while every particle moves at most
    // (r' - r) / 2 (triangle inequality); the factor covers the rounding of r' - r.
    m_allowance = 0.5 * (r_near - r) * (1.0 - 0x1p-40);
    m_valid = true;
    m_clusters = stats.clusters;
    m_border = stats.border_clusters;
    m_noise = stats.noise_points;
}

void NearList::filter(const BroadphaseInput& in, std::vector<ParticlePair>& contacts, BroadphaseStats& stats) const
{
    const Positions& x = *in.x;
    const double r = in.thickness;
    contacts.clear();
    stats.candidates += m_pairs.size();
    for (const ParticlePair& pq : m_pairs)
        if (closer_than_in_range(x.col(pq.i), x.col(pq.j), r)) contacts.push_back(pq);
}

void NearList::restore_stats(BroadphaseStats& stats) const
{
    stats.clusters = m_clusters;
    stats.border_clusters = m_border;
    stats.noise_points = m_noise;
}

}  // namespace fixdec::broadphase_backends::fixdec_details
