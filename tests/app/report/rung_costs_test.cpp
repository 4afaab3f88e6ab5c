// The ladder's tables follow the data: the 1% rule, ratios to IM in the same run, motion
// distances relative to the cloth, pass caps read from frames.csv, first frames, and the
// substeps explanation.
#include "app/report/rung_costs.hpp"

#include "app/report/config_runner.hpp"
#include "app/report/synthetic_measurements.hpp"

#include <gtest/gtest.h>

namespace fixdec::app::report {
namespace {

// A ladder measurement: frame `frame_ms`, of which `response_share` is the response.
Measurement rung(const std::string& c, const std::string& response, double frame_ms, double response_share)
{
    Measurement m = test::synthetic("ladder", c, "fixdec", response, {1.0, 1.0, 1.0});
    for (auto& r : m.repeats) {
        r.frame_ms = frame_ms;
        r.response_ms = response_share * frame_ms;
        r.broadphase_ms = 0.1 * frame_ms;
        r.effects_ms = frame_ms - r.response_ms - r.broadphase_ms;
        r.stage_ms = {
            {"integrate", 0.1 * frame_ms}, {"strain_limit", 0.2 * frame_ms}, {"strain_limit_2", 0.1 * frame_ms}};
    }
    return m;
}

TEST(RungCosts, UnderOnePercentOfTheFrameIsNoMeasurableDifference)
{
    const Measurement im = rung("c", "im", 2.0, 0.009), pcm = rung("c", "pcm", 2.4, 0.005);
    EXPECT_TRUE(response_negligible(im));
    EXPECT_EQ(time_ratio_text(pcm, im), "no measurable difference");
    // One response over 1%: the ratio is measured.
    const Measurement im_heavy = rung("c", "im", 2.0, 0.02);
    EXPECT_FALSE(response_negligible(im_heavy));
    EXPECT_EQ(time_ratio_text(pcm, im_heavy), "1.20x");
}

TEST(RungCosts, RatiosAreToIMInTheSameRunAndSharesAddUp)
{
    const std::vector<Measurement> all = {rung("a", "pcm", 2.0, 0.5), rung("a", "im", 2.0, 0.5),
                                          rung("a", "ccd", 6.0, 0.9), rung("b", "im", 1.0, 0.5),
                                          rung("b", "ccd", 10.0, 0.9)};
    const auto t = rung_ratio_table(all, "im");
    ASSERT_EQ(t.rows.size(), 2u);
    ASSERT_EQ(t.headers, (std::vector<std::string>{"case", "grid", "im frame ms", "pcm / im", "ccd / im"}));
    EXPECT_EQ(t.rows[0], (std::vector<std::string>{"a", "33x33", "2.00", "1.00x", "3.00x"}));
    EXPECT_EQ(t.rows[1], (std::vector<std::string>{"b", "33x33", "1.00", "not measured", "10.0x"}));
    const auto costs = rung_cost_table(all, "im");
    ASSERT_EQ(costs.rows.size(), 5u);
    // ccd on a: response 90%, strain limiting 30%... of a frame that the stages cannot exceed.
    EXPECT_EQ(costs.rows[2][3], "3.00x");
    EXPECT_EQ(costs.rows[2][4], "90.0%");
    EXPECT_EQ(costs.rows[2][5], "30.0%");
    EXPECT_DOUBLE_EQ(strain_limit_ms(all[2]), 1.8);
}

TEST(RungCosts, TheSummaryCountsCleanRunsAndTheLargestStrainPerRung)
{
    std::vector<Measurement> all = {rung("a", "im", 2.0, 0.5), rung("a", "ccd", 6.0, 0.9), rung("b", "im", 1.0, 0.5),
                                    rung("b", "ccd", 10.0, 0.9)};
    for (auto& m : all) m.strain_limit = 0.1;
    all[1].counts[oracle::Metric::crossings] = 0;
    all[3].counts[oracle::Metric::crossings] = 0;
    all[3].max_strain = 0.6;
    all[3].impact_zone_max_particles = 109;
    all[0].counts[oracle::Metric::crossings] = 4;
    all[2].counts[oracle::Metric::crossings] = 0;
    const auto lines = ladder_summary(all, "im");
    ASSERT_GE(lines.size(), 2u);
    EXPECT_NE(lines[0].find("**im**: 1 of 2 runs"), std::string::npos) << lines[0];
    EXPECT_NE(lines[1].find("**ccd**: 2 of 2 runs"), std::string::npos) << lines[1];
    EXPECT_NE(lines[1].find("3.00x to 10.0x"), std::string::npos) << lines[1];
    EXPECT_NE(lines[1].find("max strain up to 0.600 (strain limit 0.100)"), std::string::npos) << lines[1];
    EXPECT_NE(lines[1].find("109 particles (10.0% of its cloth)"), std::string::npos) << lines[1];
}

TEST(RungCosts, MotionDistanceIsRelativeToTheClothAndEnergiesAreRatios)
{
    Measurement a = rung("c", "ccd", 1.0, 0.5), b = rung("c", "im", 1.0, 0.5);
    a.cloth_extent = b.cloth_extent = 2.0;
    b.motion = {{{0, 1, 0}, 1.0}, {{0, 1, 0}, 2.0}, {{0, 1, 0}, 3.0}};
    a.motion = {{{0, 1, 0}, 1.0}, {{0.3, 1, 0.4}, 1.0}, {{0, 1.1, 0}, 1.0}};
    const MotionComparison mc = compare_motion(a, b);
    EXPECT_EQ(mc.frames, 3);
    EXPECT_DOUBLE_EQ(mc.max_com_distance, 0.25);  // 0.5 m of a 2 m cloth
    EXPECT_EQ(mc.frame_of_max, 2);
    ASSERT_TRUE(mc.ke_ratio.has_value());
    EXPECT_DOUBLE_EQ(*mc.ke_ratio, 0.5);
    b.motion = {{{0, 1, 0}, 0.0}};
    EXPECT_FALSE(compare_motion(a, b).ke_ratio.has_value());  // IM at rest: no ratio, never Inf
    const std::vector<Measurement> all = {b, a};
    EXPECT_EQ(motion_table(all, "im").rows.size(), 1u);
}

TEST(RungCosts, PassCapsAndFirstFramesComeFromFramesCsv)
{
    const auto t = parse_frames_csv("frame,strain_limit_passes,pairs_contact,strain_limit_2_passes,penetrations,"
                                    "strain_limit_capped,strain_limit_2_capped\n"
                                    "1,5,0,2,,1,0\n"
                                    "2,3,0,7,0,0,0\n"
                                    "3,5,4,7,2,1,0\n",
                                    "frames.csv");
    Scene s;
    EffectSpec sl;
    sl.type = EffectType::strain_limit;
    sl.iterations = 5;
    s.effects.push_back(sl);
    s.effects.push_back(EffectSpec{});  // gravity between them
    sl.iterations = 8;
    s.effects.push_back(sl);
    const auto hits = detail::pass_cap_hits(t, s);
    ASSERT_EQ(hits.size(), 1u);  // the second stage never ran its 8 passes
    EXPECT_EQ(hits[0], (PassCapHits{"strain_limit", 5, 2, 1}));
    EXPECT_EQ(detail::first_frame_over_zero(t, "pairs_contact"), 3);
    EXPECT_EQ(detail::first_frame_over_zero(t, "penetrations"), 3);
    EXPECT_EQ(detail::first_frame_over_zero(t, "no_such_column"), -1);
    const auto never = parse_frames_csv("frame,crossings\n1,0\n2,\n", "f.csv");
    EXPECT_EQ(detail::first_frame_over_zero(never, "crossings"), 0);
    const auto unmeasured = parse_frames_csv("frame,crossings\n1,\n", "f.csv");
    EXPECT_EQ(detail::first_frame_over_zero(unmeasured, "crossings"), -1);
}

TEST(RungCosts, SubstepsRemarksCompareRatesFromEachRunsFirstContact)
{
    // 4 substeps: folds late and looks clean over a 100-frame window; 8: folds early.
    auto knob = [](int substeps, int first_contact, int first_pen, std::uint64_t pen) {
        Measurement m = test::synthetic("knobs", "crumple-squeeze", "fixdec", "im", {1.0}, pen);
        m.config.substeps = substeps;
        m.config.frames = m.frames_run = 200;
        m.first_contact_frame = first_contact;
        m.first_penetration_frame = first_pen;
        return m;
    };
    // Per frame over 200: 252 at 4, 278 at 8; from the first contact on: 427 and 337.
    const std::vector<Measurement> all = {knob(8, 36, 62, 278 * 200), knob(4, 83, 131, 252 * 200)};
    const auto remarks = substeps_remarks(all);
    ASSERT_EQ(remarks.size(), 1u);
    const std::string& r = remarks[0];
    EXPECT_NE(r.find("do not share a motion"), std::string::npos) << r;
    EXPECT_NE(r.find("252 at 4, 278 at 8 substeps (not monotone)"), std::string::npos) << r;
    EXPECT_NE(r.find("427 at 4, 337 at 8 (falling"), std::string::npos) << r;
    EXPECT_NE(r.find("4 substeps (first penetration at frame 131)"), std::string::npos) << r;
    const auto t = substeps_table(all);
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0][2], "4");  // sorted by substeps
    EXPECT_EQ(t.rows[0][9], "427");
}

}  // namespace
}  // namespace fixdec::app::report
