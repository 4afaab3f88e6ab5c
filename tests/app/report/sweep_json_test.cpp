// The report's counts in JSON: app/run_metrics.hpp's one writer and reader, and sweep.json built
// on them. A count that was not measured is null and reads back as not measured, never as 0; a
// missing or mistyped key is an InputError naming the file.
#include "app/report/sweep_json.hpp"
#include "app/run_metrics.hpp"

#include "core/types.hpp"

#include <gtest/gtest.h>

#include <string>

namespace fixdec::app::report {
namespace {

// Penetrations measured (and 0: a measured zero is not "not measured"), missed contacts and
// crossings measured, every other metric not measured.
RunCounts mixed_counts()
{
    RunCounts c;
    c[oracle::Metric::penetrations] = 0;
    c[oracle::Metric::missed_contacts] = 7;
    c[oracle::Metric::crossings] = 12345678901ull;
    c.bound_violations = 3;
    c.pairs_candidate = 40;
    c.pairs_brute_force = 1000;
    c.pairs_contact = 5;
    c.non_finite = true;
    return c;
}

TEST(SweepCounts, RoundTripKeepsMeasuredAndUnmeasured)
{
    const RunCounts c = mixed_counts();
    const nlohmann::json j = counts_to_json(c);
    EXPECT_TRUE(j.at("penetrations").is_number());
    EXPECT_EQ(j.at("penetrations").get<std::uint64_t>(), 0u);
    EXPECT_EQ(j.at("missed_contacts").get<std::uint64_t>(), 7u);
    EXPECT_TRUE(j.at("extra_contacts").is_null());
    EXPECT_TRUE(j.at("contacts_truth").is_null());
    EXPECT_TRUE(j.at("oracle_disagreements").is_null());
    EXPECT_EQ(j.at("bound_violations").get<std::uint64_t>(), 3u);
    // Through text, as sweep.json is read back.
    const RunCounts back = counts_from_json(nlohmann::json::parse(j.dump()), "x.json");
    EXPECT_EQ(back, c);
    EXPECT_EQ(back[oracle::Metric::penetrations], std::optional<std::uint64_t>(0));
    EXPECT_FALSE(back[oracle::Metric::extra_contacts].has_value());
    EXPECT_EQ(back[oracle::Metric::crossings], std::optional<std::uint64_t>(12345678901ull));
    // Nothing measured at all stays nothing measured.
    const RunCounts none;
    EXPECT_EQ(counts_from_json(counts_to_json(none), "x.json"), none);
    for (const MetricInfo& k : kMetrics) EXPECT_TRUE(counts_to_json(none).at(std::string(k.name)).is_null()) << k.name;
}

TEST(SweepCounts, MissingOrMistypedKeysAreInputErrors)
{
    const nlohmann::json good = counts_to_json(mixed_counts());
    for (const auto& [key, value] : good.items()) {
        nlohmann::json j = good;
        j.erase(key);
        try {
            counts_from_json(j, "runs/sweep.json");
            ADD_FAILURE() << "no error without " << key;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("runs/sweep.json"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
        }
    }
    for (const char* key : {"penetrations", "pairs_contact"}) {
        for (const nlohmann::json& bad : {nlohmann::json(-1), nlohmann::json("7"), nlohmann::json(1.5)}) {
            nlohmann::json j = good;
            j[key] = bad;
            EXPECT_THROW(counts_from_json(j, "s.json"), InputError) << key << " = " << bad.dump();
        }
    }
    nlohmann::json j = good;
    j["non_finite"] = nullptr;
    EXPECT_THROW(counts_from_json(j, "s.json"), InputError);
    EXPECT_THROW(counts_from_json(nlohmann::json::array(), "s.json"), InputError);
}

Measurement measurement_with(const RunCounts& counts)
{
    Measurement m;
    m.config = {"seed", "hanging-1", 16, "fixdec", "im", 2, 2, 10, {}, 2, false};
    m.particles = 256;
    m.frames_run = 10;
    m.counts = counts;
    RepeatTiming r;
    r.frame_ms = 2.0;
    r.oracle_ms = {{"cgal", 1.0}};
    m.repeats = {r, r};
    return m;
}

TEST(SweepJson, CountsSurviveTheRoundTripAndUnmeasuredStaysNull)
{
    ReportContext ctx;
    ctx.command = "fixdec report --quick";
    RunCounts unmeasured_pen = mixed_counts();
    unmeasured_pen[oracle::Metric::penetrations] = std::nullopt;
    const std::vector<Measurement> all = {measurement_with(mixed_counts()), measurement_with(unmeasured_pen)};
    const nlohmann::json j = nlohmann::json::parse(sweep_json(ctx, all).dump());
    const auto& second = j.at("configurations").at(1);
    EXPECT_TRUE(second.at("counts").at("penetrations").is_null());
    EXPECT_TRUE(second.at("per_frame").at("penetrations").is_null());
    EXPECT_DOUBLE_EQ(second.at("per_frame").at("missed_contacts").get<double>(), 0.7);
    EXPECT_DOUBLE_EQ(j.at("configurations").at(0).at("per_frame").at("penetrations").get<double>(), 0.0);

    const StoredSweep s = read_sweep_json(j, "sweep.json");
    ASSERT_EQ(s.measurements.size(), 2u);
    EXPECT_EQ(s.measurements[0].counts, mixed_counts());
    EXPECT_EQ(s.measurements[1].counts, unmeasured_pen);
    EXPECT_FALSE(s.measurements[1].penetrations_per_frame().has_value());
    EXPECT_FALSE(s.measurements[1].errors_per_frame().has_value());
    EXPECT_EQ(s.context.command, ctx.command);
}

TEST(SweepJson, LadderFieldsSurviveTheRoundTrip)
{
    Measurement m = measurement_with(mixed_counts());
    m.config.oracles = {"contacts"};
    m.config.repeats = 3;
    m.config.motion = true;
    m.cloth_extent = 1.2;
    m.counters = {{"impulse_iterations", 1.5}, {"impact_zones", 0.25}};  // not alphabetical: order kept
    m.impact_zone_max_particles = 17;
    m.first_contact_frame = 4;
    m.first_penetration_frame = 0;
    m.first_crossing_frame = -1;
    m.pass_caps = {{"strain_limit_2", 1000, 3, 2}};
    m.motion = {{{0.1, 0.2, 0.30000000000000004}, 0.004}, {{-1e-300, 5.0, 1.0 / 3.0}, 0.0}};
    m.trajectory = "0123456789abcdef";
    m.repeats[0].stage_ms = {{"integrate", 0.1}, {"self_collision.response", 0.7}};
    ReportContext ctx;
    ctx.plan.case_frames = {{"a", 5}, {"b", 6}};
    ctx.plan.costly_rungs = {"ccd"};
    ctx.plan.backend_repeats = 1;
    ctx.configurations = 1;
    const nlohmann::json j = nlohmann::json::parse(sweep_json(ctx, {m}).dump(1));
    const StoredSweep s = read_sweep_json(j, "sweep.json");
    ASSERT_EQ(s.measurements.size(), 1u);
    const Measurement& r = s.measurements[0];
    EXPECT_EQ(r.config, m.config);
    EXPECT_EQ(r.counters, m.counters);
    EXPECT_EQ(r.impact_zone_max_particles, 17u);
    EXPECT_EQ(r.first_contact_frame, 4);
    EXPECT_EQ(r.first_penetration_frame, 0);
    EXPECT_EQ(r.first_crossing_frame, -1);
    EXPECT_EQ(r.pass_caps, m.pass_caps);
    EXPECT_EQ(r.motion, m.motion);  // exactly: the motion table and plots are recomputed from it
    EXPECT_EQ(r.trajectory, m.trajectory);
    EXPECT_EQ(r.repeats[0].stage_ms, m.repeats[0].stage_ms);
    EXPECT_EQ(s.context.plan.case_frames, ctx.plan.case_frames);
    EXPECT_EQ(s.context.plan.costly_rungs, ctx.plan.costly_rungs);
    EXPECT_EQ(s.context.plan.backend_repeats, 1);
    EXPECT_EQ(sweep_json(s.context, s.measurements), sweep_json(ctx, {m}));
    nlohmann::json bad = j;
    bad["configurations"][0]["motion"][0] = {1.0, 2.0};
    EXPECT_THROW(read_sweep_json(bad, "sweep.json"), InputError);
}

TEST(SweepJson, AMissingKeyIsAnInputErrorNamingTheFile)
{
    const nlohmann::json good = sweep_json(ReportContext{}, {measurement_with(mixed_counts())});
    EXPECT_NO_THROW(read_sweep_json(good, "sweep.json"));
    auto expect_error = [](const nlohmann::json& j, const std::string& what) {
        try {
            read_sweep_json(j, "old/sweep.json");
            ADD_FAILURE() << "no error: " << what;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("old/sweep.json"), std::string::npos) << e.what();
        }
    };
    nlohmann::json j = good;
    j["configurations"][0]["counts"].erase("missed_contacts");
    expect_error(j, "counts.missed_contacts");
    j = good;
    j["configurations"][0].erase("counts");
    expect_error(j, "counts");
    j = good;
    j["configurations"][0].erase("frames_run");
    expect_error(j, "frames_run");
    j = good;
    j.erase("machine");
    expect_error(j, "machine");
}

}  // namespace
}  // namespace fixdec::app::report
