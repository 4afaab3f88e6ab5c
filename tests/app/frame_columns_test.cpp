// frames.csv comes from one column table (app/frame_columns.cpp): its header and every row have
// the same cells for scenes with and without self-collision and for each oracle set, every count
// column is there (empty where not measured), and the report's reader fails on a renamed column
// instead of reading zeros.
#include "app/frame_columns.hpp"
#include "app/report/config_runner.hpp"
#include "app/report/frames_csv.hpp"
#include "app/run_job.hpp"
#include "core/scene/scene.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace fixdec {
namespace {

std::vector<std::string> cells(const std::string& line)
{
    std::vector<std::string> out;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

Scene small(const char* name, bool self_collision)
{
    Scene s = load_scene((test::source_dir() / "cases" / (std::string(name) + ".toml")).string());
    s.cloth.nx = s.cloth.ny = 10;
    s.cloth.thickness = 0.5 * std::min(s.cloth.width / 9, s.cloth.height / 9);
    for (auto& p : s.pins) {
        p.i = std::min(p.i, 9);
        p.j = std::min(p.j, 9);
    }
    if (!self_collision)
        std::erase_if(s.effects, [](const EffectSpec& e) { return e.type == EffectType::self_collision; });
    s.time.frames = 3;
    return s;
}

TEST(FrameColumns, HeaderAndRowsHaveTheSameCellsForEverySceneAndOracleSet)
{
    // No oracle, each registered oracle alone, and all of them.
    std::vector<std::vector<std::string>> oracle_sets = {{}};
    for (const auto& name : oracle::oracle_names()) oracle_sets.push_back({name});
    oracle_sets.push_back(oracle::oracle_names());
    for (bool sc : {true, false})
        for (const auto& oracles : oracle_sets) {
            Scene s = small("hanging-2", sc);
            s.oracles = oracles;
            std::string set;
            for (const auto& o : oracles) set += o + ",";
            SCOPED_TRACE((sc ? "self-collision, oracles " : "no self-collision, oracles ") + set);
            test::TempDir dir;
            app::RunOptions opt;
            opt.out_dir = dir.path;
            app::run_scene(s, opt);
            std::istringstream in(test::read_text(dir.path / "frames.csv"));
            std::string header, row;
            std::getline(in, header);
            const auto names = cells(header);
            // The header is the column table.
            Engine engine(s);
            const app::MeasuredSet measured = app::MeasuredSet::of_names(oracles);
            const auto table =
                app::frame_columns(engine, oracles, measured, sc && measured.has(oracle::Metric::missed_contacts));
            ASSERT_EQ(names.size(), table.size());
            for (std::size_t k = 0; k < names.size(); ++k) EXPECT_EQ(names[k], table[k].name);
            int rows = 0;
            while (std::getline(in, row)) {
                ++rows;
                EXPECT_EQ(cells(row).size(), names.size()) << row;
            }
            EXPECT_EQ(rows, s.time.frames);
            // Every count column is there; measured exactly when an enabled oracle measures it.
            const auto t = app::report::read_frames_csv((dir.path / "frames.csv").string());
            for (const app::MetricInfo& m : app::kMetrics)
                EXPECT_EQ(t.mean_if_measured(std::string(m.name)).has_value(), measured.has(m.metric)) << m.name;
            EXPECT_EQ(t.has("pairs_candidate"), sc);
            for (const auto& o : oracles) EXPECT_TRUE(t.mean_if_measured("oracle_" + o + "_ms").has_value()) << o;
        }
}

TEST(FrameColumns, CentreOfMassAndKineticEnergyAreTheEnginesEveryFrame)
{
    Scene s = small("drop-on-sphere", true);  // falling: the centre of mass moves every frame
    s.oracles = {};
    test::TempDir dir;
    app::RunOptions opt;
    opt.out_dir = dir.path;
    app::run_scene(s, opt);
    const auto t = app::report::read_frames_csv((dir.path / "frames.csv").string());
    const auto x = t.column("com_x"), y = t.column("com_y"), z = t.column("com_z"), ke = t.column("kinetic_energy");
    ASSERT_EQ(x.size(), static_cast<std::size_t>(s.time.frames));
    Engine engine(s);
    for (int f = 0; f < s.time.frames; ++f) {
        engine.step_frame();
        const Cloth& c = engine.cloth();
        double m = 0.0, w[3] = {0.0, 0.0, 0.0};
        for (std::uint32_t p = 0; p < c.size(); ++p) {
            m += c.mass[p];
            for (int a = 0; a < 3; ++a) w[a] += c.mass[p] * c.x(a, p);
        }
        const std::optional<double>* cells[3] = {&x[f], &y[f], &z[f]};
        for (int a = 0; a < 3; ++a) {
            ASSERT_TRUE(cells[a]->has_value()) << "frame " << f + 1;
            EXPECT_NEAR(**cells[a], w[a] / m, 1e-8 * (1.0 + std::abs(w[a] / m))) << "frame " << f + 1 << " axis " << a;
        }
        ASSERT_TRUE(ke[f].has_value());
        EXPECT_NEAR(*ke[f], engine.last_frame().kinetic_energy, 1e-8 * (1.0 + engine.last_frame().kinetic_energy));
    }
    EXPECT_LT(*y.back(), *y.front());  // it fell
}

TEST(FrameColumns, ARenamedColumnFailsTheReport)
{
    Scene s = small("hanging-2", true);
    test::TempDir dir;
    app::RunOptions opt;
    opt.out_dir = dir.path;
    app::run_scene(s, opt);
    const std::string text = test::read_text(dir.path / "frames.csv");
    std::vector<std::string> effects;
    const Engine engine(s);
    for (const auto& e : engine.timings()) effects.push_back(e.name);
    // As written, the report's timing reader finds every column it asks for.
    EXPECT_NO_THROW(
        app::report::detail::timing_of(app::report::parse_frames_csv(text, "frames.csv"), s.oracles, effects, 1.0));
    // The self-collision effect renamed: the reader names the file and the column, not 0.
    std::string renamed = text;
    const auto at = renamed.find("self_collision_ms");
    ASSERT_NE(at, std::string::npos);
    renamed.replace(at, 17, "collision_ms");
    const auto t = app::report::parse_frames_csv(renamed, "run/frames.csv");
    try {
        app::report::detail::timing_of(t, s.oracles, effects, 1.0);
        FAIL() << "a missing column was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("run/frames.csv"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'self_collision_ms'"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace fixdec
