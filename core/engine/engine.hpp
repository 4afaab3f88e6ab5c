// The engine: builds the cloth and exactly the effects a scene declares, then advances frames.
// Integrator: symplectic (semi-implicit) Euler prediction followed by position projections
// (XPBD springs, obstacles, IM, Provot strain limiting) with velocities taken from the
// positions, i.e. position-based dynamics. Chosen because strain limiting and IM are position
// projections: PBD applies them without a stiff force that would need a tiny time step, and
// the velocity update keeps what the projections did consistent (effects/effect.hpp gives the
// phase order of a substep).
#pragma once

#include "core/cloth/cloth.hpp"
#include "core/effects/effect.hpp"
#include "core/effects/self_collision.hpp"
#include "core/engine/step_observer.hpp"
#include "core/scene/scene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace fixdec {

struct EffectTiming {
    std::string name;
    double frame_ms = 0.0;  // time spent in the last frame
    double total_ms = 0.0;  // over the whole run
    int passes = -1;        // iterative effects: the most passes one call took in the last frame; else -1
    int capped = -1;        // iterative effects: calls in the last frame that stopped at the pass cap; else -1
};

struct FrameStats {
    int frame = 0;      // 1-based index of the frame just finished
    double time = 0.0;  // simulated time at its end (s)
    double integrate_ms = 0.0;
    double step_ms = 0.0;     // whole frame, all stages
    double max_strain = 0.0;  // largest stretch-spring strain at the end of any substep
    double kinetic_energy = 0.0;
    // With the ccd (or proximity) response and a strain_limit effect: the strain-limit + ccd
    // rounds run after the substep's first ccd (Engine::limit_strain_after_ccd), and the substeps
    // that still ended above the strain limit after kCcdStrainRounds of them.
    int strain_ccd_rounds = 0;
    int strain_limit_unmet = 0;
};

// The ccd rung's strain rounds (Engine::limit_strain_after_ccd): at most this many strain
// limiting + ccd rounds per substep, and the strain a substep may end above the limit by and
// still count as within it (rounding: the limiter proves length <= (1 + s) rest, max_strain
// divides by rest).
inline constexpr int kCcdStrainRounds = 4;
inline constexpr double kStrainTolerance = 1e-9;

// What carries from one frame to the next: every effect is a function of these and of the scene
// (drivers read the clock, wind its seeded waves, springs reset their multipliers every substep),
// so restoring a state and stepping gives the trajectory the run that saved it would have given.
struct EngineState {
    Positions x, v;
    double time = 0.0;
    int frame = 0;
};

class Engine {
public:
    explicit Engine(const Scene& scene);
    Engine(const Engine&) = delete;
    Engine& operator=(const Engine&) = delete;

    void step_frame();

    const Cloth& cloth() const { return m_cloth; }
    Cloth& cloth_mutable() { return m_cloth; }
    const FrameStats& last_frame() const { return m_frame; }
    const std::vector<EffectTiming>& timings() const { return m_timings; }
    // nullptr when the scene declares no self_collision effect.
    const SelfCollision* self_collision() const { return m_self_collision; }
    // The ccd (or proximity) response with a strain_limit effect: strain limiting runs again
    // after ccd (limit_strain_after_ccd), and FrameStats counts its rounds and unmet substeps.
    bool limits_strain_after_ccd() const { return m_strain_after_ccd < m_effects.size(); }
    const Scene& scene() const { return m_scene; }
    double time() const { return m_time; }
    int frames_done() const { return m_frame.frame; }
    EngineState state() const { return {m_cloth.x, m_cloth.v, m_time, m_frame.frame}; }
    // Continues from a saved state (of an engine built from the same scene, any backend).
    // Throws InputError when its particle count differs or it holds a non-finite value.
    void restore(const EngineState& s);
    // Watches every detection and substep from now on (nullptr: none). Not owned.
    void set_observer(StepObserver* observer);

private:
    template <class F>
    void run_phase(const std::vector<std::size_t>& list, StepContext& ctx, F&& call);
    // The ccd rung ends a substep intersection-free, and within the strain limit where it can:
    // while a stretch spring is over the limit (and at most kCcdStrainRounds times), strain
    // limiting runs from the ccd-clean positions, then ccd again on the whole substep's motion
    // (x_start -> the limited positions), so ccd is still the last position change and the
    // substep's motion stays touch-free. Counts rounds and unmet substeps into m_frame.
    void limit_strain_after_ccd(StepContext& ctx);

    Scene m_scene;
    Cloth m_cloth;
    std::vector<std::unique_ptr<Effect>> m_effects;
    std::vector<EffectTiming> m_timings;
    std::vector<std::size_t> m_forces, m_kinematics, m_positions, m_velocities, m_end_frame;
    SelfCollision* m_self_collision = nullptr;
    std::size_t m_self_collision_index = 0;
    // The last declared strain_limit effect, run again after ccd (ccd or proximity response
    // only); m_effects.size(): none.
    std::size_t m_strain_after_ccd = 0;
    StepObserver* m_observer = nullptr;
    Positions m_accel;
    FrameStats m_frame;
    double m_time = 0.0;
};

// Constructs the effect a spec declares (the one place that maps effect types to classes); the
// scene gives the cloth's stiffnesses (springs, bending) and the seed (wind).
std::unique_ptr<Effect> make_effect(const EffectSpec& spec, const Scene& scene, Cloth& cloth);

}  // namespace fixdec
