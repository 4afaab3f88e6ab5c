// `fixdec --version`, every `--help` showing defaults and valid values, and the README's command
// table naming every option of every command: the table is what users read, so an option the
// table does not name is a defect this test reports.
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

namespace fixdec {
namespace {

using test::run_process;
std::string bin() { return test::fixdec_binary().string(); }

// The long options of a command's --help (its "Options:" lines).
std::set<std::string> options_of(const std::string& help)
{
    std::set<std::string> out;
    std::istringstream in(help);
    const std::regex option_line("^  (?:-[A-Za-z],)?(--[a-z][a-z0-9-]*)");
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, option_line)) out.insert(m[1]);
    }
    return out;
}

// The README's table rows of `fixdec CMD` (the first column and the rest of the row).
std::string readme_rows(const std::string& command)
{
    std::istringstream in(test::read_text(test::source_dir() / "README.md"));
    std::string rows;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("| `fixdec " + command, 0) == 0) rows += line + "\n";
    return rows;
}

class ReadmeOptions : public ::testing::TestWithParam<std::string> {};

TEST_P(ReadmeOptions, EveryOptionOfTheCommandIsInTheReadme)
{
    const auto help = run_process(bin() + " " + GetParam() + " --help");
    ASSERT_EQ(help.exit_code, 0) << help.output;
    const auto options = options_of(help.output);
    ASSERT_GT(options.size(), 1u) << help.output;
    const std::string rows = readme_rows(GetParam());
    ASSERT_FALSE(rows.empty()) << "README.md has no command-table row for fixdec " << GetParam();
    for (const auto& o : options) {
        if (o == "--help") continue;
        EXPECT_TRUE(std::regex_search(rows, std::regex("\\[?" + o + "[\\] `]")))
            << "README.md's row of fixdec " << GetParam() << " does not name " << o;
    }
}

INSTANTIATE_TEST_SUITE_P(Commands, ReadmeOptions, ::testing::Values("run", "certify", "queries", "fuzz", "report"));

TEST(ReadmeOptions, VersionPrintsTheVersion)
{
    const auto r = run_process(bin() + " --version");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output, std::string("fixdec ") + FIXDEC_VERSION + "\n");
    EXPECT_NE(readme_rows("--version").find("fixdec --version"), std::string::npos);
}

// Each option with a default shows it, each option with a closed set of values lists them.
TEST(ReadmeOptions, HelpShowsDefaultsAndValidValues)
{
    const auto line_of = [](const std::string& command, const std::string& option) {
        const auto help = run_process(bin() + " " + command + " --help").output;
        std::istringstream in(help);
        for (std::string line, next; std::getline(in, line);)
            if (line.rfind("  " + option + " ", 0) == 0) return std::getline(in, next) ? line + " " + next : line;
        return std::string();
    };
    const std::vector<std::tuple<std::string, std::string, std::string>> expected{
        {"run", "--time-tolerance", "=0.5"},
        {"run", "--response", ":{none,pcm,im,ccd,proximity}"},
        {"run", "--broadphase", ":{brute,fixdec-seed,fixdec,dbscan,spatial-hash,grid,fcl,kdtree}"},
        {"run", "--frames", "(default: the scene's time.frames)"},
        {"run", "--oracle", "{cgal,contacts,proximity,"},
        {"run", "--max-penetrations", "(default: the scene's, else 0)"},
        {"fuzz", "--seed", "=1"},
        {"fuzz", "--cases", "=100"},
        {"fuzz", "--jobs", "=1"},
        {"fuzz", "--shard", "=0/1"},
        {"fuzz", "--max-shrink-trials", "=24"},
        {"fuzz", "--fail-on", "=penetration,missed_contact,crossing,non_finite,internal_error"},
        {"queries", "--kind", ":{vertex-face,edge-edge,all}=all"},
        {"queries", "--check", ":{exact,engine,all}=exact"},
        {"queries", "--separation", "default 0"},
        {"report", "--cases", "=cases"},
        {"report", "--repeats", "default 3, --quick 2"},
    };
    for (const auto& [command, option, text] : expected)
        EXPECT_NE(line_of(command, option).find(text), std::string::npos)
            << command << " " << option << ": expected '" << text << "' in\n"
            << line_of(command, option);
}

}  // namespace
}  // namespace fixdec
