// `fixdec queries` end to end through the built binary: the Sample-Queries data (EXTERNAL gt),
// constructed files whose gt is deliberately wrong (a false positive must not fail the run, a
// false negative must), --kind, --json, and bad input.
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <string>

namespace fixdec {
namespace {

using test::run_process;

std::string bin() { return test::fixdec_binary().string(); }

// ",GT\n" (built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string).
std::string gt_column(int gt)
{
    std::string g(",");
    g += std::to_string(gt);
    g += '\n';
    return g;
}

// Triangle (0,0,0), (1,0,0), (0,1,0), static; the vertex moves from (x,y,1) to (x,y,-1).
std::string vertex_face_query(const std::string& xy, int gt)
{
    const std::string g = gt_column(gt);
    const std::string face = "0,1,0,1,0,1" + g + "1,1,0,1,0,1" + g + "0,1,1,1,0,1" + g;
    return xy + ",1,1" + g + face + xy + ",-1,1" + g + face;
}
const std::string kCentre = "1,3,1,3";  // (1/3, 1/3): passes through the face
const std::string kBeside = "2,1,2,1";  // (2, 2): misses it

// Edge a on the x axis from -1 to 1, static; edge b crosses it at t = 1/2.
std::string crossing_edges(int gt)
{
    const std::string g = gt_column(gt);
    const std::string a = "-1,1,0,1,0,1" + g + "1,1,0,1,0,1" + g;
    return a + "0,1,-1,1,1,1" + g + "0,1,1,1,1,1" + g + a + "0,1,-1,1,-1,1" + g + "0,1,1,1,-1,1" + g;
}

TEST(QueriesCommand, SampleQueriesHaveNoFalseNegatives)
{
    FIXDEC_REQUIRE_DATA();
    test::TempDir tmp;
    const auto json = tmp.path / "q.json";
    const auto r = run_process(bin() + " queries " + (test::data_dir() / "ccd_sample_queries").string() + " --json " +
                               json.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // Totals quoted in shared/data/README.txt from the upstream README (EXTERNAL): 3324 queries,
    // 355 with gt = 1.
    EXPECT_TRUE(std::regex_search(r.output, std::regex("total: queries: 3324, positives: [0-9]+ \\(gt 355\\), "
                                                       "false positives: [0-9]+, false negatives: 0,")))
        << r.output;
    const auto j = nlohmann::json::parse(test::read_text(json));
    EXPECT_EQ(j["total"]["queries"], 3324);
    EXPECT_EQ(j["total"]["gt_positives"], 355);
    EXPECT_EQ(j["total"]["false_negatives"], 0);
    std::size_t sum = 0;
    for (const auto& f : j["files"]) sum += f["queries"].get<std::size_t>();
    EXPECT_EQ(sum, 3324u);
}

TEST(QueriesCommand, WrongGroundTruthIsCountedBothWays)
{
    test::TempDir tmp;
    std::filesystem::create_directories(tmp.path / "scene" / "vertex-face");
    std::filesystem::create_directories(tmp.path / "scene" / "edge-edge");
    // A collision labelled gt = 0 is a false positive: reported, but the run still passes.
    test::write_text(tmp.path / "scene" / "vertex-face" / "a.csv",
                     vertex_face_query(kCentre, 0) + vertex_face_query(kBeside, 0));
    test::write_text(tmp.path / "scene" / "edge-edge" / "b.csv", crossing_edges(1));
    auto r = run_process(bin() + " queries " + tmp.path.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("total: queries: 3, positives: 2 (gt 1), false positives: 1, false negatives: 0,"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("false positive: " + (tmp.path / "scene" / "vertex-face" / "a.csv").string() + ":1"),
              std::string::npos)
        << r.output;

    // A miss labelled gt = 1 (the second query, from line 9) is a false negative: exit 1.
    test::write_text(tmp.path / "scene" / "vertex-face" / "a.csv",
                     vertex_face_query(kCentre, 1) + vertex_face_query(kBeside, 1));
    r = run_process(bin() + " queries " + tmp.path.string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("false negatives: 1,"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("false negative: " + (tmp.path / "scene" / "vertex-face" / "a.csv").string() + ":9"),
              std::string::npos)
        << r.output;

    // --kind edge-edge leaves the vertex-face file (and its false negative) out.
    const auto json = tmp.path / "out.json";
    r = run_process(bin() + " queries " + tmp.path.string() + " --kind edge-edge --json " + json.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(test::read_text(json));
    ASSERT_EQ(j["files"].size(), 1u);
    EXPECT_EQ(j["files"][0]["kind"], "edge-edge");
    EXPECT_EQ(j["total"]["queries"], 1);
    EXPECT_EQ(j["total"]["positives"], 1);
}

TEST(QueriesCommand, BadInputExits2)
{
    test::TempDir tmp;
    EXPECT_EQ(run_process(bin() + " queries " + (tmp.path / "missing").string()).exit_code, 2);
    // A directory without query files (a CSV outside any vertex-face/edge-edge folder).
    test::write_text(tmp.path / "stray.csv", vertex_face_query(kCentre, 1));
    auto r = run_process(bin() + " queries " + tmp.path.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("no query files"), std::string::npos) << r.output;
    // Malformed: a zero denominator (y_den) on line 3, column 7.
    std::filesystem::create_directories(tmp.path / "s" / "vertex-face");
    std::string text = vertex_face_query(kCentre, 1);
    const auto line3 = text.find('\n', text.find('\n') + 1) + 1;
    text.replace(line3, text.find('\n', line3) - line3, "1,1,0,0,0,1,1");
    const auto bad = tmp.path / "s" / "vertex-face" / "bad.csv";
    test::write_text(bad, text);
    r = run_process(bin() + " queries " + tmp.path.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(bad.string() + ":3:7: zero denominator"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("total:"), std::string::npos) << "no partial report on bad input";
    EXPECT_EQ(run_process(bin() + " queries " + tmp.path.string() + " --kind other").exit_code, 2);
}

TEST(QueriesCommand, HelpDescribesTheCommand)
{
    const auto r = run_process(bin() + " queries --help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* s : {"vertex-face", "edge-edge", "--kind", "--json", "false negative"})
        EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace fixdec
