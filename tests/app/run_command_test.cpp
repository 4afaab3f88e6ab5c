// `fixdec run` end to end through the built binary: outputs, exit codes, nothing written on a
// failed parse, and a gravity-only scene that spends time in no other effect.
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fixdec {
namespace {

using test::run_process;

std::string bin() { return test::fixdec_binary().string(); }
std::string cases() { return (test::source_dir() / "cases").string(); }

TEST(RunCommand, DefaultCaseWritesSummaryAndFrames)
{
    test::TempDir dir;
    const auto r = run_process(bin() + " run " + cases() + "/hanging-1.toml --frames 20 --out " + dir.path.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto summary = nlohmann::json::parse(test::read_text(dir.path / "summary.json"));
    EXPECT_EQ(summary["frames"], 20);
    EXPECT_EQ(summary["particles"], 33 * 33);
    EXPECT_EQ(summary["triangles"], 2 * 32 * 32);
    EXPECT_EQ(summary["version"], FIXDEC_VERSION);
    EXPECT_TRUE(summary["wall_ms"].get<double>() > 0.0);
    EXPECT_EQ(summary["penetrations"], 0);
    EXPECT_EQ(summary["missed_contacts"], 0);
    std::vector<std::string> names;
    for (const auto& e : summary["effects"]) names.push_back(e["name"]);
    const std::vector<std::string> expected{"pins",    "gravity",      "damping",        "wind",          "springs",
                                            "bending", "strain_limit", "self_collision", "strain_limit_2"};
    EXPECT_EQ(names, expected);

    const std::string csv = test::read_text(dir.path / "frames.csv");
    std::istringstream lines(csv);
    std::string header, row;
    std::getline(lines, header);
    for (const char* col : {"frame", "max_strain", "kinetic_energy", "pairs_brute_force", "pairs_candidate",
                            "pairs_contact", "bound_violations", "penetrations", "missed_contacts"})
        EXPECT_NE(header.find(col), std::string::npos) << col;
    int rows = 0;
    const auto cols = std::count(header.begin(), header.end(), ',');
    while (std::getline(lines, row)) {
        ++rows;
        EXPECT_EQ(std::count(row.begin(), row.end(), ','), cols) << row;
    }
    EXPECT_EQ(rows, 20);
    EXPECT_FALSE(std::filesystem::exists(dir.path / "frames.csv.partial"));
}

TEST(RunCommand, GravityOnlySceneSpendsNoTimeElsewhere)
{
    test::TempDir dir;
    test::write_text(dir.path / "g.toml", "oracles = [\"none\"]\n[cloth]\nnx = 4\nny = 4\n[time]\nframes = 3\n"
                                          "[[effects]]\ntype = \"gravity\"\n");
    const auto r =
        run_process(bin() + " run " + (dir.path / "g.toml").string() + " --out " + (dir.path / "o").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto summary = nlohmann::json::parse(test::read_text(dir.path / "o" / "summary.json"));
    ASSERT_EQ(summary["effects"].size(), 1u);
    EXPECT_EQ(summary["effects"][0]["name"], "gravity");
    EXPECT_FALSE(summary.contains("self_collision"));
    const std::string header = test::read_text(dir.path / "o" / "frames.csv").substr(0, 200);
    EXPECT_EQ(header.find("springs"), std::string::npos);
    EXPECT_EQ(header.find("self_collision"), std::string::npos);
}

// Strain limiting that stops at its pass cap is never silent: frames.csv counts the capped calls
// of each frame (strain_limit_capped) and the console warns once, with the number of such frames
// and the first; a run whose every call proved the limit has zeros and no warning.
TEST(RunCommand, StrainLimitAtItsPassCapWarnsOnceAndIsInFramesCsv)
{
    test::TempDir dir;
    for (const int iterations : {1, 1000}) {
        const std::string name = "cap" + std::to_string(iterations);
        test::write_text(dir.path / (name + ".toml"),
                         "oracles = [\"none\"]\n[cloth]\nnx = 6\nny = 6\n[time]\nframes = 4\nsubsteps = 1\n"
                         "[[pins]]\ncorner = \"top-left\"\n[[effects]]\ntype = \"gravity\"\ng = [0.0, -200.0, 0.0]\n"
                         "[[effects]]\ntype = \"strain_limit\"\niterations = " +
                             std::to_string(iterations) + "\n");
        const auto out = dir.path / name;
        const auto r = run_process(bin() + " run " + (dir.path / (name + ".toml")).string() + " --out " + out.string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
        std::istringstream lines(test::read_text(out / "frames.csv"));
        std::string header, row;
        std::getline(lines, header);
        std::vector<std::string> cols;
        for (std::istringstream h(header); std::getline(h, row, ',');) cols.push_back(row);
        const auto at = std::find(cols.begin(), cols.end(), "strain_limit_capped");
        ASSERT_NE(at, cols.end()) << header;
        const auto column = static_cast<std::size_t>(at - cols.begin());
        int capped_frames = 0, first = 0, frame = 0;
        while (std::getline(lines, row)) {
            ++frame;
            std::vector<std::string> cells;
            for (std::istringstream rs(row); std::getline(rs, header, ',');) cells.push_back(header);
            ASSERT_GT(cells.size(), column) << row;
            if (std::stoi(cells[column]) > 0 && capped_frames++ == 0) first = frame;
        }
        EXPECT_EQ(frame, 4);
        const auto summary = nlohmann::json::parse(test::read_text(out / "summary.json"));
        EXPECT_EQ(summary["strain_capped_frames"], capped_frames);
        const std::string warning = "strain limiting stopped at its pass cap";
        if (iterations == 1) {
            // One pass cannot both correct a cloth pulled by its pin and prove it (the first
            // frame's fall is still within the limit after the tethers).
            EXPECT_GE(capped_frames, 2);
            const std::string want = warning + " in " + std::to_string(capped_frames) +
                                     " of 4 frames (first at frame " + std::to_string(first) + ")";
            EXPECT_NE(r.output.find(want), std::string::npos) << r.output;
            EXPECT_EQ(r.output.find(warning), r.output.rfind(warning)) << "warned more than once: " << r.output;
        } else {
            EXPECT_EQ(capped_frames, 0);
            EXPECT_EQ(r.output.find(warning), std::string::npos) << r.output;
        }
    }
}

struct BadScene {
    const char* name;
    const char* text;
    const char* position;  // expected "LINE:COL"
    const char* key;
};

class RunCommandBadInput : public ::testing::TestWithParam<BadScene> {};

TEST_P(RunCommandBadInput, ExitsTwoWithFileLineColumnAndWritesNothing)
{
    const BadScene& c = GetParam();
    test::TempDir dir;
    const auto scene = dir.path / "bad.toml";
    test::write_text(scene, c.text);
    const auto out = dir.path / "out";
    const auto r = run_process(bin() + " run " + scene.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(scene.string() + ":" + c.position), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.key), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << "output written on a failed parse";
}

INSTANTIATE_TEST_SUITE_P(
    Errors, RunCommandBadInput,
    ::testing::Values(BadScene{"unknown_key", "[cloth]\nnx = 4\ncolour = 3\n", "3:1", "cloth.colour"},
                      BadScene{"wrong_type", "[cloth]\nnx = \"four\"\n", "2:6", "cloth.nx"},
                      BadScene{"out_of_range", "[cloth]\nwidth = -1.0\n", "2:9", "cloth.width"},
                      BadScene{"bad_effect_key", "[[effects]]\ntype = \"gravity\"\nradius = 1.0\n", "3:1", "radius"},
                      BadScene{"negative_gate", "[gate]\nmax_penetrations = -1\n", "2:20", "gate.max_penetrations"},
                      BadScene{"float_gate", "[gate]\nmax_missed_contacts = 2.5\n", "2:23",
                               "gate.max_missed_contacts"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RunCommand, UnreadableFileExitsTwo)
{
    test::TempDir dir;
    const auto missing = dir.path / "missing.toml";
    const auto r = run_process(bin() + " run " + missing.string() + " --out " + (dir.path / "o").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(missing.string()), std::string::npos) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(":[0-9]+:[0-9]+:"))) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path / "o"));
}

TEST(RunCommand, UsageErrorsExitTwo)
{
    EXPECT_EQ(run_process(bin() + " run").exit_code, 2);
    EXPECT_EQ(run_process(bin() + " frobnicate").exit_code, 2);
    EXPECT_EQ(run_process(bin() + " run " + cases() + "/hanging-1.toml --out /tmp/x --broadphase nope").exit_code, 2);
    const auto help = run_process(bin() + " run --help");
    EXPECT_EQ(help.exit_code, 0);
    for (const char* opt : {"--out", "--frames", "--export-meshes", "--broadphase", "--response", "--oracle", "--gate"})
        EXPECT_NE(help.output.find(opt), std::string::npos) << opt;
}

// The scene's [gate] and its command-line overrides, on a case that penetrates (the crushed ball:
// particle responses cannot keep triangles apart). The counts come from an ungated run first, so
// the thresholds sit exactly at and just below what the run produces. The runs use the cgal and
// contacts oracles only, so the gate is on penetrations and missed contacts (crossings have their
// own tests in gate_test.cpp).
class RunCommandGate : public ::testing::Test {
protected:
    static constexpr const char* kFrames = " --frames 20";

    void SetUp() override
    {
        m_scene = test::read_text(std::filesystem::path(cases()) / "hard" / "crushed-ball.toml");
        ASSERT_EQ(m_scene.find("[gate]"), std::string::npos);
        const auto r = run("", "");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const auto summary =
            nlohmann::json::parse(test::read_text(m_dir.path / ("o" + std::to_string(m_runs)) / "summary.json"));
        m_penetrations = summary["penetrations"].get<long long>();
        m_missed = summary["missed_contacts"].get<long long>();
        ASSERT_GT(m_penetrations, 0) << "the crushed ball is expected to penetrate in " << kFrames;
    }

    // The case with `gate` appended (a top-level table may follow the arrays of tables).
    test::ProcessResult run(const std::string& gate, const std::string& flags)
    {
        ++m_runs;
        const auto scene = m_dir.path / ("s" + std::to_string(m_runs) + ".toml");
        test::write_text(scene, m_scene + "\n" + gate);
        return run_process(bin() + " run " + scene.string() + kFrames + " --oracle cgal,contacts --quiet " + flags +
                           " --out " + (m_dir.path / ("o" + std::to_string(m_runs))).string());
    }
    std::string maxima(long long pen, long long missed) const
    {
        return "max_penetrations = " + std::to_string(pen) + "\nmax_missed_contacts = " + std::to_string(missed) + "\n";
    }
    std::string flags(long long pen, long long missed) const
    {
        return "--max-penetrations " + std::to_string(pen) + " --max-missed-contacts " + std::to_string(missed);
    }

    test::TempDir m_dir;
    std::string m_scene;
    int m_runs = 0;
    long long m_penetrations = 0, m_missed = 0;
};

TEST_F(RunCommandGate, SceneGateFailsWithoutGateFlag)
{
    const auto r = run("[gate]\n", "");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    // An empty [gate] gates what its enabled oracles (here cgal, contacts) measure, at 0.
    EXPECT_NE(r.output.find("gate failed: " + std::to_string(m_penetrations) + " penetrations (max 0, default)"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(run("[gate]\nmax_penetrations = 0\n", "").output.find("(max 0, scene [gate])") == std::string::npos,
              false);
    // At the run's counts the gate passes; one penetration fewer allowed and it fails.
    EXPECT_EQ(run("[gate]\n" + maxima(m_penetrations, m_missed), "").exit_code, 0);
    EXPECT_EQ(run("[gate]\n" + maxima(m_penetrations - 1, m_missed), "").exit_code, 1);
    EXPECT_EQ(run("[gate]\nenabled = true\n" + maxima(m_penetrations - 1, m_missed), "").exit_code, 1);
}

TEST_F(RunCommandGate, CommandLineOverridesTheScene)
{
    // Maxima given on the command line replace the scene's, up and down.
    EXPECT_EQ(run("[gate]\n", flags(m_penetrations, m_missed)).exit_code, 0);
    EXPECT_EQ(run("[gate]\n" + maxima(m_penetrations, m_missed), "--max-penetrations 0").exit_code, 1);
    EXPECT_EQ(run("[gate]\n" + maxima(m_penetrations, m_missed), "--gate --max-penetrations 0").exit_code, 1);
    // One maximum from the command line, the other from the scene.
    EXPECT_EQ(run("[gate]\n" + maxima(0, m_missed), "--max-penetrations " + std::to_string(m_penetrations)).exit_code,
              0);
    const auto mixed =
        run("[gate]\n" + maxima(m_penetrations, m_missed), "--max-penetrations " + std::to_string(m_penetrations - 1));
    EXPECT_EQ(mixed.exit_code, 1) << mixed.output;
    EXPECT_NE(mixed.output.find("(max " + std::to_string(m_penetrations - 1) + ", command line)"), std::string::npos)
        << mixed.output;
    // enabled = false: no gate unless --gate turns it on, which then uses the scene's maxima.
    EXPECT_EQ(run("[gate]\nenabled = false\n", "").exit_code, 0);
    EXPECT_EQ(run("[gate]\nenabled = false\n", "--gate").exit_code, 1);
    EXPECT_EQ(run("[gate]\nenabled = false\n" + maxima(m_penetrations, m_missed), "--gate").exit_code, 0);
    EXPECT_EQ(run("[gate]\nenabled = false\n" + maxima(m_penetrations - 1, m_missed), "--gate").exit_code, 1);
    // Without [gate]: only --gate gates, with maxima 0 unless given.
    EXPECT_EQ(run("", "--max-penetrations 0").exit_code, 0);
    EXPECT_EQ(run("", "--gate").exit_code, 1);
    EXPECT_EQ(run("", "--gate " + flags(m_penetrations, m_missed)).exit_code, 0);
}

TEST(RunCommand, HelpStatesGatePrecedence)
{
    const auto help = run_process(bin() + " run --help");
    ASSERT_EQ(help.exit_code, 0);
    for (const char* s : {"[gate]", "overrides the scene's [gate] max_penetrations", "max_missed_contacts"})
        EXPECT_NE(help.output.find(s), std::string::npos) << s << "\n" << help.output;
}

TEST(RunCommand, ExportsMeshesOnlyWhenAsked)
{
    test::TempDir dir;
    auto r = run_process(bin() + " run " + cases() + "/hanging-2.toml --frames 2 --oracle none --out " +
                         (dir.path / "a").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path / "a" / "meshes"));
    r = run_process(bin() + " run " + cases() + "/hanging-2.toml --frames 2 --oracle none --export-meshes --out " +
                    (dir.path / "b").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir.path / "b" / "meshes" / "frame_00002.obj"));
}

}  // namespace
}  // namespace fixdec
