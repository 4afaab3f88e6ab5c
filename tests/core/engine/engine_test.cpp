// The engine: integrator order, pins, strain bound on every case, bounded energy, and that a
// scene constructs exactly the effects it declares.
#include "core/engine/engine.hpp"
#include "core/scene/scene.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fixdec {
namespace {

Scene gravity_only(int substeps)
{
    Scene s;
    s.name = "free-fall";
    s.cloth.nx = 3;
    s.cloth.ny = 3;
    s.cloth.thickness = 0.25;
    s.time.dt = 0.1;
    s.time.substeps = substeps;
    EffectSpec g;
    g.type = EffectType::gravity;
    g.g = Vec3(0.0, -9.81, 0.0);
    s.effects.push_back(g);
    return s;
}

// Largest deviation from x0 + g t^2 / 2 after `frames` frames.
double free_fall_error(int substeps, int frames)
{
    Engine e(gravity_only(substeps));
    const Positions x0 = e.cloth().x;
    for (int f = 0; f < frames; ++f) e.step_frame();
    const double t = e.time();
    double err = 0.0;
    for (Eigen::Index p = 0; p < x0.cols(); ++p) {
        const Vec3 exact = x0.col(p) + 0.5 * t * t * Vec3(0.0, -9.81, 0.0);
        err = std::max(err, (e.cloth().x.col(p) - exact).norm());
    }
    return err;
}

TEST(Engine, FreeFallMatchesAnalyticSolutionToFirstOrder)
{
    // Symplectic Euler's position error in free fall is g h t / 2: first order in h.
    const double e1 = free_fall_error(4, 10);
    const double e2 = free_fall_error(8, 10);
    const double e4 = free_fall_error(16, 10);
    const double h1 = 0.1 / 4, t = 1.0;
    EXPECT_NEAR(e1, 9.81 * h1 * t / 2, 1e-9);
    EXPECT_NEAR(e1 / e2, 2.0, 1e-6);
    EXPECT_NEAR(e2 / e4, 2.0, 1e-6);
}

TEST(Engine, GravityOnlySceneConstructsOnlyGravity)
{
    Engine e(gravity_only(2));
    ASSERT_EQ(e.timings().size(), 1u);
    EXPECT_EQ(e.timings()[0].name, "gravity");
    EXPECT_EQ(e.self_collision(), nullptr);
    e.step_frame();
    EXPECT_GT(e.timings()[0].total_ms, 0.0);
}

// make_effect builds every EffectType (its switch has no default, so a new type does not
// compile without a case) as an effect named after its type: frames.csv's <effect>_ms columns
// and summary.json's effects carry these names.
TEST(Engine, MakeEffectBuildsEveryTypeNamedAfterIt)
{
    Scene s = gravity_only(1);
    Cloth cloth = build_cloth(s.cloth, s.seed);
    for (const EffectType t : enum_values<EffectType>()) {
        EffectSpec spec;
        spec.type = t;
        spec.iterations = effect_info(t).default_iterations;
        spec.radius = 0.25;
        spec.edges = {"top", "bottom"};
        const auto effect = make_effect(spec, s, cloth);
        ASSERT_NE(effect, nullptr) << name_of(t);
        EXPECT_EQ(effect->name(), name_of(t));
    }
}

// A spec of each response runs self-collision in the phase of that response (IM: positions,
// PCM: velocities, none: only the end-of-frame detection).
TEST(Engine, SelfCollisionPhasesFollowTheResponse)
{
    Scene s = gravity_only(1);
    Cloth cloth = build_cloth(s.cloth, s.seed);
    EffectSpec spec;
    spec.type = EffectType::self_collision;
    spec.iterations = 4;
    const auto phases_of = [&](Response r) {
        spec.response = r;
        return make_effect(spec, s, cloth)->phases();
    };
    EXPECT_EQ(phases_of(Response::none), unsigned(kEndFrame));
    EXPECT_EQ(phases_of(Response::pcm), unsigned(kEndFrame | kVelocities));
    EXPECT_EQ(phases_of(Response::im), unsigned(kEndFrame | kPositions));
}

// frames.csv's <effect>_passes: the most passes one strain-limit call took in the frame, reset
// every frame; -1 for effects that do not iterate.
TEST(Engine, StrainLimitReportsTheMostPassesOfTheFrame)
{
    Scene s = gravity_only(4);
    EffectSpec sl;
    sl.type = EffectType::strain_limit;
    sl.iterations = 200;
    s.effects.push_back(sl);
    Engine e(s);
    ASSERT_EQ(e.timings().size(), 2u);
    EXPECT_EQ(e.timings()[0].passes, -1);
    EXPECT_EQ(e.timings()[1].passes, 0);  // before any frame
    e.step_frame();
    EXPECT_EQ(e.timings()[0].passes, -1);
    EXPECT_EQ(e.timings()[1].passes, 1) << "free fall stretches nothing: the first pass is the proof";
    // One particle pulled far out: the next frame's first call needs many passes.
    e.cloth_mutable().x.col(0) += Vec3(10.0, 0.0, 0.0);
    e.step_frame();
    EXPECT_GT(e.timings()[1].passes, 2);
    EXPECT_LE(e.timings()[1].passes, 200);
    EXPECT_LE(max_strain(e.cloth()), e.cloth().strain_limit);
    // The cloth keeps the velocity of that correction for a while; once it has settled, the
    // count is back to one pass (so it is the frame's, not the run's).
    int calm = 0;
    for (int f = 0; f < 200 && e.timings()[1].passes != 1; ++f, ++calm) e.step_frame();
    EXPECT_EQ(e.timings()[1].passes, 1) << "after " << calm << " more frames";
}

TEST(Engine, PinsStayExactlyPut)
{
    Scene s = load_scene((test::source_dir() / "cases" / "hanging-3.toml").string());
    s.oracles.clear();
    Engine e(s);
    std::vector<Vec3> rest;
    for (const auto& p : s.pins) rest.push_back(e.cloth().x.col(e.cloth().grid.index(p.i, p.j)));
    for (int f = 0; f < 60; ++f) {
        e.step_frame();
        for (std::size_t k = 0; k < s.pins.size(); ++k) {
            const Vec3 now = e.cloth().x.col(e.cloth().grid.index(s.pins[k].i, s.pins[k].j));
            ASSERT_EQ(now, rest[k]) << "pin " << k << " moved at frame " << f + 1;
        }
    }
}

TEST(Engine, PinPathIsFollowed)
{
    Scene s = gravity_only(4);
    PinSpec pin;
    pin.i = 0;
    pin.j = 0;
    pin.path = {{0.0, Vec3::Zero()}, {1.0, Vec3(1.0, 0.0, 0.0)}};
    s.pins.push_back(pin);
    Engine e(s);
    const Vec3 x0 = e.cloth().x.col(0);
    for (int f = 0; f < 5; ++f) e.step_frame();  // t = 0.5
    EXPECT_NEAR((e.cloth().x.col(0) - (x0 + Vec3(0.5, 0.0, 0.0))).norm(), 0.0, 1e-12);
}

class EveryCase : public ::testing::TestWithParam<std::string> {};

// Strain limiting keeps every stretch spring at or below SL_max after every substep, on every
// case, and no state becomes NaN/Inf.
TEST_P(EveryCase, StrainBoundHoldsAfterEveryStep)
{
    Scene s = load_scene((test::source_dir() / "cases" / (GetParam() + ".toml")).string());
    s.oracles.clear();
    const int frames = std::min(s.time.frames, 150);
    Engine e(s);
    for (int f = 0; f < frames; ++f) {
        e.step_frame();
        ASSERT_LE(e.last_frame().max_strain, s.cloth.strain_limit * (1.0 + 1e-9)) << GetParam() << " frame " << f + 1;
        ASSERT_TRUE(e.cloth().x.allFinite());
        ASSERT_TRUE(e.cloth().v.allFinite());
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, EveryCase,
                         ::testing::Values("hanging-1", "hanging-2", "hanging-3", "crumple-twist", "crumple-squeeze",
                                           "drop-on-sphere", "accordion-fold"));

class RestoreCase : public ::testing::TestWithParam<std::string> {};

// A state saved at frame 12 and restored into a fresh engine (here with brute force instead of
// the scene's broad phase) continues exactly as the run that saved it: positions, velocities
// and clock equal to the bit for 8 more frames. This is what lets the frame benchmark time brute
// force on a late frame of a case without simulating the frames before it with brute force.
TEST_P(RestoreCase, RestoredStateContinuesBitIdentically)
{
    Scene s = load_scene((test::source_dir() / "cases" / (GetParam() + ".toml")).string());
    s.oracles.clear();
    Engine a(s);
    for (int f = 0; f < 12; ++f) a.step_frame();
    const EngineState saved = a.state();
    for (EffectSpec& e : s.effects)
        if (e.type == EffectType::self_collision) e.broadphase.backend = BroadphaseBackend::brute;
    Engine b(s);
    b.restore(saved);
    EXPECT_EQ(b.frames_done(), 12);
    for (int f = 0; f < 8; ++f) {
        a.step_frame();
        b.step_frame();
        ASSERT_TRUE(a.cloth().x == b.cloth().x) << GetParam() << " frame " << a.frames_done();
        ASSERT_TRUE(a.cloth().v == b.cloth().v) << GetParam() << " frame " << a.frames_done();
        ASSERT_EQ(a.time(), b.time());
        ASSERT_EQ(a.frames_done(), b.frames_done());
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, RestoreCase,
                         ::testing::Values("hanging-1", "crumple-twist", "crumple-squeeze", "drop-on-sphere"));

// A state of another cloth size, or one holding NaN, is refused with InputError.
TEST(Engine, RestoreRefusesAMismatchedOrNonFiniteState)
{
    Engine e(gravity_only(2));
    e.step_frame();
    const EngineState start = e.state();
    EngineState s = e.state();
    s.x.conservativeResize(3, s.x.cols() - 1);
    EXPECT_THROW(e.restore(s), InputError);
    // The refused states also move every particle and the clock, so a restore that wrote
    // anything before refusing would show below.
    s = e.state();
    s.x.array() += 1.0;
    s.time += 1.0;
    s.v(1, 4) = std::nan("");
    EXPECT_THROW(e.restore(s), InputError);
    s.v = start.v;
    s.time = std::numeric_limits<double>::infinity();
    EXPECT_THROW(e.restore(s), InputError);
    // A refused state changes nothing: positions, velocities, clock and frame are still those
    // after the first frame.
    EXPECT_TRUE(e.cloth().x == start.x);
    EXPECT_TRUE(e.cloth().v == start.v);
    EXPECT_EQ(e.time(), start.time);
    EXPECT_EQ(e.frames_done(), 1);
}

class HangingCase : public ::testing::TestWithParam<std::string> {};

// Over the seed's 500 frames the kinetic energy stays below the energy gravity could release
// (m g H: the whole cloth falling its own height) plus a factor for the wind's work.
TEST_P(HangingCase, KineticEnergyStaysBoundedOver500Frames)
{
    Scene s = load_scene((test::source_dir() / "cases" / (GetParam() + ".toml")).string());
    s.oracles.clear();
    ASSERT_EQ(s.time.frames, 500);
    Engine e(s);
    const double bound = 2.0 * s.cloth.mass * 9.81 * s.cloth.height;
    double peak = 0.0;
    for (int f = 0; f < s.time.frames; ++f) {
        e.step_frame();
        peak = std::max(peak, e.last_frame().kinetic_energy);
        ASSERT_TRUE(std::isfinite(e.last_frame().kinetic_energy));
        ASSERT_LE(e.last_frame().kinetic_energy, bound) << "frame " << f + 1;
    }
    EXPECT_GT(peak, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Hanging, HangingCase, ::testing::Values("hanging-1", "hanging-2", "hanging-3"));

}  // namespace
}  // namespace fixdec
