// The exact contact oracle against every broad phase on every case: zero missed contacts in
// every frame where strain limiting held (bound_violations == 0).
#include "app/run_job.hpp"
#include "core/broadphase/broadphase.hpp"
#include "core/scene/scene.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace fixdec {
namespace {

class CaseByBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseByBackend, NoMissedContactWhileStrainLimitingHolds)
{
    std::uint64_t truth = 0;
    for (const char* name : {"hanging-1", "hanging-2", "hanging-3", "crumple-twist", "crumple-squeeze", "drop-on-sphere",
                             "accordion-fold"}) {
        Scene s = load_scene((test::source_dir() / "cases" / (std::string(name) + ".toml")).string());
        s.cloth.nx = std::min(s.cloth.nx, 20);
        s.cloth.ny = std::min(s.cloth.ny, 20);
        s.cloth.thickness = 0.5 * std::min(s.cloth.width / (s.cloth.nx - 1), s.cloth.height / (s.cloth.ny - 1));
        for (auto& p : s.pins) {
            p.i = std::min(p.i, s.cloth.nx - 1);
            p.j = std::min(p.j, s.cloth.ny - 1);
        }
        for (auto& e : s.effects)
            if (e.type == EffectType::self_collision) e.broadphase.backend = GetParam();
        s.oracles = {"contacts"};
        s.time.frames = 40;
        test::TempDir dir;
        app::RunOptions opt;
        opt.out_dir = dir.path;
        const auto t = app::run_scene(s, opt);
        std::istringstream csv(test::read_text(dir.path / "frames.csv"));
        std::string line, cell;
        std::getline(csv, line);
        std::vector<std::string> header;
        for (std::istringstream h(line); std::getline(h, cell, ',');) header.push_back(cell);
        const auto col = [&](const char* n) {
            return static_cast<std::size_t>(std::find(header.begin(), header.end(), n) - header.begin());
        };
        const std::size_t bv = col("bound_violations"), missed = col("missed_contacts"), ct = col("contacts_truth");
        ASSERT_LT(missed, header.size());
        while (std::getline(csv, line)) {
            std::vector<double> row;
            for (std::istringstream r(line); std::getline(r, cell, ',');) row.push_back(std::strtod(cell.c_str(), nullptr));
            truth += static_cast<std::uint64_t>(row[ct]);
            if (row[bv] == 0) {
                EXPECT_EQ(row[missed], 0) << name << " / " << GetParam() << " frame " << row[0];
            }
        }
        EXPECT_FALSE(t.non_finite);
    }
    EXPECT_GT(truth, 0u) << "the cases must contain contacts";
}

INSTANTIATE_TEST_SUITE_P(Backends, CaseByBackend, ::testing::ValuesIn(broadphase_names()), [](const auto& info) {
    std::string n = info.param;
    for (auto& ch : n)
        if (ch == '-') ch = '_';
    return n;
});

} // namespace
} // namespace fixdec
