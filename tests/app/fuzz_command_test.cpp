// `fixdec fuzz`: same seed same cases, shards that merge into the whole campaign, minimised
// failures that replay, JUnit output, and the generator always producing valid, replayable scenes.
#include "app/fuzz_campaign.hpp"
#include "core/scene/scene_writer.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fixdec {
namespace {

using test::run_process;
std::string bin() { return test::fixdec_binary().string(); }

nlohmann::json fuzz_json(const std::filesystem::path& dir)
{
    return nlohmann::json::parse(test::read_text(dir / "fuzz.json"));
}

TEST(Fuzz, GeneratedScenesAreValidAndRoundTrip)
{
    for (std::uint64_t c = 0; c < 200; ++c) {
        const Scene s = app::generate_fuzz_scene(42, c);
        const std::string text = scene_to_toml(s);
        Scene back;
        ASSERT_NO_THROW(back = parse_scene(text, "fuzz.toml")) << text;
        EXPECT_EQ(scene_to_toml(back), text);
    }
    // Deterministic: the same (seed, index) gives the same scene, another index another one.
    EXPECT_EQ(scene_to_toml(app::generate_fuzz_scene(7, 3)), scene_to_toml(app::generate_fuzz_scene(7, 3)));
    EXPECT_NE(scene_to_toml(app::generate_fuzz_scene(7, 3)), scene_to_toml(app::generate_fuzz_scene(7, 4)));
}

TEST(Fuzz, SameSeedSameCampaignAndShardsMergeToTheWhole)
{
    test::TempDir dir;
    const auto whole = dir.path / "whole", again = dir.path / "again";
    const auto s0 = dir.path / "s0", s1 = dir.path / "s1", merged = dir.path / "merged";
    const std::string base = bin() + " fuzz --seed 5 --cases 24 --max-shrink-trials 4 --fail-on none";
    ASSERT_EQ(run_process(base + " --jobs 2 --out " + whole.string()).exit_code, 0);
    ASSERT_EQ(run_process(base + " --jobs 1 --out " + again.string()).exit_code, 0);
    ASSERT_EQ(run_process(base + " --shard 0/2 --out " + s0.string()).exit_code, 0);
    ASSERT_EQ(run_process(base + " --shard 1/2 --out " + s1.string()).exit_code, 0);
    const auto m = run_process(bin() + " fuzz --merge " + s0.string() + " " + s1.string() + " --out " +
                               merged.string() + " --fail-on none");
    ASSERT_EQ(m.exit_code, 0) << m.output;
    const auto a = fuzz_json(whole), b = fuzz_json(again), c = fuzz_json(merged);
    EXPECT_EQ(a["cases_run"], 24);
    EXPECT_EQ(a["failures_by_kind"], b["failures_by_kind"]);
    EXPECT_EQ(a["failed_cases"].size(), b["failed_cases"].size());
    EXPECT_EQ(c["cases_run"], 24);
    EXPECT_EQ(c["failures_by_kind"], a["failures_by_kind"]);
    EXPECT_EQ(fuzz_json(s0)["cases_run"], 12);
}

TEST(Fuzz, FailuresAreMinimisedReplayableAndReportedInJunit)
{
    test::TempDir dir;
    const auto out = dir.path / "f";
    const auto junit = dir.path / "fuzz.xml";
    const auto r =
        run_process(bin() + " fuzz --seed 1 --cases 30 --jobs 2 --out " + out.string() + " --junit " + junit.string());
    const auto j = fuzz_json(out);
    ASSERT_GT(j["failures"].get<int>(), 0) << "seed 1 is expected to find penetrations (particle-only responses)";
    EXPECT_EQ(r.exit_code, 1) << "a campaign that finds failures must exit non-zero";
    const std::string xml = test::read_text(junit);
    EXPECT_NE(xml.find("<testsuite name=\"fixdec-fuzz\" tests=\"30\""), std::string::npos) << xml.substr(0, 300);
    EXPECT_NE(xml.find("<failure message="), std::string::npos);
    int replayed = 0;
    for (const auto& f : j["failed_cases"]) {
        const auto d = out / f["dir"].get<std::string>();
        ASSERT_TRUE(std::filesystem::exists(d / "scene.toml"));
        const auto rec = nlohmann::json::parse(test::read_text(d / "discrepancy.json"));
        EXPECT_EQ(rec["kind"], f["kind"]);
        if (rec["kind"] == "internal_error") continue;
        // The minimised scene still fails the gate when replayed.
        const auto rr = run_process(bin() + " run " + (d / "scene.toml").string() + " --gate --quiet --out " +
                                    (d / "replay").string());
        EXPECT_EQ(rr.exit_code, 1) << d << "\n" << rr.output;
        if (++replayed == 3) break;
    }
    EXPECT_GT(replayed, 0);
}

// The minimiser shrinks a failing case's grid with the report's resize (one function): the
// thickness and an accordion's fold gap keep their ratio to the grid spacing. Its own copy did
// not scale fold_gap, so a shrunk accordion started with layers far apart in spacings.
TEST(Fuzz, GridShrinkScalesTheFoldGap)
{
    Scene s = app::generate_fuzz_scene(3, 0);
    s.cloth.nx = 18;
    s.cloth.ny = 18;
    s.cloth.width = 0.5;  // the u spacing is the smaller one, so shrinking nx changes the spacing
    s.cloth.height = 1.0;
    s.cloth.shape = ClothShape::accordion;
    s.cloth.fold_layers = 4;
    s.cloth.thickness = 0.01;
    s.cloth.fold_gap = 0.006;
    s.pins.clear();
    const auto t = app::smaller_grid(s, 0);
    ASSERT_TRUE(t.has_value());
    EXPECT_EQ(t->cloth.nx, 12);
    EXPECT_EQ(t->cloth.ny, 18);
    const double ratio = (0.5 / 11) / (0.5 / 17);
    EXPECT_DOUBLE_EQ(t->cloth.fold_gap, 0.006 * ratio);
    EXPECT_DOUBLE_EQ(t->cloth.thickness, 0.01 * ratio);
    const auto u = app::smaller_grid(*t, 1);
    ASSERT_TRUE(u.has_value());
    EXPECT_EQ(u->cloth.ny, 12);
    EXPECT_DOUBLE_EQ(u->cloth.fold_gap, t->cloth.fold_gap) << "the v spacing (1/11) is not the smaller one";
    Scene four = s;
    four.cloth.nx = 4;
    EXPECT_FALSE(app::smaller_grid(four, 0).has_value());
}

TEST(Fuzz, BadOptionsExitTwo)
{
    test::TempDir dir;
    EXPECT_EQ(run_process(bin() + " fuzz --cases 3 --shard 2/2 --out " + dir.path.string()).exit_code, 2);
    EXPECT_EQ(run_process(bin() + " fuzz --cases 3 --shard x --out " + dir.path.string()).exit_code, 2);
    EXPECT_EQ(
        run_process(bin() + " fuzz --merge " + (dir.path / "nope").string() + " --out " + dir.path.string()).exit_code,
        2);
}

}  // namespace
}  // namespace fixdec
