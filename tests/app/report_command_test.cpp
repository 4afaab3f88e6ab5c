// `fixdec report --quick` end to end through the built binary: exit code, every table with its
// rows, every plot a well-formed SVG with data points for each legend series, and sweep.json
// agreeing with the README's sweep table.
#include "app/report/response_rungs.hpp"
#include "app/report/xml_check.hpp"
#include "core/broadphase/broadphase.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace fixdec {
namespace {

std::string bin() { return test::fixdec_binary().string(); }

// The rows of the table a `<!-- table:ID rows=N -->` marker introduces: the lines starting with
// '|' after the header and alignment lines, split into cells. Fails the test when the marker is
// missing or its row count does not match the table.
std::vector<std::vector<std::string>> table_rows(const std::string& md, const std::string& id)
{
    const std::regex marker("<!-- table:" + id + " rows=([0-9]+) -->\n");
    std::smatch m;
    if (!std::regex_search(md, m, marker)) {
        ADD_FAILURE() << "no table " << id;
        return {};
    }
    const std::size_t declared = std::stoul(m[1].str());
    std::istringstream in(md.substr(static_cast<std::size_t>(m.position(0) + m.length(0))));
    std::string line;
    std::vector<std::vector<std::string>> rows;
    int n = 0;
    while (std::getline(in, line) && line.rfind("|", 0) == 0) {
        if (n++ < 2) continue;  // header and alignment
        std::vector<std::string> cells;
        std::string cell;
        for (std::size_t i = 1; i < line.size(); ++i) {
            if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
                cell += '|';
                ++i;
            } else if (line[i] == '|') {
                cells.push_back(cell.size() >= 2 ? cell.substr(1, cell.size() - 2) : cell);
                cell.clear();
            } else {
                cell += line[i];
            }
        }
        rows.push_back(cells);
    }
    EXPECT_EQ(rows.size(), declared) << "table " << id;
    return rows;
}

void check_outputs(const std::filesystem::path& out, const std::string& output)
{
    for (const char* f : {"README.md", "sweep.json", "frontier_12x12.svg", "stage_shares.svg",
                          "motion_crumple-squeeze.svg", "energy_crumple-squeeze.svg"})
        EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
    EXPECT_FALSE(std::filesystem::exists(out / "runs"));  // scratch runs are removed
    EXPECT_NE(output.find("configurations"), std::string::npos) << output;
}

void check_seed_tables(const std::filesystem::path& out)
{
    const std::string md = test::read_text(out / "README.md");
    // Row names as printed in the seed's Tables I and II.
    const std::vector<std::string> t1 = {"PCM (one hanging cloth)",   "IM (one hanging cloth)",
                                         "PCM (two hanging cloth)",   "IM (two hanging cloth)",
                                         "PCM (three hanging cloth)", "IM (three hanging cloth)"};
    const auto rows1 = table_rows(md, "table-1");
    ASSERT_EQ(rows1.size(), 6u);
    for (std::size_t i = 0; i < t1.size(); ++i) {
        EXPECT_EQ(rows1[i][0], t1[i]);
        EXPECT_NE(rows1[i][3], "not measured") << t1[i];
    }
    const auto rows2 = table_rows(md, "table-2");
    ASSERT_EQ(rows2.size(), 9u);
    std::set<std::string> labels;
    for (const auto& r : rows2) labels.insert(r[0]);
    for (const char* l : {"FixDeC with PCM (one hanging cloth)", "FixDeC with IM (one hanging cloth)",
                          "FixDeC with PCM (two hanging cloth)", "FixDeC with IM (two hanging cloth)",
                          "FixDeC with PCM (three hanging cloth)", "FixDeC with IM (three hanging cloth)"})
        EXPECT_TRUE(labels.count(l)) << l;
    for (const auto& r : rows2)
        for (const auto& cell : r) EXPECT_NE(cell, "not measured") << r[0];
}

void check_verdicts_and_machine(const std::filesystem::path& out)
{
    const std::string md = test::read_text(out / "README.md");
    const auto claims = table_rows(md, "claims");
    EXPECT_GE(claims.size(), 5u);
    bool touched = false;  // some FixDeC run had an engine contact
    const auto sweep = nlohmann::json::parse(test::read_text(out / "sweep.json"));
    for (const auto& c : sweep["configurations"])
        if (c["backend"].get<std::string>().rfind("fixdec", 0) == 0 && c["counts"]["pairs_contact"].get<int>() > 0)
            touched = true;
    const std::set<std::string> verdicts = {"**agrees**",    "**partly**",     "**not confirmed**",
                                            "**disagrees**", "**not tested**", "**not measured**"};
    for (const auto& r : claims) {
        ASSERT_EQ(r.size(), 4u);
        EXPECT_TRUE(verdicts.count(r[3])) << r[3];
        EXPECT_FALSE(r[2].empty()) << r[0];
        // A claim about contacts is tested only by runs in which the cloth touched itself.
        if (r[0].find("loses no contact") != std::string::npos) {
            EXPECT_EQ(r[3] == "**not tested**", !touched) << r[2];
        }
    }
    const auto machine = table_rows(md, "machine");
    std::map<std::string, std::string> items;
    for (const auto& r : machine) items[r[0]] = r[1];
    EXPECT_EQ(items["fixdec version (FIXDEC_VERSION)"], FIXDEC_VERSION);
    EXPECT_FALSE(items["CPU model (/proc/cpuinfo)"].empty());
    EXPECT_GE(std::stoi(items["processors (nproc)"]), 1);
    EXPECT_NE(items["command"].find("report --quick"), std::string::npos);
    EXPECT_NE(md.find("Where our figures disagree with the paper"), std::string::npos);
}

void check_ladder_tables(const std::filesystem::path& out)
{
    const std::string md = test::read_text(out / "README.md");
    // The quick ladder: seven cases x four rungs, and one smaller grid of crumple-squeeze.
    EXPECT_EQ(table_rows(md, "case-frames").size(), 7u);
    EXPECT_EQ(table_rows(md, "rung-costs").size(), 28u);
    EXPECT_EQ(table_rows(md, "motion").size(), 21u);  // every rung beside IM
    const auto ratios = table_rows(md, "rung-ratios");
    ASSERT_EQ(ratios.size(), 8u);
    for (const auto& r : ratios)
        for (std::size_t k = 3; k < r.size(); ++k) EXPECT_NE(r[k], "not measured") << r[0];
    EXPECT_EQ(table_rows(md, "substeps").size(), 2u);  // hanging-1 at 2 and 4 substeps
}

void check_sweep_table(const std::filesystem::path& out)
{
    const auto j = nlohmann::json::parse(test::read_text(out / "sweep.json"));
    const auto& configs = j["configurations"];
    ASSERT_GT(configs.size(), 0u);
    const auto rows = table_rows(test::read_text(out / "README.md"), "sweep");
    ASSERT_EQ(rows.size(), configs.size());
    std::set<std::string> ids;
    for (const auto& r : rows) ids.insert(r[0]);
    std::set<std::string> rungs, backends, seed_pairs;
    const auto& names = broadphase_names();
    for (const auto& c : configs) {
        const std::string id = c["id"];
        EXPECT_TRUE(ids.count("`" + id + "`")) << id;
        EXPECT_EQ(c["repeats"].size(), c["repeats_planned"].get<std::size_t>()) << id;
        EXPECT_EQ(c["frames_run"], c["frames"]) << id;
        EXPECT_GT(c["ms_per_frame"]["frame"]["median"].get<double>(), 0.0) << id;
        const int grid = c["grid"];
        EXPECT_GE(grid, 8) << id;
        EXPECT_LE(grid, 16) << id;
        EXPECT_EQ(c["particles"], grid * grid);
        EXPECT_TRUE(std::find(names.begin(), names.end(), c["backend"].get<std::string>()) != names.end()) << id;
        rungs.insert(c["response"].get<std::string>());
        if (c["group"] == "seed")
            seed_pairs.insert(c["case"].get<std::string>() + "/" + c["response"].get<std::string>());
        for (const auto& [oracle, spread] : c["ms_per_frame"]["oracles"].items())
            EXPECT_GT(spread["median"].get<double>(), 0.0);
    }
    EXPECT_EQ(rungs, (std::set<std::string>{"pcm", "im", "proximity", "ccd"}));
    EXPECT_EQ(seed_pairs.size(), 3u * 2u);  // the seed's three scenes x PCM and IM
}

void check_plots(const std::filesystem::path& out)
{
    const std::string md = test::read_text(out / "README.md");
    const std::regex image("!\\[[^\\]]*\\]\\(([^)]+\\.svg)\\)");
    std::set<std::string> files;
    for (auto it = std::sregex_iterator(md.begin(), md.end(), image); it != std::sregex_iterator(); ++it)
        files.insert((*it)[1].str());
    for (const char* f :
         {"frontier_8x8.svg", "frontier_12x12.svg", "stage_shares.svg", "motion_hanging-1.svg", "energy_hanging-1.svg",
          "motion_drop-on-sphere.svg", "pair_reduction_crumple-squeeze.svg", "time_vs_size_crumple-squeeze.svg"})
        EXPECT_TRUE(files.count(f)) << f;
    for (const auto& f : files) {
        EXPECT_EQ(f.find('/'), std::string::npos) << "links must be relative to the report: " << f;
        ASSERT_TRUE(std::filesystem::exists(out / f)) << f;
        const std::string svg = test::read_text(out / f);
        const auto doc = test::check_xml(svg);
        ASSERT_TRUE(doc.ok()) << f << ": " << doc.error;
        ASSERT_FALSE(doc.elements.empty());
        EXPECT_EQ(doc.elements.front().name, "svg");
        std::map<std::string, int> data;
        std::set<std::string> legend;
        int ticks = 0;
        for (const auto& e : doc.elements) {
            if (e.has_class("data")) {
                EXPECT_TRUE(e.name == "circle" || e.name == "path") << f;
                ++data[e.attribute("data-series")];
            }
            if (e.has_class("legend-item")) legend.insert(e.attribute("data-series"));
            if (e.has_class("tick-label")) ++ticks;
        }
        EXPECT_FALSE(legend.empty()) << f;
        for (const auto& s : legend) EXPECT_GE(data[s], 1) << f << ": series " << s << " has no data point";
        EXPECT_GE(ticks, 4) << f;
        EXPECT_EQ(svg.find("nan"), std::string::npos) << f;
    }
}

// One run of the quick sweep (a few seconds), checked from every side: ctest runs each TEST in its
// own process, so one TEST keeps the sweep from running once per check.
TEST(ReportCommand, QuickSweepWritesEveryTablePlotAndMeasurement)
{
    test::TempDir dir;
    const auto out = dir.path / "r";
    const auto r = test::run_process(bin() + " report --quick --out " + out.string() + " --cases " +
                                     (test::source_dir() / "cases").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    {
        SCOPED_TRACE("outputs");
        check_outputs(out, r.output);
    }
    {
        SCOPED_TRACE("seed tables");
        check_seed_tables(out);
    }
    {
        SCOPED_TRACE("verdicts and machine");
        check_verdicts_and_machine(out);
    }
    {
        SCOPED_TRACE("ladder tables");
        check_ladder_tables(out);
    }
    {
        SCOPED_TRACE("sweep table");
        check_sweep_table(out);
    }
    {
        SCOPED_TRACE("plots");
        check_plots(out);
    }
    {
        SCOPED_TRACE("re-rendered from sweep.json");
        const auto again = dir.path / "again";
        const auto rr =
            test::run_process(bin() + " report --from " + (out / "sweep.json").string() + " --out " + again.string());
        ASSERT_EQ(rr.exit_code, 0) << rr.output;
        const auto j1 = nlohmann::json::parse(test::read_text(out / "sweep.json"));
        const auto j2 = nlohmann::json::parse(test::read_text(again / "sweep.json"));
        EXPECT_EQ(j1, j2);  // every measurement survives the round trip
        // The README, byte for byte: what the committed reports/ promises for its README.md.
        EXPECT_EQ(test::read_text(out / "README.md"), test::read_text(again / "README.md"));
        for (const char* f : {"frontier_12x12.svg", "stage_shares.svg", "motion_crumple-squeeze.svg"})
            EXPECT_EQ(test::read_text(out / f), test::read_text(again / f)) << f;
        check_plots(again);
    }
}

TEST(ReportCommandInput, MissingCasesFolderIsBadInput)
{
    test::TempDir dir;
    const auto r = test::run_process(bin() + " report --quick --out " + (dir.path / "r").string() + " --cases " +
                                     (dir.path / "no-such-folder").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--cases"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path / "r" / "README.md"));
    const auto u = test::run_process(bin() + " report --quick");
    EXPECT_EQ(u.exit_code, 2) << u.output;  // --out is required
    test::write_text(dir.path / "bad.json", "{\"configurations\": []}");
    const auto b = test::run_process(bin() + " report --from " + (dir.path / "bad.json").string() + " --out " +
                                     (dir.path / "b").string());
    EXPECT_EQ(b.exit_code, 2) << b.output;
    EXPECT_NE(b.output.find("bad.json"), std::string::npos) << b.output;
    const auto both = test::run_process(bin() + " report --quick --from x.json --out " + (dir.path / "c").string());
    EXPECT_EQ(both.exit_code, 2) << both.output;
}

}  // namespace
}  // namespace fixdec
