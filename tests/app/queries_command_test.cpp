// `fixdec queries` end to end through the built binary: the Sample-Queries data (EXTERNAL gt),
// constructed files whose gt is deliberately wrong (a false positive must not fail the run, a
// false negative must), --kind, --check (the engine's check, rounded inputs), --separation,
// --json, and bad input.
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

TEST(QueriesCommand, EngineCheckOnSampleQueriesHasNoFalseNegatives)
{
    FIXDEC_REQUIRE_DATA();
    test::TempDir tmp;
    const auto json = tmp.path / "q.json";
    const auto r = run_process(bin() + " queries " + (test::data_dir() / "ccd_sample_queries").string() +
                               " --check all --json " + json.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // Both checks ran, exact first; the engine is judged against gt (every upstream input is a double).
    const auto exact_at = r.output.find("total: queries: 3324, positives: 355 (gt 355), false positives: 0, "
                                        "false negatives: 0,");
    const auto engine_at = r.output.find("total engine: queries: 3324, ");
    ASSERT_NE(exact_at, std::string::npos) << r.output;
    ASSERT_NE(engine_at, std::string::npos) << r.output;
    EXPECT_LT(exact_at, engine_at);
    EXPECT_TRUE(std::regex_search(r.output, std::regex("total engine: queries: 3324, positives: [0-9]+ \\(gt 355\\), "
                                                       "false positives: [0-9]+ \\(within the separation [0-9]+, "
                                                       "farther [0-9]+, undetermined [0-9]+\\), false negatives: 0, "
                                                       "rounded inputs: 0 \\(gt changed 0\\), time per query: ")))
        << r.output;
    const auto j = nlohmann::json::parse(test::read_text(json));
    EXPECT_EQ(j["check"], "all");
    EXPECT_EQ(j["total"], j["exact"]["total"]);
    const auto& e = j["engine"]["total"];
    EXPECT_EQ(j["engine"]["separation"], 0.0);
    EXPECT_EQ(e["queries"], 3324);
    EXPECT_EQ(e["gt_positives"], 355);
    EXPECT_EQ(e["false_negatives"], 0);
    EXPECT_EQ(e["positives"].get<std::size_t>(), 355u + e["false_positives"].get<std::size_t>());
    EXPECT_EQ(e["false_positives"].get<std::size_t>(), e["false_positives_within_separation"].get<std::size_t>() +
                                                           e["false_positives_farther"].get<std::size_t>() +
                                                           e["false_positives_undetermined"].get<std::size_t>());
    EXPECT_EQ(j["engine"]["files"].size(), j["exact"]["files"].size());
}

TEST(QueriesCommand, EngineFalseNegativeFailsTheRun)
{
    test::TempDir tmp;
    std::filesystem::create_directories(tmp.path / "scene" / "vertex-face");
    const auto file = tmp.path / "scene" / "vertex-face" / "a.csv";
    // A miss 2.1 away from the face labelled gt = 1: the engine proves it apart, a false negative
    // (the second query, through the face at (1/3, 1/3), has rounded inputs and is caught).
    test::write_text(file, vertex_face_query(kBeside, 1) + vertex_face_query(kCentre, 1));
    auto r = run_process(bin() + " queries " + tmp.path.string() + " --check engine");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("false negatives: 1, rounded inputs: 1 (gt changed 0)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("false negative: " + file.string() + ":1\n"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("total:"), std::string::npos) << "the exact check did not run";
}

TEST(QueriesCommand, EngineFalsePositivesAreSplitBySeparation)
{
    test::TempDir tmp;
    std::filesystem::create_directories(tmp.path / "scene" / "vertex-face");
    // The vertex comes down over the face's interior from height 1 to 1/100 and stops (gt = 0):
    // its minimum distance is 0.01, so with separation 0.02 (min(0.02, d0 / 2 = 0.5)) the engine
    // answers "close", a false positive within the separation; with 0.005 it proves it apart.
    const std::string g = gt_column(0);
    const std::string face = "0,1,0,1,0,1" + g + "1,1,0,1,0,1" + g + "0,1,1,1,0,1" + g;
    test::write_text(tmp.path / "scene" / "vertex-face" / "a.csv",
                     "1,5,1,5,1,1" + g + face + "1,5,1,5,1,100" + g + face);
    auto r = run_process(bin() + " queries " + tmp.path.string() + " --check engine --separation 0.02");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("total engine: queries: 1, positives: 1 (gt 0), false positives: 1 (within the "
                            "separation 1, farther 0, undetermined 0), false negatives: 0,"),
              std::string::npos)
        << r.output;
    r = run_process(bin() + " queries " + tmp.path.string() + " --check engine --separation 0.005");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("total engine: queries: 1, positives: 0 (gt 0), false positives: 0"), std::string::npos)
        << r.output;
}

TEST(QueriesCommand, RoundingThatChangesTheAnswerIsCountedApart)
{
    test::TempDir tmp;
    std::filesystem::create_directories(tmp.path / "scene" / "vertex-face");
    const auto file = tmp.path / "scene" / "vertex-face" / "a.csv";
    // The vertex crosses the face's plane at (1/10, 9/10): on its hypotenuse x + y = 1, a contact
    // (gt = 1). The nearest doubles of 1/10 and 9/10 are both above them, so the engine's input
    // passes 2.8e-17 outside the face: for it the exact answer is "no contact".
    test::write_text(file, vertex_face_query("1,10,9,10", 1));
    auto r = run_process(bin() + " queries " + tmp.path.string() + " --check all");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    // The exact check runs on the rationals: the contact.
    EXPECT_NE(r.output.find("total: queries: 1, positives: 1 (gt 1), false positives: 0, false negatives: 0,"),
              std::string::npos)
        << r.output;
    // The engine is judged against the answer for its doubles, and the query is listed.
    EXPECT_NE(r.output.find("false negatives: 0, rounded inputs: 1 (gt changed 1)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("gt changed by rounding to doubles: " + file.string() + ":1\n"), std::string::npos)
        << r.output;
}

TEST(QueriesCommand, BadEngineOptionsExit2)
{
    test::TempDir tmp;
    std::filesystem::create_directories(tmp.path / "s" / "edge-edge");
    test::write_text(tmp.path / "s" / "edge-edge" / "b.csv", crossing_edges(1));
    const std::string base = bin() + " queries " + tmp.path.string();
    EXPECT_EQ(run_process(base + " --check engine").exit_code, 0);
    EXPECT_EQ(run_process(base + " --check other").exit_code, 2);
    for (const char* bad : {"-1", "nan", "inf", "abc", "1e-3x", "''"}) {
        const auto r = run_process(base + " --check engine --separation " + bad);
        EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
        EXPECT_NE(r.output.find("--separation: expected a finite number >= 0"), std::string::npos) << bad << "\n"
                                                                                                   << r.output;
        EXPECT_EQ(r.output.find("total"), std::string::npos) << "no report on bad input";
    }
    // A separation with the exact check alone would be ignored: refused.
    const auto r = run_process(base + " --separation 0.1");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--separation: applies to the engine's check"), std::string::npos) << r.output;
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
    for (const char* s : {"vertex-face", "edge-edge", "--kind", "--json", "false negative", "--check", "--separation",
                          "nearest doubles", "gt changed", "within"})
        EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace fixdec
