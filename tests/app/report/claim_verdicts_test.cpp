// Each verdict follows the data: flip what was measured and the verdict flips with it.
#include "app/report/claim_verdicts.hpp"

#include "app/report/synthetic_measurements.hpp"

#include <gtest/gtest.h>

namespace fixdec::app::report {
namespace {

const ClaimVerdict& by_id(const std::vector<ClaimVerdict>& vs, const std::string& id)
{
    for (const auto& v : vs)
        if (v.id == id) return v;
    throw std::runtime_error("no verdict " + id);
}

TEST(ClaimVerdicts, SpreadsDecideTheOrder)
{
    const Spread a = spread_of({2.0, 2.1}), b = spread_of({1.0, 1.1}), c = spread_of({1.05, 2.05});
    EXPECT_EQ(compare_spreads(a, b), Order::Slower);
    EXPECT_EQ(compare_spreads(b, a), Order::Faster);
    EXPECT_EQ(compare_spreads(a, c), Order::Overlap);
    EXPECT_EQ(tally(3, 0, 3), Verdict::Agrees);
    EXPECT_EQ(tally(0, 1, 3), Verdict::Disagrees);
    EXPECT_EQ(tally(1, 2, 3), Verdict::Partly);
    EXPECT_EQ(tally(0, 0, 3), Verdict::Unconfirmed);
    EXPECT_EQ(tally(0, 0, 0), Verdict::NotMeasured);
}

TEST(ClaimVerdicts, SeedLikeDataAgreesWithTheSeed)
{
    // IM 1.5x PCM, no IM penetration, FixDeC 10x faster and missing nothing.
    const auto vs = judge_seed_claims(test::seed_group(10.0, 1.0, 1.5, 0));
    EXPECT_EQ(by_id(vs, "im-costs-more").verdict, Verdict::Agrees);
    EXPECT_EQ(by_id(vs, "im-stops-penetration").verdict, Verdict::Agrees);
    EXPECT_EQ(by_id(vs, "fixdec-finds-every-contact").verdict, Verdict::Agrees);
    EXPECT_EQ(by_id(vs, "fixdec-faster").verdict, Verdict::Agrees);
    EXPECT_NE(by_id(vs, "fixdec-faster").measured.find("10.0x"), std::string::npos)
        << by_id(vs, "fixdec-faster").measured;
    EXPECT_EQ(by_id(vs, "fixdec-im-faster-than-pcm").verdict, Verdict::Disagrees);  // IM is slower here
    EXPECT_EQ(by_id(vs, "fixdec-fewer-tests").verdict, Verdict::Agrees);
}

TEST(ClaimVerdicts, ContraryDataDisagrees)
{
    // IM cheaper than PCM, IM still penetrates, FixDeC slower than brute force and missing contacts.
    const auto vs = judge_seed_claims(test::seed_group(1.0, 2.0, 0.5, 7, 3));
    EXPECT_EQ(by_id(vs, "im-costs-more").verdict, Verdict::Disagrees);
    const auto& pen = by_id(vs, "im-stops-penetration");
    EXPECT_EQ(pen.verdict, Verdict::Disagrees);
    // 7 against PCM's 50 per 100 frames: the rates are printed, and IM's share of PCM's.
    EXPECT_NE(pen.measured.find("im 0.0700"), std::string::npos) << pen.measured;
    EXPECT_NE(pen.measured.find("pcm 0.500"), std::string::npos) << pen.measured;
    EXPECT_NE(pen.measured.find("14%"), std::string::npos) << pen.measured;
    EXPECT_EQ(by_id(vs, "fixdec-finds-every-contact").verdict, Verdict::Disagrees);
    EXPECT_EQ(by_id(vs, "fixdec-faster").verdict, Verdict::Disagrees);
    EXPECT_EQ(by_id(vs, "fixdec-im-faster-than-pcm").verdict, Verdict::Agrees);
    EXPECT_EQ(by_id(vs, "fixdec-no-penetration").verdict, Verdict::Disagrees);
}

TEST(ClaimVerdicts, NoDifferenceBeyondTheSpreadIsNotConfirmation)
{
    // IM exactly as fast as PCM: the seed's "IM costs more" is neither confirmed nor refuted.
    const auto vs = judge_seed_claims(test::seed_group(10.0, 1.0, 1.0, 0));
    EXPECT_EQ(by_id(vs, "im-costs-more").verdict, Verdict::Unconfirmed);
    EXPECT_EQ(by_id(vs, "fixdec-im-faster-than-pcm").verdict, Verdict::Unconfirmed);
    EXPECT_EQ(verdict_name(Verdict::Unconfirmed), "not confirmed");
}

TEST(ClaimVerdicts, NothingTouchedIsNotTestedAndAContradictionStaysOne)
{
    auto ms = test::seed_group(10.0, 1.0, 1.5, 0);
    for (auto& m : ms) m.counts.pairs_contact = 0;  // a --quick sweep: the cloth never touched itself
    const auto vs = judge_seed_claims(ms);
    EXPECT_EQ(by_id(vs, "fixdec-finds-every-contact").verdict, Verdict::NotTested);
    EXPECT_EQ(by_id(vs, "im-stops-penetration").verdict, Verdict::NotTested);
    // PCM and no response penetrate in seed_group: a contradiction, contact or not.
    EXPECT_EQ(by_id(vs, "fixdec-no-penetration").verdict, Verdict::Disagrees);
    for (auto& m : ms) m.counts[oracle::Metric::penetrations] = 0;
    EXPECT_EQ(by_id(judge_seed_claims(ms), "fixdec-no-penetration").verdict, Verdict::NotTested);
    EXPECT_EQ(by_id(vs, "fixdec-faster").verdict, Verdict::Agrees);  // times are measured with or without contact
    EXPECT_EQ(verdict_name(Verdict::NotTested), "not tested");
    // Penetrations without a contact still contradict "IM solves the penetration problem".
    auto pen = test::seed_group(10.0, 1.0, 1.5, 7);
    for (auto& m : pen) m.counts.pairs_contact = 0;
    EXPECT_EQ(by_id(judge_seed_claims(pen), "im-stops-penetration").verdict, Verdict::Disagrees);
    EXPECT_EQ(unless_untouched(Verdict::Disagrees, false), Verdict::Disagrees);
    EXPECT_EQ(unless_untouched(Verdict::Agrees, true), Verdict::Agrees);
}

TEST(ClaimVerdicts, ResponsesUnderOnePercentOfTheFrameAreNoMeasurableDifference)
{
    // IM 1.5x PCM beyond the spread, but both responses take 0.5% of the frame: what differs is
    // the broad phase, not the response.
    auto ms = test::seed_group(10.0, 1.0, 1.5, 0);
    for (auto& m : ms)
        for (auto& r : m.repeats) r.response_ms = 0.005 * r.frame_ms;
    const auto vs = judge_seed_claims(ms);
    for (const char* id : {"im-costs-more", "fixdec-im-faster-than-pcm"}) {
        const auto& v = by_id(vs, id);
        EXPECT_EQ(v.verdict, Verdict::Unconfirmed) << id;
        EXPECT_NE(v.measured.find("no measurable difference"), std::string::npos) << v.measured;
    }
}

TEST(ClaimVerdicts, NoMeasurementsMeansNotMeasured)
{
    for (const auto& v : judge_seed_claims({})) EXPECT_EQ(v.verdict, Verdict::NotMeasured) << v.id;
    for (const auto& v : judge_harness({})) EXPECT_EQ(v.verdict, Verdict::NotMeasured) << v.id;
}

TEST(ClaimVerdicts, HarnessNoticesBackendsThatChangeTheResult)
{
    auto ms = test::seed_group(10.0, 1.0, 1.5, 0);
    EXPECT_EQ(by_id(judge_harness(ms), "backend-invariance").verdict, Verdict::Agrees);
    ms[1].counts.pairs_contact += 1;  // hanging-1 / none / fixdec now differs from its brute run
    const auto harness = judge_harness(ms);
    const auto& v = by_id(harness, "backend-invariance");
    EXPECT_EQ(v.verdict, Verdict::Disagrees);
    EXPECT_NE(v.measured.find("1 of 9"), std::string::npos) << v.measured;
    ms[0].repeatable = false;
    EXPECT_EQ(by_id(judge_harness(ms), "repeatable").verdict, Verdict::Disagrees);
}

}  // namespace
}  // namespace fixdec::app::report
