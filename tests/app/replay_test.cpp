// Replays that replay: the replay line of a real discrepancy, run as printed through `sh -c` from
// another folder, exits as the gate says and reproduces the same discrepancy at that frame,
// writing only into its own folder. The fuzz replay.sh does the same from any folder.
#include "app/replay.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <sstream>

namespace fixdec {
namespace {

using test::run_process;
std::string bin() { return test::fixdec_binary().string(); }
std::string cases() { return (test::source_dir() / "cases").string(); }

std::vector<nlohmann::json> records(const std::filesystem::path& jsonl)
{
    std::vector<nlohmann::json> out;
    std::istringstream in(test::read_text(jsonl));
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) out.push_back(nlohmann::json::parse(line));
    return out;
}

// What a discrepancy is, without the command that reproduces it.
std::vector<nlohmann::json> at_frame(const std::vector<nlohmann::json>& all, int frame)
{
    std::vector<nlohmann::json> out;
    for (auto r : all)
        if (r["frame"] == frame) {
            r.erase("replay");
            out.push_back(r);
        }
    return out;
}

int count_of(const std::string& s, const std::string& word)
{
    int n = 0;
    for (std::size_t at = s.find(word); at != std::string::npos; at = s.find(word, at + 1)) ++n;
    return n;
}

TEST(RunReplay, ReplayLineReproducesTheDiscrepancy)
{
    test::TempDir dir;
    const auto out = dir.path / "run";
    const auto junit = dir.path / "run.xml";
    // The crushed ball penetrates within 20 frames (particle responses cannot keep triangles apart).
    const auto r = run_process(bin() + " run " + cases() +
                               "/hard/crushed-ball.toml --frames 20 --gate --quiet --oracle "
                               "cgal,contacts --out " +
                               out.string() + " --junit " + junit.string());
    ASSERT_EQ(r.exit_code, 1) << r.output;
    const auto all = records(out / "discrepancies.jsonl");
    const nlohmann::json* pen = nullptr;
    for (const auto& rec : all)
        if (rec["kind"] == "penetration") {
            pen = &rec;
            break;
        }
    ASSERT_NE(pen, nullptr) << "the run is expected to penetrate";
    const int frame = (*pen)["frame"].get<int>();
    const std::string line = (*pen)["replay"].get<std::string>();

    // As printed: the binary and the scene by absolute path, each option once, its own folder.
    EXPECT_EQ(line.rfind(std::filesystem::canonical(bin()).string() + " run ", 0), 0u) << line;
    EXPECT_NE(line.find(" " + (std::filesystem::path(cases()) / "hard" / "crushed-ball.toml").string() + " "),
              std::string::npos)
        << line;
    EXPECT_EQ(count_of(line, "--frames"), 1) << line;
    EXPECT_NE(line.find("--frames " + std::to_string(frame) + " "), std::string::npos) << line;
    EXPECT_EQ(count_of(line, "--out"), 1) << line;
    const auto replay_out = out / ("replay-frame-" + std::to_string(frame));
    EXPECT_NE(line.find("--out " + replay_out.string()), std::string::npos) << line;
    EXPECT_EQ(count_of(line, "--gate"), 1) << line;
    EXPECT_EQ(count_of(line, "--oracle cgal,contacts"), 1) << line;
    EXPECT_EQ(line.find("--junit"), std::string::npos) << line;
    EXPECT_EQ(line.find("--baseline"), std::string::npos) << line;
    // Every record of the frame carries the same line.
    for (const auto& rec : all)
        if (rec["frame"] == frame) {
            EXPECT_EQ(rec["replay"], line);
        }
    // The JUnit body carries it too.
    const std::string xml = test::read_text(junit);
    EXPECT_NE(xml.find(line.substr(0, line.find(" --out"))), std::string::npos) << xml;

    const std::string summary_before = test::read_text(out / "summary.json");
    const auto rr = run_process("cd / && sh -c '" + line + "'");
    EXPECT_EQ(rr.exit_code, 1) << "the gate fails at frame " << frame << " as in the run\n" << rr.output;
    ASSERT_TRUE(std::filesystem::exists(replay_out / "discrepancies.jsonl")) << rr.output;
    const auto replayed = records(replay_out / "discrepancies.jsonl");
    const auto expected = at_frame(all, frame);
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(at_frame(replayed, frame), expected) << "same kinds, ids and coordinates at frame " << frame;
    EXPECT_EQ(nlohmann::json::parse(test::read_text(replay_out / "summary.json"))["frames"], frame);
    // The run being investigated is untouched.
    EXPECT_EQ(test::read_text(out / "summary.json"), summary_before);
    EXPECT_EQ(test::read_text(junit), xml);
}

TEST(RunReplay, FixdecVariableNamesTheBinary)
{
    test::TempDir dir;
    const auto out = dir.path / "run";
    const auto r = run_process("FIXDEC=/opt/fixdec/bin/fixdec " + bin() + " run " + cases() +
                               "/hard/crushed-ball.toml --frames 20 --quiet --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto all = records(out / "discrepancies.jsonl");
    ASSERT_FALSE(all.empty());
    EXPECT_EQ(all.front()["replay"].get<std::string>().rfind("/opt/fixdec/bin/fixdec run ", 0), 0u) << all.front();
}

TEST(RunReplay, LineQuotesWordsForTheShell)
{
    app::ReplayCommand c;
    c.binary = "/a b/fixdec";
    c.scene = "/s/it's.toml";
    c.out_dir = "/o";
    c.options = {{"--gate", ""}, {"--oracle", "cgal,contacts"}};
    EXPECT_EQ(app::replay_line(c, 7),
              "'/a b/fixdec' run '/s/it'\\''s.toml' --frames 7 --out /o/replay-frame-7 --gate --oracle cgal,contacts");
}

TEST(FuzzReplay, ReplayScriptRunsFromAnyFolderAndFails)
{
    test::TempDir dir;
    const auto out = dir.path / "f";
    const auto junit = dir.path / "fuzz.xml";
    run_process(bin() + " fuzz --seed 1 --cases 12 --max-shrink-trials 4 --out " + out.string() + " --junit " +
                junit.string());
    const auto j = nlohmann::json::parse(test::read_text(out / "fuzz.json"));
    const std::string xml = test::read_text(junit);
    int replayed = 0;
    for (const auto& f : j["failed_cases"]) {
        if (f["kind"] != "penetration" && f["kind"] != "missed_contact") continue;
        const auto d = out / f["dir"].get<std::string>();
        const auto rec = nlohmann::json::parse(test::read_text(d / "discrepancy.json"));
        const std::string line = rec["replay"].get<std::string>();
        EXPECT_EQ(line.rfind(std::filesystem::canonical(bin()).string() + " run " + (d / "scene.toml").string(), 0), 0u)
            << line;
        EXPECT_EQ(rec["discrepancy"]["replay"], line);
        EXPECT_NE(xml.find(line), std::string::npos) << "the JUnit body carries the replay command";
        // From another folder, with no fixdec on PATH.
        const auto rr = run_process("cd / && PATH=/usr/bin:/bin sh " + (d / "replay.sh").string());
        EXPECT_EQ(rr.exit_code, 1) << d << "\n" << rr.output;
        EXPECT_TRUE(std::filesystem::exists(d / "replay" / "summary.json"));
        // $FIXDEC overrides the binary.
        EXPECT_EQ(run_process("cd / && FIXDEC=/nonexistent/fixdec sh " + (d / "replay.sh").string()).exit_code, 127);
        if (++replayed == 2) break;
    }
    EXPECT_GT(replayed, 0) << "seed 1 is expected to find penetrations in 12 cases";
}

}  // namespace
}  // namespace fixdec
