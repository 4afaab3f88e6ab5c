// The gate of `fixdec run` (app/gate.cpp): a gated metric is one whose maximum is given or whose
// oracle is enabled; a gated metric nobody measures, or a gate with nothing gated, is exit 2
// before simulating, naming the oracle needed. Unit tests of each rule, then the binary on the
// ways a gate used to pass unmeasured (issue 14), and `fuzz --fail-on` rejecting unknown kinds.
#include "app/gate.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

namespace fixdec {
namespace {

using app::GatePlan;
using app::GateRequest;
using app::MeasuredSet;
using oracle::Metric;
using test::run_process;

MeasuredSet measured(std::initializer_list<Metric> ms)
{
    MeasuredSet s;
    for (Metric m : ms) s.add(m);
    return s;
}

const MeasuredSet kCgalContacts = measured({Metric::penetrations, Metric::contacts, Metric::missed_contacts,
                                            Metric::extra_contacts, Metric::duplicate_contacts});

std::string error_of(const GateRequest& r, const std::optional<GateSpec>& g, const MeasuredSet& m)
{
    try {
        app::plan_gate(r, g, m);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(GatePlan, OffWithoutFlagOrTableAndSaysWhy)
{
    const GatePlan p = app::plan_gate({}, std::nullopt, kCgalContacts);
    EXPECT_FALSE(p.on);
    EXPECT_EQ(app::describe_gate(p), "ungated: no --gate and no [gate] table");
    GateSpec off;
    off.enabled = false;
    const GatePlan q = app::plan_gate({}, off, kCgalContacts);
    EXPECT_FALSE(q.on);
    EXPECT_NE(app::describe_gate(q).find("enabled = false"), std::string::npos);
    // Off, nothing is checked: a maximum alone does not gate, and an unmeasured one is no error.
    GateRequest r;
    r.max[2] = 0;
    EXPECT_FALSE(app::plan_gate(r, std::nullopt, kCgalContacts).on);
    EXPECT_TRUE(app::gate_failures(q, oracle::FrameVerdict{}).empty());
}

TEST(GatePlan, EnabledOraclesGateTheirMetricsAtZero)
{
    GateRequest r;
    r.gate_flag = true;
    const GatePlan p = app::plan_gate(r, std::nullopt, kCgalContacts);
    ASSERT_TRUE(p.on);
    ASSERT_EQ(p.metrics.size(), 2u);
    EXPECT_EQ(p.metrics[0].metric, Metric::penetrations);
    EXPECT_EQ(p.metrics[0].max, 0);
    EXPECT_EQ(p.metrics[0].source, "default");
    EXPECT_EQ(p.metrics[1].metric, Metric::missed_contacts);
    EXPECT_EQ(app::describe_gate(p), "gated: penetrations <= 0 (default), missed contacts <= 0 (default)");
    oracle::FrameVerdict v;
    EXPECT_TRUE(app::gate_failures(p, v).empty());
    v.missed_contacts = 1;
    ASSERT_EQ(app::gate_failures(p, v).size(), 1u);
    EXPECT_EQ(app::gate_failures(p, v)[0], "1 missed contacts (max 0, default)");
    // Crossings are counted but not gated without their oracle's measure.
    v = {};
    v.crossings = 7;
    EXPECT_TRUE(app::gate_failures(p, v).empty());
}

TEST(GatePlan, CommandLineMaximumOverridesTheTable)
{
    GateSpec g;
    g.max_penetrations = 5;
    GateRequest r;
    r.max[0] = 2;
    const GatePlan p = app::plan_gate(r, g, kCgalContacts);
    ASSERT_TRUE(p.on);
    EXPECT_EQ(p.metrics[0].max, 2);
    EXPECT_EQ(p.metrics[0].source, "command line");
    const GatePlan q = app::plan_gate({}, g, kCgalContacts);
    EXPECT_EQ(q.metrics[0].max, 5);
    EXPECT_EQ(q.metrics[0].source, "scene [gate]");
    oracle::FrameVerdict v;
    v.penetrations = 5;
    EXPECT_TRUE(app::gate_failures(q, v).empty());  // at the maximum: passes
    v.penetrations = 6;
    EXPECT_EQ(app::gate_failures(q, v), std::vector<std::string>{"6 penetrations (max 5, scene [gate])"});
}

TEST(GatePlan, AMaximumForAnUnmeasuredMetricIsAnError)
{
    // [gate] max_penetrations = 0 with oracles = ["contacts"]: penetrations need cgal.
    GateSpec g;
    g.max_penetrations = 0;
    const std::string e = error_of({}, g, measured({Metric::contacts, Metric::missed_contacts}));
    EXPECT_NE(e.find("[gate] max_penetrations"), std::string::npos) << e;
    EXPECT_NE(e.find("cgal"), std::string::npos) << e;
    // --max-crossings with no oracle measuring crossings.
    GateRequest r;
    r.gate_flag = true;
    r.max[2] = 0;
    const std::string c = error_of(r, std::nullopt, kCgalContacts);
    EXPECT_NE(c.find("--max-crossings"), std::string::npos) << c;
    EXPECT_NE(c.find("crossings"), std::string::npos) << c;
}

TEST(GatePlan, AGateWithNothingGatedIsAnError)
{
    GateRequest r;
    r.gate_flag = true;
    for (const MeasuredSet& m :
         {MeasuredSet{}, measured({Metric::oracle_disagreements}), measured({Metric::proximity_pairs})}) {
        const std::string e = error_of(r, std::nullopt, m);
        EXPECT_NE(e.find("--gate"), std::string::npos) << e;
        EXPECT_NE(e.find("cgal"), std::string::npos) << e;
        EXPECT_NE(e.find("contacts"), std::string::npos) << e;
    }
    EXPECT_NE(error_of({}, GateSpec{}, MeasuredSet{}).find("[gate]"), std::string::npos);
}

// The binary: each way to pass unmeasured is exit 2 before simulating (no output folder).
std::string bin() { return test::fixdec_binary().string(); }
std::string case_file(const char* name) { return (test::source_dir() / "cases" / name).string(); }

TEST(GateCommand, UnmeasuredGatesExitTwoBeforeSimulating)
{
    test::TempDir dir;
    struct Case {
        std::string args;
        const char* oracle_named;
    };
    test::write_text(dir.path / "contacts-only.toml", "oracles = [\"contacts\"]\n" +
                                                          test::read_text(case_file("drop-on-sphere.toml")) +
                                                          "\n[gate]\nmax_penetrations = 0\n");
    const std::vector<Case> cases = {
        {case_file("drop-on-sphere.toml") + " --oracle fcl --gate", "cgal"},
        {case_file("drop-on-sphere.toml") + " --oracle none --gate", "cgal"},
        {case_file("drop-on-sphere.toml") + " --oracle proximity --gate", "contacts"},
        {(dir.path / "contacts-only.toml").string(), "cgal"},
        {case_file("drop-on-sphere.toml") + " --oracle cgal,contacts --gate --max-crossings 0", "continuous"},
    };
    int k = 0;
    for (const Case& c : cases) {
        const auto out = dir.path / ("o" + std::to_string(k++));
        const auto r = run_process(bin() + " run " + c.args + " --frames 2 --out " + out.string());
        EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.oracle_named), std::string::npos) << c.args << "\n" << r.output;
        EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
    }
}

TEST(GateCommand, ConsoleSaysWhetherTheRunWasGatedAndWhatWasNotMeasured)
{
    test::TempDir dir;
    const auto ungated = run_process(bin() + " run " + case_file("hanging-2.toml") +
                                     " --frames 2 --oracle cgal --out " + (dir.path / "a").string());
    ASSERT_EQ(ungated.exit_code, 0) << ungated.output;
    EXPECT_NE(ungated.output.find("ungated: no --gate and no [gate] table"), std::string::npos) << ungated.output;
    EXPECT_NE(ungated.output.find("missed contacts not measured"), std::string::npos) << ungated.output;
    EXPECT_NE(ungated.output.find("0 penetrations"), std::string::npos) << ungated.output;
    const auto gated = run_process(bin() + " run " + case_file("hanging-2.toml") + " --frames 2 --gate --out " +
                                   (dir.path / "b").string());
    ASSERT_EQ(gated.exit_code, 0) << gated.output;
    EXPECT_NE(gated.output.find("gated: penetrations <= 0 (default), missed contacts <= 0 (default)"),
              std::string::npos)
        << gated.output;
}

TEST(FuzzFailOn, UnknownKindsExitTwoListingTheValidOnes)
{
    test::TempDir dir;
    for (const char* list : {"bogus", "missed-contact,Penetration", "penetration,", "Penetration"}) {
        const auto out = dir.path / "f";
        const auto r = run_process(bin() + " fuzz --cases 1 --fail-on '" + list + "' --out " + out.string());
        EXPECT_EQ(r.exit_code, 2) << list << "\n" << r.output;
        for (const char* valid : {"penetration", "missed_contact", "crossing", "non_finite", "internal_error"})
            EXPECT_NE(r.output.find(valid), std::string::npos) << list << ": " << valid << "\n" << r.output;
        EXPECT_FALSE(std::filesystem::exists(out / "fuzz.json")) << list;
    }
}

}  // namespace
}  // namespace fixdec
