// The hard cases of cases/hard/: no NaN or Inf anywhere, bounded kinetic energy, bound
// violations reported where strain limiting cannot hold (and every missed contact explained by
// one), oracle verdicts unchanged under exact translations, and exact answers on constructed
// degenerate contacts.
#include "app/run_job.hpp"
#include "core/engine/engine.hpp"
#include "core/scene/scene.hpp"
#include "oracle/oracle.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <sstream>

namespace fixdec {
namespace {

std::filesystem::path hard(const std::string& name) { return test::source_dir() / "cases" / "hard" / (name + ".toml"); }

struct Csv {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    int col(const std::string& name) const
    {
        for (std::size_t k = 0; k < header.size(); ++k)
            if (header[k] == name) return static_cast<int>(k);
        return -1;
    }
};

Csv read_csv(const std::filesystem::path& p)
{
    Csv c;
    std::istringstream in(test::read_text(p));
    std::string line, cell;
    std::getline(in, line);
    std::istringstream h(line);
    while (std::getline(h, cell, ',')) c.header.push_back(cell);
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::istringstream r(line);
        while (std::getline(r, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
        c.rows.push_back(row);
    }
    return c;
}

class HardCase : public ::testing::TestWithParam<std::string> {};

TEST_P(HardCase, StaysFiniteWithBoundedEnergy)
{
    const Scene s = load_scene(hard(GetParam()).string());
    test::TempDir dir;
    app::RunOptions opt;
    opt.out_dir = dir.path;
    const app::RunTotals t = app::run_scene(s, opt);
    EXPECT_FALSE(t.non_finite);
    EXPECT_EQ(t.frames, s.time.frames);
    const Csv csv = read_csv(dir.path / "frames.csv");
    ASSERT_EQ(csv.rows.size(), static_cast<std::size_t>(s.time.frames));
    for (const auto& row : csv.rows) {
        ASSERT_EQ(row.size(), csv.header.size());
        for (double v : row) ASSERT_TRUE(std::isfinite(v));
    }
    // Energy bound: the kinetic energy of the whole cloth moving at ten times the speed it could
    // reach by falling its own size, or the fastest driver (pins, squeezes) times ten.
    double drive = 0.0;
    for (const auto& e : s.effects) drive = std::max({drive, e.speed, e.velocity.norm()});
    for (const auto& p : s.pins)
        for (std::size_t k = 1; k < p.path.size(); ++k)
            drive = std::max(drive, (p.path[k].offset - p.path[k - 1].offset).norm() / (p.path[k].t - p.path[k - 1].t));
    const double size = std::max(s.cloth.width, s.cloth.height);
    const double v = 10.0 * (std::sqrt(2.0 * 9.81 * size) + drive);
    const double bound = 0.5 * s.cloth.mass * v * v;
    const int ke = csv.col("kinetic_energy");
    ASSERT_GE(ke, 0);
    for (const auto& row : csv.rows) EXPECT_LE(row[ke], bound) << GetParam();
    const auto summary = nlohmann::json::parse(test::read_text(dir.path / "summary.json"));
    EXPECT_FALSE(summary["non_finite"].get<bool>());
}

INSTANTIATE_TEST_SUITE_P(Hard, HardCase,
                         ::testing::Values("sliver-triangles", "collapsed-sheet", "translated-1e6", "scaled-1e-4",
                                           "huge-time-step", "crushed-ball", "pin-pulled-away"),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (auto& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

// A pin dragged 2 m away: strain limiting cannot hold, the harness says so, and each missed
// contact of the seed-style fixed spheres happens in a frame that reports bound violations.
TEST(HardCases, PinPulledAwayReportsBoundViolationsAndExplainsEveryMiss)
{
    const Scene s = load_scene(hard("pin-pulled-away").string());
    test::TempDir dir;
    app::RunOptions opt;
    opt.out_dir = dir.path;
    const app::RunTotals t = app::run_scene(s, opt);
    EXPECT_GT(t.max_strain, s.cloth.strain_limit);
    EXPECT_GT(t.bound_violations, 0u);
    const Csv csv = read_csv(dir.path / "frames.csv");
    const int bv = csv.col("bound_violations"), missed = csv.col("missed_contacts");
    ASSERT_GE(bv, 0);
    ASSERT_GE(missed, 0);
    for (const auto& row : csv.rows)
        if (row[missed] > 0) {
            EXPECT_GT(row[bv], 0) << "missed contacts without a bound violation at frame " << row[0];
        }
}

using Verdicts = std::set<std::pair<std::string, std::vector<std::int64_t>>>;

Verdicts judge(const Positions& x, const Cloth& c, const std::vector<ParticlePair>* engine)
{
    Verdicts v;
    for (const char* name : {"cgal", "contacts"}) {
        auto o = oracle::make_oracle(name);
        oracle::FrameInput in;
        in.x = &x;
        in.triangles = &c.triangles;
        in.thickness = c.thickness;
        in.grid = c.grid;
        in.neighbour_rings = c.neighbour_rings;
        in.engine_contacts = engine;
        oracle::FrameVerdict verdict;
        o->check(in, verdict);
        for (const auto& d : verdict.discrepancies) v.insert({std::string(oracle::to_string(d.kind)), d.ids});
        v.insert({std::string(name) + "_counts", {static_cast<std::int64_t>(verdict.penetrations),
                                                  static_cast<std::int64_t>(verdict.contacts)}});
    }
    return v;
}

// Configurations snapped to a 2^-20 grid and moved by (2^13, 2^13, 2^13) keep every coordinate
// exact, so every exact verdict must be identical.
TEST(HardCases, VerdictsUnchangedUnderExactTranslation)
{
    Scene s = load_scene(hard("crushed-ball").string());
    s.oracles.clear();
    Engine e(s);
    int checked = 0;
    std::size_t nonempty = 0;
    for (int f = 0; f < 60; ++f) {
        e.step_frame();
        if (f % 10 != 9) continue;
        const Cloth& c = e.cloth();
        Positions snapped = (c.x * 0x1p20).array().round() * 0x1p-20;
        Positions moved = snapped.array() + 0x1p13;
        ASSERT_TRUE(((moved.array() - 0x1p13) == snapped.array()).all()) << "translation not exact";
        const Verdicts a = judge(snapped, c, nullptr);
        const Verdicts b = judge(moved, c, nullptr);
        EXPECT_EQ(a, b) << "frame " << f + 1;
        nonempty += a.size();
        ++checked;
    }
    EXPECT_EQ(checked, 6);
    EXPECT_GT(nonempty, 12u) << "the crushed ball must have penetrations or contacts to compare";
}

// Constructed exact answers: a vertex exactly on a face touches (intersecting); one ulp above it
// does not; edges crossing exactly meet, and one ulp apart they do not.
int cgal_count(const std::vector<Vec3>& pts)
{
    Positions x(3, static_cast<Eigen::Index>(pts.size()));
    for (std::size_t k = 0; k < pts.size(); ++k) x.col(static_cast<Eigen::Index>(k)) = pts[k];
    const std::vector<Triangle> tris{{0, 1, 2}, {3, 4, 5}};
    auto o = oracle::make_oracle("cgal");
    oracle::FrameInput in;
    in.x = &x;
    in.triangles = &tris;
    in.thickness = 0.01;
    oracle::FrameVerdict v;
    o->check(in, v);
    return static_cast<int>(v.penetrations);
}

TEST(HardCases, VertexExactlyOnFaceAndOneUlpAbove)
{
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_EQ(cgal_count({a, b, c, {0.25, 0.25, 0.0}, {0.5, 0.5, 1.0}, {0.2, 0.6, 1.0}}), 1);
    const double up = std::nextafter(0.0, 1.0);
    EXPECT_EQ(cgal_count({a, b, c, {0.25, 0.25, up}, {0.5, 0.5, 1.0}, {0.2, 0.6, 1.0}}), 0);
    // Both orders of the triangles.
    EXPECT_EQ(cgal_count({{0.25, 0.25, 0.0}, {0.5, 0.5, 1.0}, {0.2, 0.6, 1.0}, a, b, c}), 1);
}

TEST(HardCases, EdgesCrossingWithinOneUlp)
{
    // Triangle 1 in the plane z = 0 with the edge from (0,0,0) to (1,0,0); triangle 2 vertical
    // (in the plane x = 0.5) with an edge along y at height z = h, crossing over that edge.
    const double z1 = 0.5;
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0.5, -1, 0);
    auto tri2 = [&](double h) { return std::vector<Vec3>{a, b, c, {0.5, -0.5, h}, {0.5, 0.5, h}, {0.5, 0.0, z1}}; };
    EXPECT_EQ(cgal_count(tri2(0.0)), 1);                          // edges meet exactly
    EXPECT_EQ(cgal_count(tri2(std::nextafter(0.0, 1.0))), 0);     // one ulp above: apart
    EXPECT_EQ(cgal_count(tri2(-std::nextafter(0.0, 1.0))), 1);    // one ulp below: crosses
}

} // namespace
} // namespace fixdec
