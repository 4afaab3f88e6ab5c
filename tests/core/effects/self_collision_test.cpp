// Self-collision inside the engine, over every broad-phase backend: the same contact set as
// brute force on the crumple, accordion and drop cases over many frames and seeds, bit-identical
// trajectories, IM separation on the accordion, and FixDeC's bound check when strain limiting is
// off.
#include "core/broadphase/broadphase.hpp"
#include "core/engine/engine.hpp"
#include "core/scene/scene.hpp"
#include "support/backend_params.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fixdec {
namespace {

Scene load_case(const std::string& name)
{
    Scene s = load_scene((test::source_dir() / "cases" / (name + ".toml")).string());
    s.oracles.clear();
    return s;
}

EffectSpec& self_collision_of(Scene& s)
{
    for (auto& e : s.effects)
        if (e.type == EffectType::self_collision) return e;
    throw std::runtime_error("scene has no self_collision");
}

BroadphaseInput input_of(const Cloth& c)
{
    BroadphaseInput in;
    in.x = &c.x;
    in.grid = c.grid;
    in.thickness = c.thickness;
    in.neighbour_rings = c.neighbour_rings;
    in.max_spring_length = c.max_spring_length();
    return in;
}

class EveryBackend : public ::testing::TestWithParam<BroadphaseBackend> {};

// Along a simulated trajectory, the backend returns exactly brute force's pairs, frame by frame.
TEST_P(EveryBackend, SameContactSetAsBruteForceAlongCaseTrajectories)
{
    BroadphaseConfig cfg;
    cfg.backend = GetParam();
    auto backend = make_broadphase(cfg);
    BroadphaseConfig brute_cfg;
    brute_cfg.backend = BroadphaseBackend::brute;
    auto brute = make_broadphase(brute_cfg);
    std::uint64_t total_contacts = 0;
    for (const char* name : {"crumple-squeeze", "accordion-fold", "drop-on-sphere"})
        for (std::uint64_t seed : {1u, 7u}) {
            Scene s = load_case(name);
            s.seed = seed;
            s.cloth.jitter = 0.001;
            s.cloth.nx = s.cloth.ny = 20;
            Engine e(s);
            std::vector<ParticlePair> got, want;
            for (int f = 0; f < 40; ++f) {
                e.step_frame();
                if (f % 4 != 3) continue;
                BroadphaseStats st_got, st_want;
                const auto in = input_of(e.cloth());
                backend->find_contacts(in, got, st_got);
                brute->find_contacts(in, want, st_want);
                ASSERT_EQ(got, want) << name << " seed " << seed << " frame " << f + 1;
                EXPECT_GE(st_got.candidates, got.size());
                total_contacts += want.size();
            }
        }
    EXPECT_GT(total_contacts, 0u) << "the trajectories must contain contacts for the comparison to mean anything";
}

// The backend changes the cost, never the result: 100 frames of a crumple case give a
// trajectory bit-identical to brute force's.
TEST_P(EveryBackend, BitIdenticalTrajectoryOnCrumpleCase)
{
    auto run = [](BroadphaseBackend backend) {
        Scene s = load_case("crumple-squeeze");
        s.cloth.nx = s.cloth.ny = 16;
        self_collision_of(s).broadphase.backend = backend;
        Engine e(s);
        std::uint64_t contacts = 0;
        for (int f = 0; f < 100; ++f) {
            e.step_frame();
            contacts += e.self_collision()->stats().contacts;
        }
        return std::make_pair(Positions(e.cloth().x), contacts);
    };
    const auto [x_brute, c_brute] = run(BroadphaseBackend::brute);
    const auto [x, c] = run(GetParam());
    EXPECT_GT(c_brute, 0u);
    EXPECT_EQ(c, c_brute);
    EXPECT_TRUE((x.array() == x_brute.array()).all()) << "trajectory differs from brute force";
}

INSTANTIATE_TEST_SUITE_P(Backends, EveryBackend, ::testing::ValuesIn(test::every_backend()), test::backend_param_name);

// IM on the accordion (layers start 0.6 r apart): after its iterations (before any other
// position effect moves the particles) no contact pair is closer than r (1 - tolerance), with
// the tolerance 0.05 stated here: 8 Gauss-Seidel passes over a stack of 8 layers leave a residual
// overlap where a particle is pushed from both sides.
TEST(SelfCollision, ImSeparatesAccordionLayersToTheThickness)
{
    Scene s = load_case("accordion-fold");
    std::erase_if(s.effects, [](const EffectSpec& e) {
        return e.type == EffectType::strain_limit || e.type == EffectType::springs || e.type == EffectType::bending ||
               e.type == EffectType::plane;
    });
    Engine e(s);
    const double r = e.cloth().thickness;
    const double tolerance = 0.05;
    for (int f = 0; f < 10; ++f) {
        e.step_frame();
        const auto& c = e.cloth();
        double closest = INFINITY;
        for (std::uint32_t i = 0; i < c.size(); ++i)
            for (std::uint32_t j = i + 1; j < c.size(); ++j)
                if (!c.grid.are_neighbours(i, j, c.neighbour_rings))
                    closest = std::min(closest, (c.x.col(i) - c.x.col(j)).norm());
        EXPECT_GE(closest, r * (1.0 - tolerance)) << "frame " << f + 1;
    }
}

// Without strain limiting, springs stretch past SL_max and the FixDeC bound check fires.
TEST(SelfCollision, FixdecBoundCheckFiresWithoutStrainLimiting)
{
    for (const BroadphaseBackend backend : {BroadphaseBackend::fixdec, BroadphaseBackend::fixdec_seed}) {
        Scene s = load_case("hanging-1");
        s.cloth.nx = s.cloth.ny = 17;
        s.cloth.k_structural = s.cloth.k_shear = 50.0;  // soft: the cloth sags well past 10 %
        std::erase_if(s.effects, [](const EffectSpec& e) { return e.type == EffectType::strain_limit; });
        self_collision_of(s).broadphase.backend = backend;
        Engine e(s);
        std::uint64_t violations = 0;
        double strain = 0.0;
        for (int f = 0; f < 60; ++f) {
            e.step_frame();
            violations += e.self_collision()->stats().bound_violations;
            strain = std::max(strain, e.last_frame().max_strain);
        }
        EXPECT_GT(strain, s.cloth.strain_limit) << backend;
        EXPECT_GT(violations, 0u) << backend;
    }
}

// With strain limiting on, every stretch spring stays within SL_max, so no particle may leave
// its cluster's fixed sphere.
TEST(SelfCollision, NoBoundViolationWhileStrainLimitingHolds)
{
    for (const char* name : {"hanging-1", "crumple-squeeze", "accordion-fold"}) {
        Scene s = load_case(name);
        self_collision_of(s).broadphase.backend = BroadphaseBackend::fixdec;
        Engine e(s);
        for (int f = 0; f < 60; ++f) {
            e.step_frame();
            ASSERT_LE(e.last_frame().max_strain, s.cloth.strain_limit * (1 + 1e-9));
            ASSERT_EQ(e.self_collision()->stats().bound_violations, 0u) << name << " frame " << f + 1;
        }
    }
}

}  // namespace
}  // namespace fixdec
