// compare_with_baseline (app/baseline.cpp), one test per rule at and just past its tolerance, and
// `fixdec run --baseline` end to end.
#include "app/baseline.hpp"
#include "core/types.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

namespace fixdec {
namespace {

using nlohmann::json;

json base_summary()
{
    return json{
        {"frames", 10},
        {"pair_reduction", 0.9},
        {"self_collision", {{"pairs_contact", 1000}}},
        {"penetrations", 100},
        {"missed_contacts", 50},
        {"crossings", 200},
        {"wall_ms", 1000.0},
        {"effects", json::array({{{"name", "springs"}, {"time_ms", 100.0}}, {{"name", "tiny"}, {"time_ms", 0.5}}})}};
}

std::vector<std::string> compare(const json& cur, const json& base = base_summary())
{
    return app::compare_with_baseline(cur, base, app::BaselineTolerance{});
}

bool mentions(const std::vector<std::string>& r, const std::string& what)
{
    for (const auto& line : r)
        if (line.find(what) != std::string::npos) return true;
    return false;
}

TEST(Baseline, IdenticalSummaryHasNoRegression) { EXPECT_TRUE(compare(base_summary()).empty()); }

TEST(Baseline, PairReductionMayDropByTheTolerance)
{
    json c = base_summary();
    c["pair_reduction"] = 0.9 - 0.004;
    EXPECT_TRUE(compare(c).empty());
    c["pair_reduction"] = 0.9 - 0.006;
    EXPECT_EQ(compare(c).size(), 1u);
    EXPECT_TRUE(mentions(compare(c), "pair_reduction"));
    c["pair_reduction"] = 0.99;  // better is fine
    EXPECT_TRUE(compare(c).empty());
}

TEST(Baseline, ContactsMayChangeByTwoPercentEitherWay)
{
    json c = base_summary();
    for (int v : {980, 1020}) {
        c["self_collision"]["pairs_contact"] = v;
        EXPECT_TRUE(compare(c).empty()) << v;
    }
    for (int v : {979, 1021}) {
        c["self_collision"]["pairs_contact"] = v;
        EXPECT_TRUE(mentions(compare(c), "pairs_contact")) << v;
    }
    // At least 1: a baseline of 0 contacts allows 1.
    json b = base_summary();
    b["self_collision"]["pairs_contact"] = 0;
    c["self_collision"]["pairs_contact"] = 1;
    EXPECT_TRUE(compare(c, b).empty());
    c["self_collision"]["pairs_contact"] = 2;
    EXPECT_TRUE(mentions(compare(c, b), "pairs_contact"));
}

class BaselineViolationCount : public ::testing::TestWithParam<const char*> {};

// penetrations, missed_contacts and crossings may grow by 2 %; fewer is never a regression.
TEST_P(BaselineViolationCount, MayGrowByTwoPercent)
{
    const std::string key = GetParam();
    json c = base_summary();
    const int b = c[key].get<int>();  // 100, 50, 200: 2 % is a whole number
    c[key] = b + b / 50;
    EXPECT_TRUE(compare(c).empty());
    c[key] = b + b / 50 + 1;
    EXPECT_EQ(compare(c).size(), 1u);
    EXPECT_TRUE(mentions(compare(c), key));
    c[key] = 0;
    EXPECT_TRUE(compare(c).empty());
    // From a clean baseline, one more is a regression.
    json clean = base_summary();
    clean[key] = 0;
    c[key] = 1;
    EXPECT_TRUE(mentions(compare(c, clean), key));
}
INSTANTIATE_TEST_SUITE_P(Counts, BaselineViolationCount,
                         ::testing::Values("penetrations", "missed_contacts", "crossings"));

TEST(Baseline, WallTimeMayGrowByTheTimeTolerance)
{
    json c = base_summary();
    c["wall_ms"] = 1500.0;
    EXPECT_TRUE(compare(c).empty());
    c["wall_ms"] = 1501.0;
    EXPECT_TRUE(mentions(compare(c), "wall_ms"));
    app::BaselineTolerance loose;
    loose.time = 1.0;
    EXPECT_TRUE(app::compare_with_baseline(c, base_summary(), loose).empty());
}

TEST(Baseline, EffectTimeMayGrowByTheTimeTolerance)
{
    json c = base_summary();
    c["effects"][0]["time_ms"] = 150.0;
    EXPECT_TRUE(compare(c).empty());
    c["effects"][0]["time_ms"] = 151.0;
    EXPECT_TRUE(mentions(compare(c), "springs time_ms"));
    // An effect under 1 ms in the baseline is noise: not compared.
    c = base_summary();
    c["effects"][1]["time_ms"] = 50.0;
    EXPECT_TRUE(compare(c).empty());
}

TEST(Baseline, MetricMissingFromTheRunIsARegression)
{
    for (const char* key : {"pair_reduction", "penetrations", "missed_contacts", "crossings", "wall_ms"}) {
        json c = base_summary();
        c.erase(key);
        const auto r = compare(c);
        ASSERT_EQ(r.size(), 1u) << key;
        EXPECT_NE(r[0].find(std::string(key) + ": in the baseline"), std::string::npos) << r[0];
        EXPECT_NE(r[0].find("missing"), std::string::npos) << r[0];
    }
    json c = base_summary();
    c["self_collision"].erase("pairs_contact");
    EXPECT_TRUE(mentions(compare(c), "self_collision.pairs_contact: in the baseline"));
    c = base_summary();
    c.erase("self_collision");
    EXPECT_TRUE(mentions(compare(c), "self_collision.pairs_contact"));
    c = base_summary();
    c["effects"].erase(0);
    EXPECT_TRUE(mentions(compare(c), "effect springs: in the baseline but missing"));
}

TEST(Baseline, MetricNotMeasuredInTheRunIsARegression)
{
    for (const char* key : {"penetrations", "missed_contacts", "crossings"}) {
        json c = base_summary();
        c[key] = nullptr;
        const auto r = compare(c);
        ASSERT_EQ(r.size(), 1u) << key;
        EXPECT_NE(r[0].find("not measured"), std::string::npos) << r[0];
    }
}

TEST(Baseline, MetricTheBaselineDidNotMeasureIsNotCompared)
{
    json b = base_summary();
    b["crossings"] = nullptr;
    b.erase("penetrations");
    json c = base_summary();
    c["crossings"] = 1e9;
    c["penetrations"] = nullptr;
    EXPECT_TRUE(compare(c, b).empty());
}

TEST(Baseline, NotASummaryIsAnInputError)
{
    EXPECT_THROW(compare(base_summary(), json::array()), InputError);
    EXPECT_THROW(compare(base_summary(), json{{"penetrations", 1}}), InputError);
}

TEST(BaselineCommand, RunAgainstItsOwnSummaryAndAgainstAWorseOne)
{
    test::TempDir dir;
    const std::string run = test::fixdec_binary().string() + " run " +
                            (test::source_dir() / "cases" / "hanging-2.toml").string() +
                            " --frames 3 --oracle cgal,contacts --quiet";
    ASSERT_EQ(test::run_process(run + " --out " + (dir.path / "a").string()).exit_code, 0);
    const json summary = json::parse(test::read_text(dir.path / "a" / "summary.json"));
    ASSERT_TRUE(summary["self_collision"]["pairs_contact"].is_number());
    ASSERT_TRUE(summary["crossings"].is_null());  // no continuous oracle in this run
    // The same scene again, timings free (a shared machine): no regression.
    auto r = test::run_process(run + " --time-tolerance 1000 --baseline " + (dir.path / "a" / "summary.json").string() +
                               " --out " + (dir.path / "b").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    // A baseline that had 100 more contacts and measured crossings: both are regressions.
    json worse = summary;
    worse["self_collision"]["pairs_contact"] = summary["self_collision"]["pairs_contact"].get<std::uint64_t>() + 100;
    worse["crossings"] = 0;
    test::write_text(dir.path / "worse.json", worse.dump());
    r = test::run_process(run + " --time-tolerance 1000 --baseline " + (dir.path / "worse.json").string() + " --out " +
                          (dir.path / "c").string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("regression against"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("pairs_contact"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("crossings: in the baseline (0) but not measured"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fixdec
