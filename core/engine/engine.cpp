#include "core/engine/engine.hpp"

#include "core/effects/gravity.hpp"
#include "core/effects/kinematic_drivers.hpp"
#include "core/effects/obstacles.hpp"
#include "core/effects/springs.hpp"
#include "core/effects/strain_limit.hpp"
#include "core/effects/wind.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace fixdec {

namespace {
using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double, std::milli>(b - a).count();
}

std::vector<double> stretch_stiffness(const Cloth& c, double k_structural, double k_shear)
{
    std::vector<double> k;
    k.reserve(c.stretch.size());
    for (const auto& s : c.stretch) {
        const bool diagonal = c.grid.col(s.a) != c.grid.col(s.b) && c.grid.row(s.a) != c.grid.row(s.b);
        k.push_back(diagonal ? k_shear : k_structural);
    }
    return k;
}
}  // namespace

std::unique_ptr<Effect> make_effect(const EffectSpec& spec, const Scene& scene, Cloth& cloth)
{
    switch (spec.type) {
    case EffectType::gravity: return std::make_unique<Gravity>(spec);
    case EffectType::damping: return std::make_unique<Damping>(spec);
    case EffectType::springs:
        return std::make_unique<XpbdSprings>("springs", cloth.stretch,
                                             stretch_stiffness(cloth, scene.cloth.k_structural, scene.cloth.k_shear),
                                             spec.iterations);
    case EffectType::bending:
        return std::make_unique<XpbdSprings>(
            "bending", cloth.bend, std::vector<double>(cloth.bend.size(), scene.cloth.k_bend), spec.iterations);
    case EffectType::wind: return std::make_unique<Wind>(spec, scene.seed);
    case EffectType::strain_limit: return std::make_unique<StrainLimit>(spec, cloth);
    case EffectType::sphere: return std::make_unique<SphereObstacle>(spec, "sphere");
    case EffectType::push: return std::make_unique<SphereObstacle>(spec, "push");
    case EffectType::plane: return std::make_unique<PlaneObstacle>(spec);
    case EffectType::twist: return std::make_unique<Twist>(spec, cloth);
    case EffectType::squeeze: return std::make_unique<Squeeze>(spec, cloth);
    case EffectType::self_collision: return std::make_unique<SelfCollision>(spec, cloth);
    }
    throw InputError("effect type " + std::to_string(static_cast<int>(spec.type)) + " is not an EffectType");
}

Engine::Engine(const Scene& scene) : m_scene(scene), m_cloth(build_cloth(scene.cloth, scene.seed))
{
    if (!scene.pins.empty()) m_effects.push_back(std::make_unique<Pins>(scene.pins, m_cloth));
    for (const auto& spec : scene.effects) {
        m_effects.push_back(make_effect(spec, scene, m_cloth));
        if (auto* sc = dynamic_cast<SelfCollision*>(m_effects.back().get())) {
            m_self_collision = sc;
            m_self_collision_index = m_effects.size() - 1;
        }
    }
    for (std::size_t e = 0; e < m_effects.size(); ++e) {
        const unsigned p = m_effects[e]->phases();
        if (p & kForces) m_forces.push_back(e);
        if (p & kKinematics) m_kinematics.push_back(e);
        if (p & kPositions) m_positions.push_back(e);
        if (p & kVelocities) m_velocities.push_back(e);
        if (p & kEndFrame) m_end_frame.push_back(e);
        // An effect declared twice (strain limiting before and after IM, say) gets a numbered
        // name so its time is reported separately.
        std::string name(m_effects[e]->name());
        int same = 0;
        for (const auto& t : m_timings)
            if (t.name == name || t.name.rfind(name + "_", 0) == 0) ++same;
        if (same > 0) name += "_" + std::to_string(same + 1);
        m_timings.push_back({name, 0.0, 0.0, m_effects[e]->take_max_passes(), m_effects[e]->take_capped_calls()});
    }
    // The ccd response must be the last position change of a substep (it checks the motion from
    // the substep's start to its end): it runs after every other position effect, whatever the
    // declared order (a strain limiting declared after it runs before it).
    m_strain_after_ccd = m_effects.size();
    if (m_self_collision && intersection_free(m_self_collision->response())) {
        const auto it = std::find_if(m_positions.begin(), m_positions.end(),
                                     [&](std::size_t e) { return m_effects[e].get() == m_self_collision; });
        if (it != m_positions.end()) std::rotate(it, it + 1, m_positions.end());
        for (std::size_t e : m_positions)
            if (dynamic_cast<StrainLimit*>(m_effects[e].get())) m_strain_after_ccd = e;
    }
    m_accel = Positions::Zero(3, m_cloth.size());
}

template <class F>
void Engine::run_phase(const std::vector<std::size_t>& list, StepContext& ctx, F&& call)
{
    for (std::size_t e : list) {
        const auto t0 = Clock::now();
        call(*m_effects[e], ctx);
        m_timings[e].frame_ms += ms_between(t0, Clock::now());
    }
}

void Engine::limit_strain_after_ccd(StepContext& ctx)
{
    const double limit = m_cloth.strain_limit + kStrainTolerance;
    for (int round = 0; max_strain(m_cloth) > limit; ++round) {
        if (round == kCcdStrainRounds) {
            ++m_frame.strain_limit_unmet;
            return;
        }
        ++m_frame.strain_ccd_rounds;
        auto t0 = Clock::now();
        m_effects[m_strain_after_ccd]->positions(ctx);
        const auto t1 = Clock::now();
        m_timings[m_strain_after_ccd].frame_ms += ms_between(t0, t1);
        m_self_collision->resolve_motion(ctx);
        m_timings[m_self_collision_index].frame_ms += ms_between(t1, Clock::now());
    }
}

void Engine::restore(const EngineState& s)
{
    const auto n = static_cast<Eigen::Index>(m_cloth.size());
    if (s.x.cols() != n || s.v.cols() != n)
        throw InputError("engine state: " + std::to_string(s.x.cols()) + " positions and " +
                         std::to_string(s.v.cols()) + " velocities for a cloth of " + std::to_string(n) + " particles");
    if (!s.x.allFinite() || !s.v.allFinite() || !std::isfinite(s.time) || s.frame < 0)
        throw InputError("engine state: non-finite position, velocity or time, or a negative frame");
    m_cloth.x = s.x;
    m_cloth.x_start = s.x;
    m_cloth.v = s.v;
    m_time = s.time;
    m_frame = FrameStats{};
    m_frame.frame = s.frame;
    m_frame.time = s.time;
}

void Engine::set_observer(StepObserver* observer)
{
    m_observer = observer;
    if (m_self_collision) m_self_collision->set_observer(observer);
}

void Engine::step_frame()
{
    const auto frame_start = Clock::now();
    for (auto& t : m_timings) t.frame_ms = 0.0;
    if (m_self_collision) m_self_collision->reset_frame_stats();
    m_frame.strain_ccd_rounds = 0;
    m_frame.strain_limit_unmet = 0;
    const int substeps = m_scene.time.substeps;
    const double h = m_scene.time.dt / substeps;
    double integrate_ms = 0.0;
    double strain = 0.0;
    Cloth& c = m_cloth;
    const std::uint32_t n = c.size();

    for (int s = 0; s < substeps; ++s) {
        StepContext ctx{c, m_accel, m_time, h, m_frame.frame, s};
        c.x_start = c.x;
        m_accel.setZero();
        run_phase(m_forces, ctx, [](Effect& e, StepContext& k) { e.forces(k); });

        auto t0 = Clock::now();
        for (std::uint32_t p = 0; p < n; ++p)
            if (c.inv_mass[p] > 0.0) {
                c.v.col(p) += h * m_accel.col(p);
                c.x.col(p) = c.x_start.col(p) + h * c.v.col(p);
            }
        integrate_ms += ms_between(t0, Clock::now());

        run_phase(m_kinematics, ctx, [](Effect& e, StepContext& k) { e.kinematics(k); });
        run_phase(m_positions, ctx, [](Effect& e, StepContext& k) { e.positions(k); });
        if (m_strain_after_ccd < m_effects.size()) limit_strain_after_ccd(ctx);

        t0 = Clock::now();
        const double inv_h = 1.0 / h;
        c.v = (c.x - c.x_start) * inv_h;
        integrate_ms += ms_between(t0, Clock::now());
        run_phase(m_velocities, ctx, [](Effect& e, StepContext& k) { e.velocities(k); });

        strain = std::max(strain, max_strain(c));
        m_time += h;
        if (m_observer) m_observer->on_substep({m_frame.frame + 1, s, &c.x_start, &c.x});
    }
    StepContext ctx{c, m_accel, m_time, h, m_frame.frame, substeps};
    run_phase(m_end_frame, ctx, [](Effect& e, StepContext& k) { e.end_frame(k); });

    for (auto& t : m_timings) t.total_ms += t.frame_ms;
    for (std::size_t e = 0; e < m_effects.size(); ++e)
        if (m_timings[e].passes >= 0) {
            m_timings[e].passes = m_effects[e]->take_max_passes();
            m_timings[e].capped = m_effects[e]->take_capped_calls();
        }
    m_frame.frame += 1;
    m_frame.time = m_time;
    m_frame.integrate_ms = integrate_ms;
    m_frame.max_strain = strain;
    m_frame.kinetic_energy = kinetic_energy(c);
    m_frame.step_ms = ms_between(frame_start, Clock::now());
}

}  // namespace fixdec
