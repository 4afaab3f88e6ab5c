// The sweep covers what the report promises: every shipped case on the ladder with PCM, IM,
// proximity and ccd over its own frame count, the costly rungs timed once, every backend in the
// backends group (brute only on small grids), the seed's Tables I and II, the dials, unique
// configurations, and a quick sweep that stays small.
#include "app/report/sweep_definition.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace fixdec::app::report {
namespace {

std::vector<CaseDefaults> cases()
{
    return {{"hanging-1", 33, 4, 2, 500},     {"hanging-2", 33, 4, 2, 500},       {"hanging-3", 33, 4, 2, 500},
            {"crumple-twist", 32, 4, 2, 240}, {"crumple-squeeze", 32, 4, 2, 240}, {"drop-on-sphere", 32, 4, 2, 200},
            {"accordion-fold", 32, 4, 2, 120}};
}

TEST(SweepDefinition, TheLadderHasEveryShippedCaseWithTheFourRungsOverItsOwnFrames)
{
    const SweepPlan p = full_plan();
    const auto configs = build_sweep(p, cases());
    std::map<std::string, std::set<std::string>> rungs;
    for (const auto& c : configs) {
        if (c.group != "ladder") continue;
        rungs[c.case_name].insert(c.response);
        EXPECT_EQ(c.frames, p.case_frames.at(c.case_name)) << c.id();
        EXPECT_TRUE(c.motion) << c.id();
        EXPECT_TRUE(c.oracles.empty()) << c.id();  // the case's own oracles: every trajectory judge
        const bool costly = c.response == "ccd" || c.response == "proximity";
        EXPECT_EQ(c.repeats, costly ? 1 : p.repeats) << c.id();
    }
    ASSERT_EQ(rungs.size(), 7u);
    for (const auto& [name, r] : rungs) EXPECT_EQ(r, (std::set<std::string>{"pcm", "im", "proximity", "ccd"})) << name;
    // crumple-squeeze first penetrates at frame 131 with IM: its window must hold that.
    EXPECT_GT(p.case_frames.at("crumple-squeeze"), 131);
    EXPECT_GT(p.case_frames.at("crumple-twist"), 162);  // first contact at 162
}

TEST(SweepDefinition, IdsAreUniqueAndEveryBackendAndSizeIsThere)
{
    const SweepPlan p = full_plan();
    const auto configs = build_sweep(p, cases());
    std::set<std::string> ids, backends;
    std::set<int> sizes;
    for (const auto& c : configs) {
        EXPECT_TRUE(ids.insert(c.id()).second) << "duplicate " << c.id();
        if (c.group == "backends") backends.insert(c.backend);
        if (c.group == "size") sizes.insert(c.grid);
        if (c.backend == "brute") {
            EXPECT_LE(c.particles(), p.brute_max_particles) << c.id();
        }
        if (c.group == "seed" || c.group == "backends") {
            EXPECT_EQ(c.oracles, p.backend_oracles) << c.id();
        }
        EXPECT_GT(c.grid, 1);
        EXPECT_GT(c.frames, 0);
        EXPECT_GT(c.substeps, 0);
        EXPECT_GT(c.k, 0);
        EXPECT_GE(c.repeats, 1);
    }
    EXPECT_EQ(backends, std::set<std::string>(broadphase_names().begin(), broadphase_names().end()));
    EXPECT_EQ(sizes, (std::set<int>{16, 24, 64}));
    // Tables I and II need brute force and the FixDeC cull for every seed scene and both seed rungs.
    for (const char* scene : {"hanging-1", "hanging-2", "hanging-3"})
        for (const char* rung : {"pcm", "im"})
            for (const char* backend : {"brute", "fixdec"}) {
                int n = 0;
                for (const auto& c : configs)
                    n += c.group == "seed" && c.case_name == scene && c.response == rung && c.backend == backend;
                EXPECT_EQ(n, 1) << scene << " " << rung << " " << backend;
            }
}

TEST(SweepDefinition, KnobsVarySubstepsWithEveryOracleAndKOnTheBackendsAlone)
{
    const auto configs = build_sweep(full_plan(), cases());
    std::set<int> substeps, ks;
    for (const auto& c : configs)
        if (c.group == "knobs") {
            substeps.insert(c.substeps);
            ks.insert(c.k);
            if (c.k != 2) {
                EXPECT_TRUE(is_fixdec_backend(c.backend)) << c.id();
                EXPECT_FALSE(c.oracles.empty()) << c.id();
            }
            if (c.substeps != 4) {
                EXPECT_TRUE(c.oracles.empty()) << c.id();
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
    long particle_frames = 0;
    for (const auto& c : configs) {
        EXPECT_LE(c.grid, 16) << c.id();
        EXPECT_LE(c.frames, 20);
        particle_frames += static_cast<long>(c.frames) * c.particles() * c.repeats;
    }
    EXPECT_LT(particle_frames, 300000);
    set_all_frames(p, 7);
    for (const auto& c : build_sweep(p, cases())) EXPECT_EQ(c.frames, 7);
}

TEST(SweepDefinition, FramesOfACaseComeFromThePlanElseTheCase)
{
    SweepPlan p = full_plan();
    EXPECT_EQ(p.frames_of({"accordion-fold", 32, 4, 2, 120}), 40);
    EXPECT_EQ(p.frames_of({"not-in-the-plan", 32, 4, 2, 77}), 77);
    set_all_frames(p, 9);
    EXPECT_EQ(p.frames_of({"accordion-fold", 32, 4, 2, 120}), 9);
}

TEST(SweepDefinition, UnknownCaseIsAnInputError)
{
    SweepPlan p = quick_plan();
    p.seed_cases = {"no-such-case"};
    EXPECT_THROW(build_sweep(p, cases()), InputError);
}

}  // namespace
}  // namespace fixdec::app::report
