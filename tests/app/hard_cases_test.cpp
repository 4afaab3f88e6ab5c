// The hard cases of cases/hard/: no NaN or Inf anywhere, bounded kinetic energy, bound
// violations reported where strain limiting cannot hold (and every missed contact explained by
// one), oracle verdicts unchanged under exact translations, and exact answers on constructed
// degenerate contacts.
#include "app/run_job.hpp"
#include "core/broadphase/broadphase.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/step_observer.hpp"
#include "core/scene/scene.hpp"
#include "oracle/oracle.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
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
    Scene s = load_scene(hard(GetParam()).string());
    // pin-pulled-away tears the cloth through itself: about 878,000 crossings in 60 frames, each
    // given its exact time of impact by the rational check (274 s of the continuous oracle against
    // 0.1 s of cgal, measured). Finiteness and energy do not need it; its crossings are a known
    // cost problem of the continuous oracle (README, "The continuous oracle").
    if (GetParam() == "pin-pulled-away") std::erase(s.oracles, std::string("continuous"));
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

// The seed's bound check, written again here from its definition (core/broadphase/fixdec_seed.cpp):
// centroids every 2k + 1 nodes from (k, k), the last clamped onto the grid; a particle violates
// when it is farther than R = k * SL_max from the centroid of a cluster holding it.
std::vector<char> seed_violating_particles(const Positions& x, const GridTopology& g, int k, double max_spring_length)
{
    const auto axis = [k](int n) {
        std::vector<int> c;
        for (int v = k; v - k < n; v += 2 * k + 1) c.push_back(std::min(v, n - 1));
        return c;
    };
    const double radius = k * max_spring_length;
    std::vector<char> out(g.size(), 0);
    for (int cj : axis(g.ny))
        for (int ci : axis(g.nx)) {
            const Vec3 centre = x.col(g.index(ci, cj));
            for (int j = std::max(0, cj - k); j <= std::min(g.ny - 1, cj + k); ++j)
                for (int i = std::max(0, ci - k); i <= std::min(g.nx - 1, ci + k); ++i)
                    if ((x.col(g.index(i, j)) - centre).norm() > radius) out[g.index(i, j)] = 1;
        }
    return out;
}

// The end-of-frame detection of every frame: the positions it saw and the pairs it returned.
struct EndOfFrameDetections : StepObserver {
    std::vector<Positions> x;
    std::vector<std::vector<ParticlePair>> contacts;
    void on_detection(const DetectionEvent& e) override
    {
        if (!e.end_of_frame) return;
        x.push_back(*e.x);
        contacts.push_back(*e.contacts);
        std::sort(contacts.back().begin(), contacts.back().end());
    }
};

// A pin dragged 2 m away: strain limiting cannot hold, the harness says so, and each contact the
// seed-style fixed spheres miss involves a particle outside its cluster's sphere (if neither
// particle were, their spheres would be within r and the pair tested): the violation explains it.
TEST(HardCases, PinPulledAwayReportsBoundViolationsAndExplainsEveryMiss)
{
    const Scene s = load_scene(hard("pin-pulled-away").string());
    const EffectSpec* sc = s.find_effect(EffectType::self_collision);
    ASSERT_NE(sc, nullptr);
    ASSERT_EQ(sc->broadphase.backend, BroadphaseBackend::fixdec_seed);
    Engine e(s);
    EndOfFrameDetections seen;
    e.set_observer(&seen);
    double max_strain = 0.0;
    std::uint64_t engine_violations = 0;
    for (int f = 0; f < s.time.frames; ++f) {
        e.step_frame();
        max_strain = std::max(max_strain, e.last_frame().max_strain);
        engine_violations += e.self_collision()->stats().bound_violations;
    }
    EXPECT_GT(max_strain, s.cloth.strain_limit);
    EXPECT_GT(engine_violations, 0u);
    ASSERT_EQ(seen.x.size(), static_cast<std::size_t>(s.time.frames));

    const Cloth& c = e.cloth();
    std::size_t missed = 0, frames_with_misses = 0;
    for (std::size_t f = 0; f < seen.x.size(); ++f) {
        BroadphaseInput in;
        in.x = &seen.x[f];
        in.grid = c.grid;
        in.thickness = c.thickness;
        in.neighbour_rings = c.neighbour_rings;
        in.max_spring_length = c.max_spring_length();
        BroadphaseConfig brute;
        brute.backend = BroadphaseBackend::brute;
        std::vector<ParticlePair> truth;
        BroadphaseStats stats;
        make_broadphase(brute)->find_contacts(in, truth, stats);
        std::sort(truth.begin(), truth.end());
        std::vector<ParticlePair> lost;
        std::set_difference(truth.begin(), truth.end(), seen.contacts[f].begin(), seen.contacts[f].end(),
                            std::back_inserter(lost));
        const auto violating = seed_violating_particles(seen.x[f], c.grid, sc->broadphase.k, c.max_spring_length());
        for (const ParticlePair& p : lost)
            EXPECT_TRUE(violating[p.i] || violating[p.j]) << "frame " << f + 1 << ": contact (" << p.i << ", " << p.j
                                                          << ") missed with neither particle violating";
        missed += lost.size();
        frames_with_misses += !lost.empty();
    }
    EXPECT_GT(missed, 0u) << "the pulled pin is expected to make the seed's spheres miss contacts";
    EXPECT_GT(frames_with_misses, 0u);
}

using Verdicts = std::set<std::pair<std::string, std::vector<std::int64_t>>>;

// The discrepancy records (kind, ids) of the cgal and contacts oracles, and their counts as
// records named "<oracle>_counts" {penetrations, contacts}.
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
        for (const auto& d : verdict.discrepancies) v.insert({std::string(name_of(d.kind)), d.ids});
        v.insert({std::string(name) + "_counts",
                  {static_cast<std::int64_t>(verdict.penetrations), static_cast<std::int64_t>(verdict.contacts)}});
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
    std::size_t records = 0, penetrations = 0, contacts = 0;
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
        for (const auto& [kind, ids] : a) {
            if (kind == "cgal_counts")
                penetrations += static_cast<std::size_t>(ids[0]);
            else if (kind == "contacts_counts")
                contacts += static_cast<std::size_t>(ids[1]);
            else
                records += kind == "penetration";
        }
        ++checked;
    }
    EXPECT_EQ(checked, 6);
    // Something to compare: penetration records (with their ids) and ground-truth contacts, not
    // only the two count records every frame has.
    EXPECT_GT(records, 0u) << "the crushed ball must have penetration records to compare";
    EXPECT_EQ(records, penetrations);
    EXPECT_GT(contacts, 0u) << "the crushed ball must have contacts to compare";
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
    EXPECT_EQ(cgal_count(tri2(0.0)), 1);                        // edges meet exactly
    EXPECT_EQ(cgal_count(tri2(std::nextafter(0.0, 1.0))), 0);   // one ulp above: apart
    EXPECT_EQ(cgal_count(tri2(-std::nextafter(0.0, 1.0))), 1);  // one ulp below: crosses
}

}  // namespace
}  // namespace fixdec
