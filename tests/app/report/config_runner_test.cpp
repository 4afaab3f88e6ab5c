// A configuration's scene is the case with exactly the configured dials, and running it gives
// the same oracle counts as running that scene directly.
#include "app/report/config_runner.hpp"

#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

namespace fixdec::app::report {
namespace {

Scene hanging1() { return load_scene((test::source_dir() / "cases" / "hanging-1.toml").string()); }

TEST(ConfigRunner, ConfiguredSceneSetsEveryDial)
{
    const SweepConfig c{"size", "hanging-1", 12, "grid", "pcm", 3, 4, 9, {}, 2, false};
    const Scene s = configured_scene(hanging1(), c);
    EXPECT_EQ(s.cloth.nx, 12);
    EXPECT_EQ(s.cloth.ny, 12);
    EXPECT_EQ(s.time.substeps, 3);
    EXPECT_EQ(s.time.frames, 9);
    const EffectSpec* sc = s.find_effect(EffectType::self_collision);
    ASSERT_NE(sc, nullptr);
    EXPECT_EQ(sc->broadphase.backend, BroadphaseBackend::grid);
    EXPECT_EQ(sc->broadphase.k, 4);
    EXPECT_EQ(sc->response, Response::pcm);
    EXPECT_EQ(s.oracles, hanging1().oracles);
    SweepConfig judged_detections = c;
    judged_detections.oracles = {"contacts"};
    EXPECT_EQ(configured_scene(hanging1(), judged_detections).oracles, std::vector<std::string>{"contacts"});
}

TEST(ConfigRunner, CasesWithoutSelfCollisionOrBadDialsAreInputErrors)
{
    Scene s = hanging1();
    const SweepConfig c{"size", "hanging-1", 12, "grid", "pcm", 3, 4, 9, {}, 2, false};
    SweepConfig bad_backend = c;
    bad_backend.backend = "no-such-backend";
    EXPECT_THROW(configured_scene(s, bad_backend), InputError);
    std::erase_if(s.effects, [](const EffectSpec& e) { return e.type == EffectType::self_collision; });
    EXPECT_THROW(configured_scene(s, c), InputError);
}

TEST(ConfigRunner, RepeatsMatchADirectRunAndTheScratchFolderGoes)
{
    const SweepConfig c{"size", "hanging-1", 10, "fixdec", "im", 2, 2, 6, {}, 2, false};
    const Scene scene = configured_scene(hanging1(), c);
    test::TempDir dir;
    const auto m = run_configuration(c, scene, 2, dir.path / "run", false);
    EXPECT_FALSE(std::filesystem::exists(dir.path / "run"));
    ASSERT_EQ(m.repeats.size(), 2u);
    EXPECT_TRUE(m.repeatable);
    EXPECT_EQ(m.particles, 100);
    EXPECT_EQ(m.frames_run, 6);

    RunOptions direct;
    direct.write_outputs = false;
    const RunTotals t = run_scene(scene, direct);
    // Every metric, measured or not, is the direct run's.
    for (const MetricInfo& k : kMetrics) EXPECT_EQ(m.counts[k.metric], t.measured_total(k.metric)) << k.name;
    EXPECT_TRUE(m.counts[oracle::Metric::penetrations].has_value());
    EXPECT_EQ(m.counts[oracle::Metric::penetrations], t.sum.penetrations);
    EXPECT_EQ(m.counts.bound_violations, t.bound_violations);
    EXPECT_EQ(m.counts.pairs_candidate, t.pairs_candidate);
    EXPECT_EQ(m.counts.pairs_brute_force, t.pairs_brute_force);
    EXPECT_GT(m.counts.pairs_brute_force, 0u);
    EXPECT_DOUBLE_EQ(m.pair_reduction, 1.0 - double(t.pairs_candidate) / double(t.pairs_brute_force));

    for (const auto& r : m.repeats) {
        EXPECT_GT(r.frame_ms, 0.0);
        EXPECT_LE(r.collision_ms, r.frame_ms);
        // The stages partition the engine step.
        EXPECT_NEAR(r.effects_ms + r.broadphase_ms + r.response_ms, r.frame_ms, 1e-9);
        ASSERT_EQ(r.oracle_ms.size(), scene.oracles.size());
        for (const auto& [name, ms] : r.oracle_ms) EXPECT_GT(ms, 0.0) << name;
    }
}

TEST(ConfigRunner, TimingRepeatsRunWithoutOraclesAndMustRepeatTheMotion)
{
    const SweepConfig c{"ladder", "hanging-1", 10, "fixdec", "im", 2, 2, 5, {}, 2, true};
    const Scene scene = configured_scene(hanging1(), c);
    ASSERT_FALSE(scene.oracles.empty());
    test::TempDir dir;
    const auto m = run_configuration(c, scene, 2, dir.path / "run", true);
    EXPECT_FALSE(load_scene((dir.path / "run" / "repeat-1" / "scene.toml").string()).oracles.empty());
    EXPECT_TRUE(load_scene((dir.path / "run" / "repeat-2" / "scene.toml").string()).oracles.empty());
    EXPECT_TRUE(m.repeatable);
    ASSERT_EQ(m.motion.size(), 5u);
    EXPECT_EQ(m.trajectory, detail::motion_digest(m.motion));
    EXPECT_EQ(m.trajectory.size(), 16u);
    EXPECT_GT(m.cloth_extent, 0.0);
    EXPECT_EQ(m.first_penetration_frame >= 0, true);  // the judged run counted penetrations
    // The frame is integration plus every effect: the stages without the self-collision split.
    for (const auto& r : m.repeats) {
        double sum = 0.0;
        for (const auto& [name, ms] : r.stage_ms)
            if (name.rfind("self_collision.", 0) != 0) sum += ms;
        EXPECT_NEAR(sum, r.frame_ms, 1e-9);
        EXPECT_EQ(r.stage_ms.front().first, "integrate");
    }
    // A motion that differs is a different digest.
    auto moved = m.motion;
    moved.back().com[1] += 1e-12;
    EXPECT_NE(detail::motion_digest(moved), m.trajectory);
}

// A pass cap is a frame whose limiter call stopped at the cap without proving the limit
// (frames.csv <stage>_capped), not a frame whose passes merely reached the cap: the last allowed
// pass may be the one that proved every spring within the limit.
TEST(ConfigRunner, PassCapsAreTheCappedCallsNotThePassCounts)
{
    const Scene scene = hanging1();  // two strain_limit stages, 1000 iterations each
    const std::string head =
        "frame,strain_limit_passes,strain_limit_2_passes,strain_limit_capped,strain_limit_2_capped\n";
    const std::string csv = head + "1,1000,3,0,0\n"  // the last allowed pass proved the limit
                                   "2,1000,3,1,0\n"  // stopped at the cap
                                   "3,12,3,0,0\n"
                                   "4,,,,\n"          // not measured
                                   "5,2000,3,2,0\n";  // two capped calls in the frame
    const auto hits = detail::pass_cap_hits(parse_frames_csv(csv, "frames.csv"), scene);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_EQ(hits[0].stage, "strain_limit");
    EXPECT_EQ(hits[0].cap, 1000);
    EXPECT_EQ(hits[0].frames, 2);
    EXPECT_EQ(hits[0].first_frame, 2);
    // The second stage's column is read for the second stage.
    const auto second = detail::pass_cap_hits(parse_frames_csv(head + "1,3,1000,0,1\n", "frames.csv"), scene);
    ASSERT_EQ(second.size(), 1u);
    EXPECT_EQ(second[0].stage, "strain_limit_2");
    // No capped call: no entry, even with every pass used.
    EXPECT_TRUE(detail::pass_cap_hits(parse_frames_csv(head + "1,1000,1000,0,0\n", "frames.csv"), scene).empty());
    // A frames.csv without the stages' _capped columns is not read as "never capped".
    EXPECT_THROW(detail::pass_cap_hits(
                     parse_frames_csv("frame,strain_limit_passes,strain_limit_2_passes\n1,5,5\n", "frames.csv"), scene),
                 std::runtime_error);
}

TEST(ConfigRunner, KeptRunsHoldTheirSceneAndOutputs)
{
    const SweepConfig c{"size", "hanging-1", 8, "brute", "none", 1, 2, 2, {}, 2, false};
    const Scene scene = configured_scene(hanging1(), c);
    test::TempDir dir;
    run_configuration(c, scene, 1, dir.path / "run", true);
    for (const char* f : {"scene.toml", "summary.json", "frames.csv"})
        EXPECT_TRUE(std::filesystem::exists(dir.path / "run" / "repeat-1" / f)) << f;
    // The kept scene reproduces the configuration.
    const Scene back = load_scene((dir.path / "run" / "repeat-1" / "scene.toml").string());
    EXPECT_EQ(back.cloth.nx, 8);
    EXPECT_EQ(back.find_effect(EffectType::self_collision)->broadphase.backend, BroadphaseBackend::brute);
}

}  // namespace
}  // namespace fixdec::app::report
