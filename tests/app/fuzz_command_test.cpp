// `fixdec fuzz`: same seed same cases, shards that merge into the whole campaign, minimised
// failures that replay, JUnit output, and the generator always producing valid, replayable scenes.
#include "app/fuzz_campaign.hpp"
#include "core/scene/scene_writer.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>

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
    EXPECT_EQ(c["cases_by_response"], a["cases_by_response"]);
    EXPECT_EQ(c["failures_by_response"], a["failures_by_response"]);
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

bool has_oracle(const Scene& s, const std::string& name)
{
    return std::find(s.oracles.begin(), s.oracles.end(), name) != s.oracles.end();
}

Response response_of(const Scene& s)
{
    for (const auto& e : s.effects)
        if (e.type == EffectType::self_collision) return e.response;
    ADD_FAILURE() << "fuzz scene without self_collision";
    return Response::none;
}

// The generator draws every registered response, the intersection-free rungs among them, and
// judges exactly those with the continuous oracle (their crossings are failures).
TEST(Fuzz, GeneratesEveryResponseAndJudgesTheIntersectionFreeRungsContinuously)
{
    std::map<Response, int> seen;
    for (std::uint64_t c = 0; c < 100; ++c) {
        const Scene s = app::generate_fuzz_scene(42, c);
        const Response r = response_of(s);
        ++seen[r];
        EXPECT_EQ(has_oracle(s, "continuous"), intersection_free(r)) << name_of(r);
        EXPECT_TRUE(has_oracle(s, "cgal"));
    }
    for (const Response r : enum_values<Response>()) EXPECT_GT(seen[r], 0) << name_of(r);

    app::FuzzGenerator only;
    only.responses = app::parse_fuzz_responses("ccd,proximity");
    ASSERT_EQ(only.responses.size(), 2u);
    std::map<Response, int> picked;
    for (std::uint64_t c = 0; c < 40; ++c) ++picked[response_of(app::generate_fuzz_scene(42, c, only))];
    EXPECT_EQ(picked.size(), 2u);
    EXPECT_GT(picked[Response::ccd], 0);
    EXPECT_GT(picked[Response::proximity], 0);
    EXPECT_THROW(app::parse_fuzz_responses("ccd,IM"), InputError);
    EXPECT_THROW(app::parse_fuzz_responses("ccd,"), InputError);
    EXPECT_THROW(app::parse_fuzz_responses(""), InputError);
}

// The deep profile: grids up to 64 x 64 and runs up to 300 frames, beyond the standard ranges;
// its scenes are valid and round-trip.
TEST(Fuzz, DeepProfileReachesLargeGridsAndLongRuns)
{
    app::FuzzGenerator deep;
    deep.profile = app::FuzzProfile::deep;
    int max_side = 0, max_frames = 0, min_side = 1000;
    for (std::uint64_t c = 0; c < 200; ++c) {
        const Scene s = app::generate_fuzz_scene(9, c, deep);
        max_side = std::max({max_side, s.cloth.nx, s.cloth.ny});
        min_side = std::min({min_side, s.cloth.nx, s.cloth.ny});
        max_frames = std::max(max_frames, s.time.frames);
        EXPECT_LE(std::max(s.cloth.nx, s.cloth.ny), 64);
        EXPECT_LE(s.time.frames, 300);
        ASSERT_NO_THROW(parse_scene(scene_to_toml(s), "deep.toml")) << scene_to_toml(s);
    }
    EXPECT_GE(max_side, 60);
    EXPECT_GT(min_side, 18 - 3);
    EXPECT_GE(max_frames, 280);
    for (std::uint64_t c = 0; c < 200; ++c) {
        const Scene s = app::generate_fuzz_scene(9, c);
        EXPECT_LE(std::max(s.cloth.nx, s.cloth.ny), 18);
        EXPECT_LE(s.time.frames, 40);
    }
}

// A small campaign of the intersection-free rungs only: every case judged by cgal and continuous,
// none fails. (With CcdResponse::apply returning at once, this campaign fails: checked by hand.)
// The same cases with the response taken away do fail on penetrations or crossings, so the
// campaign's judges see what a broken rung would leave.
TEST(Fuzz, IntersectionFreeCampaignIsCleanAndWouldCatchABrokenRung)
{
    test::TempDir dir;
    const auto out = dir.path / "f";
    const auto r = run_process(bin() + " fuzz --seed 3 --cases 8 --jobs 2 --responses ccd,proximity --out " +
                               out.string() + " --max-shrink-trials 0");
    const auto j = fuzz_json(out);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(j["cases_run"], 8);
    EXPECT_EQ(j["failures"], 0) << j.dump(2);
    EXPECT_GT(j["cases_by_response"].value("ccd", 0), 0);
    EXPECT_GT(j["cases_by_response"].value("proximity", 0), 0);

    app::FuzzGenerator gen;
    gen.responses = {Response::ccd, Response::proximity};
    int failing = 0;
    for (std::uint64_t c = 0; c < 8; ++c) {
        Scene s = app::generate_fuzz_scene(3, c, gen);
        ASSERT_TRUE(has_oracle(s, "continuous"));
        for (auto& e : s.effects)
            if (e.type == EffectType::self_collision) e.response = Response::none;
        app::RunOptions opt;
        opt.write_outputs = false;
        opt.stop_at_first_violation = true;
        const app::RunTotals t = app::run_scene(s, opt);
        if (t.first_violation_kind == oracle::DiscrepancyKind::penetration ||
            t.first_violation_kind == oracle::DiscrepancyKind::crossing)
            ++failing;
    }
    EXPECT_GT(failing, 0) << "seed 3's cases do not touch themselves: the campaign would not test the rung";
}

TEST(Fuzz, BadOptionsExitTwo)
{
    test::TempDir dir;
    EXPECT_EQ(run_process(bin() + " fuzz --cases 3 --shard 2/2 --out " + dir.path.string()).exit_code, 2);
    EXPECT_EQ(run_process(bin() + " fuzz --cases 3 --shard x --out " + dir.path.string()).exit_code, 2);
    EXPECT_EQ(
        run_process(bin() + " fuzz --merge " + (dir.path / "nope").string() + " --out " + dir.path.string()).exit_code,
        2);
    EXPECT_EQ(run_process(bin() + " fuzz --cases 3 --profile huge --out " + dir.path.string()).exit_code, 2);
    EXPECT_EQ(run_process(bin() + " fuzz --cases 3 --responses ccd,cdd --out " + dir.path.string()).exit_code, 2);
}

}  // namespace
}  // namespace fixdec
