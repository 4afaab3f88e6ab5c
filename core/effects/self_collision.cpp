#include "core/effects/self_collision.hpp"

#include "core/response/im.hpp"

#include <algorithm>
#include <chrono>

namespace fixdec {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

SelfCollision::SelfCollision(const EffectSpec& spec, const Cloth& cloth)
    : m_broadphase(make_broadphase(spec.broadphase)), m_response(spec.response), m_iterations(spec.iterations)
{
    m_pcm = {cloth.thickness, spec.restitution, spec.pcm_friction};
    m_input.x = &cloth.x;
    m_input.grid = cloth.grid;
    m_input.thickness = cloth.thickness;
    m_input.neighbour_rings = cloth.neighbour_rings;
    m_input.max_spring_length = cloth.max_spring_length();
    m_stats.pairs_brute_force = count_non_neighbour_pairs(cloth.grid, cloth.neighbour_rings);
    // Room for 8 contacts per particle (a crushed ball has about 2): the contact lists do not
    // have to grow while a crumple tightens, so frames after the first allocate nothing.
    m_contacts.reserve(8 * static_cast<std::size_t>(cloth.size()));
    m_frame_contacts.reserve(8 * static_cast<std::size_t>(cloth.size()));
    if (m_response == Response::proximity)
        m_proximity = std::make_unique<ProximityResponse>(cloth.triangles, cloth.size(), cloth.thickness);
    if (m_response == Response::ccd || m_response == Response::proximity)
        m_ccd = std::make_unique<CcdResponse>(cloth.triangles, cloth.size(),
                                              CcdParams{kCcdSeparation * cloth.thickness, m_iterations});
}

unsigned SelfCollision::phases() const
{
    switch (m_response) {
    case Response::none: return kEndFrame;
    case Response::pcm: return kEndFrame | kVelocities;
    case Response::im: return kEndFrame | kPositions;
    case Response::ccd:
    case Response::proximity: return kEndFrame | kPositions;
    }
    return kEndFrame;
}

void SelfCollision::reset_frame_stats()
{
    const auto brute = m_stats.pairs_brute_force;
    m_stats = SelfCollisionStats{};
    m_stats.pairs_brute_force = brute;
}

void SelfCollision::detect(const StepContext& ctx, bool end_of_frame, std::vector<ParticlePair>& out,
                           BroadphaseStats& stats)
{
    m_input.x = &ctx.cloth.x;
    stats = BroadphaseStats{};
    m_broadphase->find_contacts(m_input, out, stats);
    m_stats.bound_violations = std::max(m_stats.bound_violations, stats.bound_violations);
    if (m_observer) m_observer->on_detection({ctx.frame + 1, ctx.substep, end_of_frame, &ctx.cloth.x, &out});
}

void SelfCollision::positions(StepContext& ctx)
{
    if (m_ccd) {
        const auto t0 = std::chrono::steady_clock::now();
        if (m_proximity) m_proximity->apply(ctx.cloth.x_start, ctx.cloth.x, ctx.cloth.inv_mass, m_stats.proximity);
        m_ccd->apply(ctx.cloth.x_start, ctx.cloth.x, ctx.cloth.mass, ctx.cloth.inv_mass, m_stats.ccd);
        m_stats.response_ms += ms_since(t0);
        return;
    }
    auto t0 = std::chrono::steady_clock::now();
    BroadphaseStats s;
    detect(ctx, false, m_contacts, s);
    m_stats.broadphase_ms += ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    apply_im(ctx.cloth.x, ctx.cloth.x_rest, ctx.cloth.inv_mass, m_contacts, ctx.cloth.thickness, m_iterations);
    m_stats.response_contacts += m_contacts.size();
    m_stats.response_ms += ms_since(t0);
}

void SelfCollision::resolve_motion(StepContext& ctx)
{
    if (!m_ccd) return;
    const auto t0 = std::chrono::steady_clock::now();
    CcdStats s;
    m_ccd->apply(ctx.cloth.x_start, ctx.cloth.x, ctx.cloth.mass, ctx.cloth.inv_mass, s);
    CcdStats& f = m_stats.ccd;
    f.impulse_iterations += s.impulse_iterations;
    f.impact_zones += s.impact_zones;
    f.impact_zones_frozen += s.impact_zones_frozen;
    f.impact_zone_max_particles = std::max(f.impact_zone_max_particles, s.impact_zone_max_particles);
    f.failsafe_rounds += s.failsafe_rounds;
    m_stats.response_ms += ms_since(t0);
}

void SelfCollision::velocities(StepContext& ctx)
{
    auto t0 = std::chrono::steady_clock::now();
    BroadphaseStats s;
    detect(ctx, false, m_contacts, s);
    m_stats.broadphase_ms += ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    apply_pcm(ctx.cloth.x, ctx.cloth.x_rest, ctx.cloth.v, ctx.cloth.inv_mass, m_contacts, m_pcm);
    m_stats.response_contacts += m_contacts.size();
    m_stats.response_ms += ms_since(t0);
}

void SelfCollision::end_frame(StepContext& ctx)
{
    const auto t0 = std::chrono::steady_clock::now();
    detect(ctx, true, m_frame_contacts, m_stats.broadphase);
    m_stats.contacts = m_frame_contacts.size();
    m_stats.detect_ms += ms_since(t0);
}

}  // namespace fixdec
