// The sweep covers what the report promises: every backend and every rung, brute force only on
// small grids, unique configurations, and a quick sweep on 16x16..24x24 grids.
#include "app/report/sweep_definition.hpp"

#include <gtest/gtest.h>

#include <set>

namespace fixdec::app::report {
namespace {

std::vector<CaseDefaults> cases()
{
    return {{"hanging-1", 33, 4, 2, 500},
            {"hanging-2", 33, 4, 2, 500},
            {"hanging-3", 33, 4, 2, 500},
            {"crumple-twist", 32, 4, 2, 240},
            {"crumple-squeeze", 32, 4, 2, 240}};
}

TEST(SweepDefinition, FullSweepCoversEveryBackendAndRung)
{
    const SweepPlan p = full_plan();
    const auto configs = build_sweep(p, cases());
    std::set<std::string> ids, size_backends, seed_rungs;
    for (const auto& c : configs) {
        EXPECT_TRUE(ids.insert(c.id()).second) << "duplicate " << c.id();
        if (c.group == "size") size_backends.insert(c.backend);
        if (c.group == "seed") seed_rungs.insert(c.response);
        if (c.backend == "brute") {
            EXPECT_LE(c.particles(), p.brute_max_particles) << c.id();
        }
        EXPECT_GT(c.grid, 1);
        EXPECT_GT(c.frames, 0);
        EXPECT_GT(c.substeps, 0);
        EXPECT_GT(c.k, 0);
    }
    EXPECT_EQ(size_backends, std::set<std::string>(broadphase_names().begin(), broadphase_names().end()));
    EXPECT_EQ(seed_rungs.size(), response_rungs().size());
    // Tables I and II need brute force and the FixDeC cull for every seed scene and both seed rungs.
    for (const char* scene : {"hanging-1", "hanging-2", "hanging-3"})
        for (const char* rung : {"pcm", "im"})
            for (const char* backend : {"brute", "fixdec"}) {
                int n = 0;
                for (const auto& c : configs)
                    n += c.group == "seed" && c.case_name == scene && c.response == rung && c.backend == backend &&
                         c.frames == 500;
                EXPECT_EQ(n, 1) << scene << " " << rung << " " << backend;
            }
}

TEST(SweepDefinition, BruteForceIsLeftOutOnLargeGrids)
{
    const auto configs = build_sweep(full_plan(), cases());
    bool large_grid_seen = false;
    for (const auto& c : configs)
        if (c.group == "size" && c.grid == 48) {
            large_grid_seen = true;
            EXPECT_NE(c.backend, "brute");
        }
    EXPECT_TRUE(large_grid_seen);
}

TEST(SweepDefinition, KnobsVarySubstepsAndKOnly)
{
    const auto configs = build_sweep(full_plan(), cases());
    std::set<int> substeps, ks;
    for (const auto& c : configs)
        if (c.group == "knobs") {
            substeps.insert(c.substeps);
            ks.insert(c.k);
            if (c.k != 2) {
                EXPECT_TRUE(is_fixdec_backend(c.backend)) << c.id();
            }
        }
    EXPECT_EQ(substeps, (std::set<int>{1, 2, 4, 8}));
    EXPECT_EQ(ks, (std::set<int>{1, 2, 3, 4}));
}

TEST(SweepDefinition, QuickSweepIsSmall)
{
    SweepPlan p = quick_plan();
    const auto configs = build_sweep(p, cases());
    EXPECT_LT(configs.size(), 60u);
    long frames = 0;
    for (const auto& c : configs) {
        EXPECT_GE(c.grid, 16) << c.id();
        EXPECT_LE(c.grid, 24) << c.id();
        EXPECT_LE(c.frames, 20);
        frames += c.frames;
    }
    EXPECT_LT(frames * p.repeats, 3000);
    set_all_frames(p, 7);
    for (const auto& c : build_sweep(p, cases())) EXPECT_EQ(c.frames, 7);
}

TEST(SweepDefinition, UnknownCaseIsAnInputError)
{
    SweepPlan p = quick_plan();
    p.seed_cases = {"no-such-case"};
    EXPECT_THROW(build_sweep(p, cases()), InputError);
}

}  // namespace
}  // namespace fixdec::app::report
