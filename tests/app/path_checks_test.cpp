// Paths checked first: every path option of every command is checked before any work (exit 2,
// the option, the path and the reason), and a rerun into a folder never mixes two runs.
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>

namespace fixdec {
namespace {

using test::run_process;
std::string bin() { return test::fixdec_binary().string(); }
std::string scene() { return (test::source_dir() / "cases" / "hanging-2.toml").string(); }

void expect_refused(const test::ProcessResult& r, const std::string& option, const std::filesystem::path& path,
                    const std::string& reason)
{
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(option + " " + path.string() + ": " + reason), std::string::npos) << r.output;
}

TEST(PathChecks, RunOutNamingAFileExitsTwo)
{
    test::TempDir dir;
    const auto file = dir.path / "taken";
    test::write_text(file, "mine");
    expect_refused(run_process(bin() + " run " + scene() + " --frames 2 --out " + file.string()), "--out", file,
                   "names a file");
    EXPECT_EQ(test::read_text(file), "mine");
}

TEST(PathChecks, RunJunitInAMissingFolderExitsTwoBeforeTheRun)
{
    test::TempDir dir;
    const auto junit = dir.path / "missing" / "run.xml";
    const auto t0 = std::chrono::steady_clock::now();
    // 500 frames would take far longer than the check: the refusal must come before the run.
    const auto r = run_process(bin() + " run " + scene() + " --frames 500 --out " + (dir.path / "o").string() +
                               " --junit " + junit.string());
    expect_refused(r, "--junit", junit, "the folder " + (dir.path / "missing").string() + " does not exist");
    EXPECT_FALSE(std::filesystem::exists(dir.path / "o")) << "work was done before the check";
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(PathChecks, RunUnreadableBaselineExitsTwo)
{
    test::TempDir dir;
    const auto missing = dir.path / "nope.json";
    expect_refused(run_process(bin() + " run " + scene() + " --frames 2 --out " + (dir.path / "o").string() +
                               " --baseline " + missing.string()),
                   "--baseline", missing, "does not exist");
    EXPECT_FALSE(std::filesystem::exists(dir.path / "o"));
    expect_refused(run_process(bin() + " run " + scene() + " --frames 2 --out " + (dir.path / "o").string() +
                               " --baseline " + dir.path.string()),
                   "--baseline", dir.path, "names a folder");
}

TEST(PathChecks, RerunRemovesTheEarlierRunsOutputs)
{
    test::TempDir dir;
    const auto out = dir.path / "o";
    ASSERT_EQ(run_process(bin() + " run " + scene() + " --frames 3 --export-meshes --oracle none --out " + out.string())
                  .exit_code,
              0);
    ASSERT_TRUE(std::filesystem::exists(out / "meshes" / "frame_00003.obj"));
    std::filesystem::create_directories(out / "replay-frame-2");
    test::write_text(out / "replay-frame-2" / "summary.json", "{}");
    const auto r = run_process(bin() + " run " + scene() + " --frames 2 --oracle none --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out / "meshes")) << "meshes of the earlier run left beside the new outputs";
    EXPECT_FALSE(std::filesystem::exists(out / "replay-frame-2"));
    EXPECT_EQ(nlohmann::json::parse(test::read_text(out / "summary.json"))["frames"], 2);
}

TEST(PathChecks, FolderWithOtherFilesIsRefusedUnlessForced)
{
    test::TempDir dir;
    const auto out = dir.path / "o";
    std::filesystem::create_directories(out / "meshes");
    test::write_text(out / "notes.txt", "keep me");
    test::write_text(out / "frames.csv", "old");
    const auto r = run_process(bin() + " run " + scene() + " --frames 2 --oracle none --out " + out.string());
    expect_refused(r, "--out", out, "holds 1 entry that fixdec did not write (e.g. notes.txt)");
    EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
    EXPECT_EQ(test::read_text(out / "frames.csv"), "old") << "nothing is removed when the folder is refused";
    // A meshes/ folder holding something else is not fixdec's either.
    std::filesystem::remove(out / "notes.txt");
    test::write_text(out / "meshes" / "teapot.obj", "v 0 0 0\n");
    expect_refused(run_process(bin() + " run " + scene() + " --frames 2 --oracle none --out " + out.string()), "--out",
                   out, "holds 1 entry");
    test::write_text(out / "notes.txt", "keep me");
    const auto forced =
        run_process(bin() + " run " + scene() + " --frames 2 --oracle none --force --out " + out.string());
    ASSERT_EQ(forced.exit_code, 0) << forced.output;
    EXPECT_EQ(test::read_text(out / "notes.txt"), "keep me");
    EXPECT_TRUE(std::filesystem::exists(out / "meshes" / "teapot.obj"));
    EXPECT_NE(test::read_text(out / "frames.csv"), "old");
}

TEST(PathChecks, FuzzOutJunitAndMergeAreCheckedFirst)
{
    test::TempDir dir;
    const auto file = dir.path / "taken";
    test::write_text(file, "mine");
    expect_refused(run_process(bin() + " fuzz --cases 1 --out " + file.string()), "--out", file, "names a file");
    const auto junit = dir.path / "missing" / "f.xml";
    expect_refused(
        run_process(bin() + " fuzz --cases 1 --out " + (dir.path / "f").string() + " --junit " + junit.string()),
        "--junit", junit, "the folder");
    EXPECT_FALSE(std::filesystem::exists(dir.path / "f"));
    expect_refused(run_process(bin() + " fuzz --merge " + file.string() + " --out " + (dir.path / "m").string()),
                   "--merge", file, "names a file");
    // A second campaign into the same folder replaces the first one's failures.
    const auto f = dir.path / "f";
    std::filesystem::create_directories(f / "failures" / "case-999");
    test::write_text(f / "fuzz.json", "{}");
    ASSERT_EQ(run_process(bin() + " fuzz --cases 1 --fail-on none --out " + f.string()).exit_code, 0);
    EXPECT_FALSE(std::filesystem::exists(f / "failures" / "case-999"));
}

TEST(PathChecks, CertifyQueriesAndReportCheckTheirPaths)
{
    test::TempDir dir;
    const auto file = dir.path / "taken";
    test::write_text(file, "mine");
    const auto mesh = dir.path / "m.obj";
    test::write_text(mesh, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    expect_refused(run_process(bin() + " certify " + mesh.string() + " --thickness 0.01 --out " + file.string()),
                   "--out", file, "names a file");
    const auto json = dir.path / "missing" / "q.json";
    expect_refused(run_process(bin() + " queries " + dir.path.string() + " --json " + json.string()), "--json", json,
                   "the folder");
    expect_refused(run_process(bin() + " report --out " + file.string() + " --quick"), "--out", file, "names a file");
    const auto sweep = dir.path / "none.json";
    expect_refused(run_process(bin() + " report --out " + (dir.path / "r").string() + " --from " + sweep.string()),
                   "--from", sweep, "does not exist");
    expect_refused(run_process(bin() + " report --out " + (dir.path / "r").string() + " --cases " + file.string()),
                   "--cases", file, "names a file");
}

}  // namespace
}  // namespace fixdec
