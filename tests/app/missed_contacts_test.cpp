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

// Each case at its own grid, run until it has ground-truth contacts (the first contact frame
// with the default broad phase: hanging-1 38, crumple-squeeze 83, drop-on-sphere 24,
// accordion-fold 1). hanging-2, hanging-3 and crumple-twist are not here: at their own size they
// have no contact before frames 297, none in 500 and 162, and none at 20 x 20 in 200 frames even
// with a contact distance of 1.8 spacings; a run that long per backend is not a unit test.
struct CaseFrames {
    const char* name;
    int frames;
};
constexpr CaseFrames kCases[] = {
    {"hanging-1", 45}, {"crumple-squeeze", 90}, {"drop-on-sphere", 30}, {"accordion-fold", 10}};

class CaseByBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseByBackend, NoMissedContactWhileStrainLimitingHolds)
{
    for (const auto& [name, frames] : kCases) {
        Scene s = load_scene((test::source_dir() / "cases" / (std::string(name) + ".toml")).string());
        for (auto& e : s.effects)
            if (e.type == EffectType::self_collision) e.broadphase.backend = parse_broadphase_backend(GetParam());
        s.oracles = {"contacts"};
        s.time.frames = frames;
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
        ASSERT_LT(ct, header.size());
        ASSERT_LT(bv, header.size());
        std::uint64_t truth = 0, judged = 0;
        while (std::getline(csv, line)) {
            std::vector<double> row;
            for (std::istringstream r(line); std::getline(r, cell, ',');)
                row.push_back(std::strtod(cell.c_str(), nullptr));
            if (row[bv] == 0) {
                EXPECT_EQ(row[missed], 0) << name << " / " << GetParam() << " frame " << row[0];
                truth += static_cast<std::uint64_t>(row[ct]);
                ++judged;
            }
        }
        EXPECT_FALSE(t.non_finite);
        // The rule is only tested where it applies: frames without bound violations, with contacts.
        EXPECT_GT(judged, 0u) << name << " / " << GetParam() << ": every frame had bound violations";
        EXPECT_GT(truth, 0u) << name << " / " << GetParam() << ": no ground-truth contact in frames that hold";
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, CaseByBackend, ::testing::ValuesIn(broadphase_names()), [](const auto& info) {
    std::string n = info.param;
    for (auto& ch : n)
        if (ch == '-') ch = '_';
    return n;
});

}  // namespace
}  // namespace fixdec
