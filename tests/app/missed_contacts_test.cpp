// The exact contact oracle against every broad phase on every case: zero missed contacts in
// every frame where strain limiting held (bound_violations == 0).
#include "app/report/scene_resize.hpp"
#include "app/run_job.hpp"
#include "core/broadphase/broadphase.hpp"
#include "core/scene/scene.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace fixdec {
namespace {

// Each case runs until it has ground-truth contacts in frames where strain limiting held (the
// test asserts it has, then that none was missed). First contact frame with the default broad
// phase at their own grids: hanging-1 38, crumple-squeeze 83, drop-on-sphere 24,
// accordion-fold 1. At their own grids hanging-2, hanging-3 and crumple-twist have none before
// frames 297, 2,500 and 162, so they run resized (app/report/scene_resize.hpp: pins, thickness
// and fold gap follow the grid) to the smallest grid found with contacts:
//  - hanging-2 26 x 26: first contact 289, 3 by frame 292 (none at 12, 16, 20, 24 in 1,500
//    frames, nor at 25 in 500);
//  - crumple-twist 10 x 10: first contact 135, 7 by frame 150 (none at 8, 9, 11, 14, 16 in 240);
//  - hanging-3 64 x 12: first contact 274, 10 by frame 279. No square grid up to 56 x 56 has a
//    contact in 500 frames (60 x 60 from frame 379, 64 x 64 from 261, 57 s for one run with
//    brute); of the wide grids tried, 32 and 56 x 12 have none in 500, 40 and 48 x 12 from 442.
// Every broad phase returns the same contacts, so every backend runs the same simulation.
struct CaseRun {
    const char* name;
    int nx, ny;  // 0: the case's own grid
    int frames;
};
constexpr CaseRun kCases[] = {{"hanging-1", 0, 0, 45},       {"crumple-squeeze", 0, 0, 90},
                              {"drop-on-sphere", 0, 0, 30},  {"accordion-fold", 0, 0, 10},
                              {"hanging-2", 26, 26, 292},    {"hanging-3", 64, 12, 279},
                              {"crumple-twist", 10, 10, 150}};

class CaseByBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseByBackend, NoMissedContactWhileStrainLimitingHolds)
{
    for (const auto& [name, nx, ny, frames] : kCases) {
        Scene s = load_scene((test::source_dir() / "cases" / (std::string(name) + ".toml")).string());
        if (nx > 0) s = app::report::validated_scene(app::report::resize_scene(s, nx, ny), name);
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
