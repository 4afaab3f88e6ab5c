// run_scene's wiring of the step observer: every substep goes to check_substep, every broad-phase
// call inside a substep to check_detection (with --judge-detections), the end-of-frame detection to
// check() only, and what they find lands in the frame's counts, frames.csv, summary.json and
// discrepancies.jsonl (bounded per kind by max_records). A fake oracle stands in for `continuous`
// and the contacts oracle's check_detection; the expected call counts come from an observer on a
// separate engine of the same scene, not from the run.
#include "app/report/frames_csv.hpp"
#include "app/run_job.hpp"
#include "core/engine/engine.hpp"
#include "core/scene/scene.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <sstream>

namespace fixdec {
namespace {

using oracle::Metric;

struct Calls {
    int checks = 0;               // end-of-frame check()
    int detections = 0;           // check_detection
    int substeps = 0;             // check_substep
    int bad_detection_input = 0;  // substep < 0, no contacts, or wrong triangles
    int bad_substep_input = 0;
    std::map<int, int> substeps_per_frame;
};

// Counts one extra contact per judged detection and one crossing per substep, each with a record.
class FakeJudge final : public oracle::Oracle {
public:
    FakeJudge(Calls& calls, bool detections, bool substeps, int records_per_substep = 1)
        : m_calls(calls), m_detections(detections), m_substeps(substeps), m_records(records_per_substep)
    {}
    std::string_view name() const override { return "fake"; }
    std::vector<Metric> measures() const override
    {
        return {Metric::missed_contacts, Metric::extra_contacts, Metric::crossings};
    }
    void check(const oracle::FrameInput& in, oracle::FrameVerdict& v) override
    {
        ++m_calls.checks;
        if (in.substep != -1) ++m_calls.bad_detection_input;
        if (in.engine_contacts) ++v.detections_judged;  // as the contacts oracle counts a compared detection
    }
    bool judges_detections() const override { return m_detections; }
    void check_detection(const oracle::FrameInput& in, oracle::FrameVerdict& v) override
    {
        ++m_calls.detections;
        ++v.detections_judged;
        if (in.substep < 0 || !in.engine_contacts || !in.x || !in.triangles || in.thickness <= 0.0)
            ++m_calls.bad_detection_input;
        ++v.extra_contacts;
        oracle::Discrepancy d;
        d.frame = in.frame;
        d.substep = in.substep;
        d.kind = oracle::DiscrepancyKind::extra_contact;
        d.oracle = "fake";
        v.discrepancies.push_back(d);
    }
    bool judges_substeps() const override { return m_substeps; }
    void check_substep(const oracle::SubstepInput& in, oracle::FrameVerdict& v) override
    {
        ++m_calls.substeps;
        ++m_calls.substeps_per_frame[in.frame];
        if (!in.x_start || !in.x_end || !in.triangles || in.x_start == in.x_end) ++m_calls.bad_substep_input;
        for (int k = 0; k < m_records; ++k) {
            ++v.crossings;
            oracle::Discrepancy d;
            d.frame = in.frame;
            d.substep = in.substep;
            d.kind = oracle::DiscrepancyKind::crossing;
            d.oracle = "fake";
            d.time_of_impact = 0.25;
            v.discrepancies.push_back(d);
        }
    }

private:
    Calls& m_calls;
    bool m_detections, m_substeps;
    int m_records;
};

// What the engine reports, counted on an engine of its own.
struct EventCount final : StepObserver {
    int detections_in_substeps = 0, end_of_frame = 0, substeps = 0;
    void on_detection(const DetectionEvent& e) override { ++(e.end_of_frame ? end_of_frame : detections_in_substeps); }
    void on_substep(const SubstepEvent&) override { ++substeps; }
};

Scene small_scene()
{
    Scene s = load_scene((test::source_dir() / "cases" / "crumple-squeeze.toml").string());
    s.cloth.nx = 12;
    s.cloth.ny = 12;
    s.cloth.thickness = 0.5 * std::min(s.cloth.width / (s.cloth.nx - 1), s.cloth.height / (s.cloth.ny - 1));
    for (auto& p : s.pins) {
        p.i = std::min(p.i, s.cloth.nx - 1);
        p.j = std::min(p.j, s.cloth.ny - 1);
    }
    s.time.frames = 4;
    s.oracles = {"fake"};
    return s;
}

EventCount count_events(const Scene& s)
{
    Engine e(s);
    EventCount c;
    e.set_observer(&c);
    for (int f = 0; f < s.time.frames; ++f) e.step_frame();
    return c;
}

struct JudgedOutputs {
    app::RunTotals totals;
    nlohmann::json summary;
    std::vector<nlohmann::json> records;
    app::report::FramesTable frames;
};

JudgedOutputs run(const Scene& s, Calls& calls, bool judge_detections, int records_per_substep = 1,
                  std::uint64_t max_records = app::kDefaultMaxRecords)
{
    test::TempDir dir;
    app::RunOptions opt;
    opt.out_dir = dir.path;
    opt.judge_detections = judge_detections;
    opt.max_records = max_records;
    opt.make_oracle = [&calls, records_per_substep](const std::string&, const oracle::OracleOptions&) {
        return std::make_unique<FakeJudge>(calls, true, true, records_per_substep);
    };
    JudgedOutputs r;
    r.totals = app::run_scene(s, opt);
    r.summary = nlohmann::json::parse(test::read_text(dir.path / "summary.json"));
    std::istringstream lines(test::read_text(dir.path / "discrepancies.jsonl"));
    std::string line;
    while (std::getline(lines, line)) r.records.push_back(nlohmann::json::parse(line));
    r.frames = app::report::read_frames_csv((dir.path / "frames.csv").string());
    return r;
}

TEST(JudgedRun, EverySubstepAndEverySubstepDetectionIsJudged)
{
    const Scene s = small_scene();
    ASSERT_NE(s.find_effect(EffectType::self_collision), nullptr);
    const EventCount expected = count_events(s);
    ASSERT_EQ(expected.substeps, s.time.frames * s.time.substeps);
    ASSERT_GT(expected.detections_in_substeps, 0);
    ASSERT_EQ(expected.end_of_frame, s.time.frames);

    Calls calls;
    const JudgedOutputs r = run(s, calls, true);
    EXPECT_EQ(calls.substeps, expected.substeps);
    EXPECT_EQ(calls.detections, expected.detections_in_substeps);  // the end-of-frame one is not among them
    EXPECT_EQ(calls.checks, s.time.frames);
    EXPECT_EQ(calls.bad_detection_input, 0);
    EXPECT_EQ(calls.bad_substep_input, 0);
    for (int f = 1; f <= s.time.frames; ++f) EXPECT_EQ(calls.substeps_per_frame[f], s.time.substeps) << f;

    // The counts reach the totals, summary.json and frames.csv.
    EXPECT_EQ(r.totals.sum.crossings, static_cast<std::uint64_t>(expected.substeps));
    EXPECT_EQ(r.totals.sum.extra_contacts, static_cast<std::uint64_t>(expected.detections_in_substeps));
    // Judged: every substep detection plus the end-of-frame one.
    EXPECT_EQ(r.totals.sum.detections_judged,
              static_cast<std::uint64_t>(expected.detections_in_substeps + expected.end_of_frame));
    EXPECT_EQ(r.summary["crossings"], expected.substeps);
    EXPECT_EQ(r.summary["extra_contacts"], expected.detections_in_substeps);
    EXPECT_EQ(r.summary["detections_judged"], expected.detections_in_substeps + expected.end_of_frame);
    EXPECT_EQ(r.summary["judge_detections"], true);
    EXPECT_DOUBLE_EQ(r.frames.mean("crossings") * r.frames.rows, expected.substeps);
    EXPECT_DOUBLE_EQ(r.frames.mean("extra_contacts") * r.frames.rows, expected.detections_in_substeps);
    // Not measured by the fake: null and empty, never 0.
    EXPECT_TRUE(r.summary["penetrations"].is_null());
    EXPECT_TRUE(r.summary["proximity_pairs"].is_null());
    EXPECT_FALSE(r.frames.mean_if_measured("penetrations").has_value());
    EXPECT_FALSE(r.frames.mean_if_measured("oracle_disagreements").has_value());

    // A crossing found in a substep is a violation: the first one stops nothing here but is named.
    EXPECT_EQ(r.totals.first_violation_frame, 1);
    EXPECT_EQ(r.totals.first_violation_kind, oracle::DiscrepancyKind::crossing);

    // Every record carries its substep; crossings their time of impact.
    int crossing_records = 0, extra_records = 0;
    for (const auto& rec : r.records) {
        ASSERT_TRUE(rec.contains("substep")) << rec.dump();
        EXPECT_GE(rec["substep"].get<int>(), 0) << rec.dump();
        EXPECT_LT(rec["substep"].get<int>(), s.time.substeps) << rec.dump();
        if (rec["kind"] == "crossing") {
            ++crossing_records;
            EXPECT_EQ(rec["time_of_impact"], "0.25") << rec.dump();
        } else {
            ++extra_records;
            EXPECT_EQ(rec["kind"], "extra_contact");
            EXPECT_FALSE(rec.contains("time_of_impact")) << rec.dump();
        }
    }
    EXPECT_EQ(crossing_records, expected.substeps);
    EXPECT_EQ(extra_records, expected.detections_in_substeps);
    const auto& kinds = r.summary["discrepancies"];
    EXPECT_EQ(kinds["crossing"]["count"], expected.substeps);
    EXPECT_EQ(kinds["crossing"]["first_frame"], 1);
    EXPECT_EQ(kinds["crossing"]["frames"], s.time.frames);
}

TEST(JudgedRun, WithoutTheOptionOnlyTheEndOfFrameDetectionIsJudged)
{
    const Scene s = small_scene();
    const EventCount expected = count_events(s);
    Calls calls;
    const JudgedOutputs r = run(s, calls, false);
    EXPECT_EQ(calls.detections, 0);
    EXPECT_EQ(calls.substeps, expected.substeps);  // substep judges run either way
    EXPECT_EQ(calls.checks, s.time.frames);
    EXPECT_EQ(r.totals.sum.extra_contacts, 0u);
    EXPECT_EQ(r.totals.sum.detections_judged, static_cast<std::uint64_t>(s.time.frames));
    EXPECT_EQ(r.summary["judge_detections"], false);

    // The scene key turns it on as the option does.
    Scene keyed = s;
    keyed.judge_detections = true;
    Calls keyed_calls;
    test::TempDir dir;
    app::RunOptions opt;
    opt.out_dir = dir.path;
    opt.make_oracle = [&keyed_calls](const std::string&, const oracle::OracleOptions&) {
        return std::make_unique<FakeJudge>(keyed_calls, true, true);
    };
    app::run_scene(keyed, opt);
    EXPECT_EQ(keyed_calls.detections, expected.detections_in_substeps);
}

TEST(JudgedRun, RecordsAreBoundedPerKindWithASummaryRecord)
{
    const Scene s = small_scene();
    const EventCount expected = count_events(s);
    constexpr int kPerSubstep = 3;
    constexpr std::uint64_t kMax = 5;
    Calls calls;
    const JudgedOutputs r = run(s, calls, false, kPerSubstep, kMax);
    const std::uint64_t crossings = static_cast<std::uint64_t>(expected.substeps) * kPerSubstep;
    ASSERT_GT(crossings, kMax);
    EXPECT_EQ(r.totals.sum.crossings, crossings);  // counted in full
    std::uint64_t written = 0;
    int summaries = 0;
    for (const auto& rec : r.records) {
        if (rec.contains("omitted")) {
            ++summaries;
            EXPECT_EQ(rec["kind"], "crossing");
            EXPECT_EQ(rec["omitted"], crossings - kMax);
            EXPECT_EQ(rec["last_frame"], s.time.frames);
            EXPECT_GE(rec["first_frame"].get<int>(), 1);
        } else if (rec["kind"] == "crossing") {
            ++written;
        }
    }
    EXPECT_EQ(written, kMax);
    EXPECT_EQ(summaries, 1);
    EXPECT_EQ(r.summary["discrepancies_omitted"]["crossing"], crossings - kMax);
    EXPECT_EQ(r.summary["discrepancies_omitted"]["penetration"], 0);
    EXPECT_EQ(r.summary["discrepancies"]["crossing"]["count"], crossings);
}

TEST(JudgedRun, NoOracleMeansNothingMeasured)
{
    Scene s = small_scene();
    s.oracles.clear();
    test::TempDir dir;
    app::RunOptions opt;
    opt.out_dir = dir.path;
    app::run_scene(s, opt);
    const auto summary = nlohmann::json::parse(test::read_text(dir.path / "summary.json"));
    for (const char* key : {"penetrations", "missed_contacts", "extra_contacts", "duplicate_contacts", "crossings",
                            "proximity_pairs", "oracle_disagreements", "contacts_truth", "detections_judged"})
        EXPECT_TRUE(summary[key].is_null()) << key;
    const auto frames = app::report::read_frames_csv((dir.path / "frames.csv").string());
    EXPECT_FALSE(frames.mean_if_measured("penetrations").has_value());
    EXPECT_THROW(frames.mean("penetrations"), InputError);
}

}  // namespace
}  // namespace fixdec
