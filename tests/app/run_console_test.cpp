// What `fixdec run` says about its discrepancies: per kind, the count, frames affected, first and
// worst frame on the console and in summary.json, checked against the records of
// discrepancies.jsonl (counted here, not taken from the run's own figures); and the per-kind
// bound of --max-records with its summary record.
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <sstream>

namespace fixdec {
namespace {

std::vector<nlohmann::json> records(const std::filesystem::path& p)
{
    std::vector<nlohmann::json> out;
    std::istringstream in(test::read_text(p));
    for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
    return out;
}

std::string run_cmd(const std::filesystem::path& out, const std::string& extra)
{
    return test::fixdec_binary().string() + " run " + (test::source_dir() / "cases" / "drop-on-sphere.toml").string() +
           " --frames 40 --oracle cgal" + extra + " --out " + out.string();
}

TEST(RunConsole, PerKindFiguresMatchTheRecords)
{
    test::TempDir dir;
    const auto r = test::run_process(run_cmd(dir.path / "a", " --max-records 1000000"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::map<int, int> per_frame;
    for (const auto& rec : records(dir.path / "a" / "discrepancies.jsonl")) {
        ASSERT_FALSE(rec.contains("omitted")) << rec.dump();
        if (rec["kind"] == "penetration") ++per_frame[rec["frame"].get<int>()];
    }
    ASSERT_GT(per_frame.size(), 1u) << "drop-on-sphere is expected to penetrate in 40 frames";
    int count = 0, worst = 0, worst_records = 0;
    for (const auto& [frame, n] : per_frame) {
        count += n;
        if (n > worst_records) {
            worst_records = n;
            worst = frame;
        }
    }
    const int first = per_frame.begin()->first;
    const std::string line = "penetration: " + std::to_string(count) + " in " + std::to_string(per_frame.size()) +
                             " frames, first at frame " + std::to_string(first) + ", worst frame " +
                             std::to_string(worst) + " (" + std::to_string(worst_records) + " records)";
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
    EXPECT_NE(r.output.find("ungated: no --gate and no [gate] table"), std::string::npos) << r.output;
    const auto s = nlohmann::json::parse(test::read_text(dir.path / "a" / "summary.json"));
    EXPECT_EQ(s["penetrations"], count);
    EXPECT_EQ(s["discrepancies"]["penetration"]["count"], count);
    EXPECT_EQ(s["discrepancies"]["penetration"]["frames"], per_frame.size());
    EXPECT_EQ(s["discrepancies"]["penetration"]["first_frame"], first);
    EXPECT_EQ(s["discrepancies"]["penetration"]["worst_frame"], worst);
    EXPECT_EQ(s["discrepancies_omitted"]["penetration"], 0);

    // Bounded: 7 records of the kind, then one summary record for the rest.
    const auto b = test::run_process(run_cmd(dir.path / "b", " --max-records 7"));
    ASSERT_EQ(b.exit_code, 0) << b.output;
    int written = 0;
    nlohmann::json summary_record;
    for (const auto& rec : records(dir.path / "b" / "discrepancies.jsonl")) {
        if (rec.contains("omitted"))
            summary_record = rec;
        else if (rec["kind"] == "penetration")
            ++written;
    }
    EXPECT_EQ(written, 7);
    ASSERT_FALSE(summary_record.is_null());
    EXPECT_EQ(summary_record["kind"], "penetration");
    EXPECT_EQ(summary_record["omitted"], count - 7);
    EXPECT_EQ(summary_record["last_frame"], per_frame.rbegin()->first);
    const auto sb = nlohmann::json::parse(test::read_text(dir.path / "b" / "summary.json"));
    EXPECT_EQ(sb["discrepancies_omitted"]["penetration"], count - 7);
    EXPECT_EQ(sb["penetrations"], count);  // the count is whole; only the records are bounded
    EXPECT_NE(b.output.find(std::to_string(count - 7) + " not written (--max-records 7)"), std::string::npos)
        << b.output;

    EXPECT_EQ(test::run_process(run_cmd(dir.path / "c", " --max-records 0")).exit_code, 2);
    EXPECT_FALSE(std::filesystem::exists(dir.path / "c"));
}

}  // namespace
}  // namespace fixdec
