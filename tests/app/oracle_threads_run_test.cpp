// `fixdec run --threads 2` against `--threads 1`: the cgal and contacts oracles run on the run's
// threads (OracleOptions::threads from the self_collision effect) and judge the same: every record
// of discrepancies.jsonl (but the replay line, which names the out dir and --threads) and every
// count of frames.csv equal, on a squeeze without response that penetrates itself. And the options
// run_scene builds its oracles with carry the self_collision effect's threads (1 without one).
#include "app/report/frames_csv.hpp"
#include "app/run_job.hpp"
#include "core/scene/scene.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fixdec {
namespace {

std::vector<nlohmann::json> records_without_replay(const std::filesystem::path& file)
{
    std::vector<nlohmann::json> out;
    std::istringstream lines(test::read_text(file));
    for (std::string line; std::getline(lines, line);) {
        nlohmann::json j = nlohmann::json::parse(line);
        j.erase("replay");
        out.push_back(std::move(j));
    }
    return out;
}

TEST(OracleThreadsRun, TwoThreadsJudgeExactlyAsOne)
{
    test::TempDir dir;
    const std::string scene = (test::source_dir() / "cases" / "crumple-squeeze.toml").string();
    for (int threads : {1, 2}) {
        const auto r =
            test::run_process(test::fixdec_binary().string() + " run " + scene +
                              " --frames 110 --response none --oracle cgal,contacts --judge-detections "
                              "--quiet --threads " +
                              std::to_string(threads) + " --out " + (dir.path / std::to_string(threads)).string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const auto one = records_without_replay(dir.path / "1" / "discrepancies.jsonl");
    const auto two = records_without_replay(dir.path / "2" / "discrepancies.jsonl");
    ASSERT_GT(one.size(), 1000u);
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t k = 0; k < one.size(); ++k) ASSERT_EQ(one[k], two[k]) << "record " << k;

    const auto f1 = app::report::read_frames_csv((dir.path / "1" / "frames.csv").string());
    const auto f2 = app::report::read_frames_csv((dir.path / "2" / "frames.csv").string());
    std::uint64_t penetrations = 0;
    for (const char* column : {"penetrations", "contacts_truth", "missed_contacts", "extra_contacts",
                               "duplicate_contacts", "detections_judged"}) {
        const auto a = f1.column(column);
        ASSERT_EQ(a, f2.column(column)) << column;
        if (std::string(column) == "penetrations")
            for (const auto& v : a) penetrations += static_cast<std::uint64_t>(v.value_or(0.0));
    }
    EXPECT_GT(penetrations, 1000u);
}

TEST(OracleThreadsRun, OraclesGetTheSelfCollisionThreads)
{
    Scene s = load_scene((test::source_dir() / "cases" / "crumple-squeeze.toml").string());
    s.cloth.nx = s.cloth.ny = 8;
    s.cloth.thickness = 0.5 * std::min(s.cloth.width / (s.cloth.nx - 1), s.cloth.height / (s.cloth.ny - 1));
    for (auto& p : s.pins) {
        p.i = std::min(p.i, s.cloth.nx - 1);
        p.j = std::min(p.j, s.cloth.ny - 1);
    }
    s.time.frames = 1;
    s.oracles = {"cgal", "contacts"};
    Scene without = s;
    std::erase_if(without.effects, [](const EffectSpec& e) { return e.type == EffectType::self_collision; });
    for (auto& e : s.effects)
        if (e.type == EffectType::self_collision) e.broadphase.threads = 3;
    for (const auto& [scene, expected] : {std::pair{&s, 3}, std::pair{&without, 1}}) {
        test::TempDir dir;
        app::RunOptions opt;
        opt.out_dir = dir.path;
        std::vector<int> seen;
        opt.make_oracle = [&seen](const std::string& name, const oracle::OracleOptions& o) {
            seen.push_back(o.threads);
            return oracle::make_oracle(name, o);
        };
        app::run_scene(*scene, opt);
        EXPECT_EQ(seen, (std::vector<int>{expected, expected}));
    }
}

}  // namespace
}  // namespace fixdec
