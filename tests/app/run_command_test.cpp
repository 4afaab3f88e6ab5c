// `fixdec run` end to end through the built binary: outputs, exit codes, nothing written on a
// failed parse, and a gravity-only scene that spends time in no other effect.
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>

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
    const auto r = run_process(bin() + " run " + (dir.path / "g.toml").string() + " --out " + (dir.path / "o").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto summary = nlohmann::json::parse(test::read_text(dir.path / "o" / "summary.json"));
    ASSERT_EQ(summary["effects"].size(), 1u);
    EXPECT_EQ(summary["effects"][0]["name"], "gravity");
    EXPECT_FALSE(summary.contains("self_collision"));
    const std::string header = test::read_text(dir.path / "o" / "frames.csv").substr(0, 200);
    EXPECT_EQ(header.find("springs"), std::string::npos);
    EXPECT_EQ(header.find("self_collision"), std::string::npos);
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
                      BadScene{"bad_effect_key", "[[effects]]\ntype = \"gravity\"\nradius = 1.0\n", "3:1",
                               "radius"}),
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

} // namespace
} // namespace fixdec
