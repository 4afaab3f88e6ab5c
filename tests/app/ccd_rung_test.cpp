// The intersection-free rung, judged by the oracles through the app's run code: from an
// intersection-free start, `response = "ccd"` leaves 0 penetrating triangle pairs (cgal) and 0
// crossings (continuous: a vertex-face or edge-edge pair touching during a substep's motion) in
// every frame, while IM on the same scene leaves some (so the rung is what makes the difference).
// Scenes: cases/accordion-fold.toml (eight layers in contact from the start) and a small, fast
// crumple-squeeze (16 x 16, edges pushed at 0.6 m/s, folds stacking on each other).
#include "app/run_job.hpp"
#include "core/engine/engine.hpp"
#include "core/scene/scene.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace fixdec {
namespace {

struct FrameCounts {
    std::vector<std::uint64_t> penetrations, crossings, zone_max, ccd_pairs, strain_unmet, strain_rounds;
    std::vector<double> max_strain, kinetic_energy, com_y;
};

FrameCounts read_counts(const std::filesystem::path& csv)
{
    std::istringstream in(test::read_text(csv));
    std::string line, cell;
    std::getline(in, line);
    std::vector<std::string> header;
    std::istringstream h(line);
    while (std::getline(h, cell, ',')) header.push_back(cell);
    const auto col = [&](const std::string& name) {
        for (std::size_t k = 0; k < header.size(); ++k)
            if (header[k] == name) return static_cast<int>(k);
        return -1;
    };
    const int pen = col("penetrations"), cross = col("crossings"), zone = col("impact_zone_max_particles");
    const int ccd_pairs = col("ccd_colliding_pairs");
    const int strain = col("max_strain"), unmet = col("strain_limit_unmet"), rounds = col("strain_ccd_rounds");
    const int ke = col("kinetic_energy"), com_y = col("com_y");
    EXPECT_GE(strain, 0);
    EXPECT_GE(pen, 0);
    EXPECT_GE(cross, 0);
    FrameCounts c;
    while (std::getline(in, line)) {
        std::vector<std::string> row;
        std::istringstream r(line);
        while (std::getline(r, cell, ',')) row.push_back(cell);
        row.resize(header.size());
        const auto at = [&](int k) { return k >= 0 && !row[k].empty() ? std::stoull(row[k]) : 0ull; };
        c.penetrations.push_back(at(pen));
        c.crossings.push_back(at(cross));
        c.zone_max.push_back(at(zone));
        c.ccd_pairs.push_back(at(ccd_pairs));
        c.strain_unmet.push_back(at(unmet));
        c.strain_rounds.push_back(at(rounds));
        const auto real = [&](int k) { return k >= 0 && !row[k].empty() ? std::stod(row[k]) : -1.0; };
        c.max_strain.push_back(real(strain));
        c.kinetic_energy.push_back(real(ke));
        c.com_y.push_back(real(com_y));
    }
    return c;
}

FrameCounts run_with(Scene s, Response response, int frames)
{
    for (auto& e : s.effects)
        if (e.type == EffectType::self_collision) e.response = response;
    s.oracles = {"cgal", "continuous"};
    test::TempDir dir;
    app::RunOptions opt;
    opt.out_dir = dir.path;
    opt.frames = frames;
    const app::RunTotals t = app::run_scene(s, opt);
    EXPECT_FALSE(t.non_finite);
    EXPECT_EQ(t.frames, frames);
    FrameCounts c = read_counts(dir.path / "frames.csv");
    EXPECT_EQ(c.penetrations.size(), static_cast<std::size_t>(frames));
    return c;
}

std::uint64_t sum(const std::vector<std::uint64_t>& v)
{
    std::uint64_t s = 0;
    for (const auto x : v) s += x;
    return s;
}

FrameCounts expect_intersection_free(const Scene& scene, Response rung, int frames)
{
    const FrameCounts ccd = run_with(scene, rung, frames);
    for (std::size_t f = 0; f < ccd.penetrations.size(); ++f) {
        EXPECT_EQ(ccd.penetrations[f], 0u) << scene.name << " frame " << f + 1;
        EXPECT_EQ(ccd.crossings[f], 0u) << scene.name << " frame " << f + 1;
        // Zones never swallow the cloth (a tenth of the particles at most).
        EXPECT_LE(ccd.zone_max[f] * 10, static_cast<std::uint64_t>(scene.cloth.nx * scene.cloth.ny))
            << scene.name << " frame " << f + 1;
    }
    return ccd;
}

void expect_rung_matters(const Scene& scene, int frames)
{
    expect_intersection_free(scene, Response::ccd, frames);
    const FrameCounts im = run_with(scene, Response::im, frames);
    EXPECT_GT(sum(im.penetrations), 0u) << scene.name;
    EXPECT_GT(sum(im.crossings), 0u) << scene.name;
}

TEST(CcdRung, AccordionFoldStaysIntersectionFreeWhereImPenetrates)
{
    expect_rung_matters(load_scene((test::source_dir() / "cases" / "accordion-fold.toml").string()), 8);
}

TEST(CcdRung, FastSmallCrumpleSqueezeStaysIntersectionFreeWhereImPenetrates)
{
    Scene s = load_scene((test::source_dir() / "cases" / "crumple-squeeze.toml").string());
    s.cloth.nx = 16;
    s.cloth.ny = 16;
    for (auto& e : s.effects)
        if (e.type == EffectType::squeeze) e.speed = 0.6;
    expect_rung_matters(s, 50);
}

// proximity: the repulsion, then ccd. Still 0 and 0 in every frame, and the repulsion takes most
// of the work away from the continuous stage (measured on 20 frames: 122 colliding pairs against
// 88,829 with ccd alone).
TEST(CcdRung, ProximityKeepsTheGuaranteeAndLeavesCcdLessToDo)
{
    const Scene s = load_scene((test::source_dir() / "cases" / "accordion-fold.toml").string());
    const FrameCounts prox = expect_intersection_free(s, Response::proximity, 8);
    const FrameCounts ccd = run_with(s, Response::ccd, 8);
    EXPECT_LT(sum(prox.ccd_pairs) * 10, sum(ccd.ccd_pairs));
    EXPECT_GT(sum(ccd.ccd_pairs), 0u);
}

// The rung ends every substep within the strain limit where it can: strain limiting runs again
// after ccd, then ccd on the whole substep's motion. drop-on-sphere is where ccd alone left
// springs over the limit (frames 23-31: max strain up to 0.25 against a limit of 0.1), and it
// still has no penetration and no crossing.
TEST(CcdRung, DropOnSphereEndsEverySubstepWithinTheStrainLimit)
{
    const Scene s = load_scene((test::source_dir() / "cases" / "drop-on-sphere.toml").string());
    ASSERT_DOUBLE_EQ(s.cloth.strain_limit, 0.1);
    const FrameCounts ccd = expect_intersection_free(s, Response::ccd, 32);
    ASSERT_EQ(ccd.strain_rounds.size(), 32u);
    for (std::size_t f = 0; f < ccd.max_strain.size(); ++f) {
        EXPECT_LE(ccd.max_strain[f], s.cloth.strain_limit + 1e-6) << "frame " << f + 1;
        EXPECT_EQ(ccd.strain_unmet[f], 0u) << "frame " << f + 1;
    }
    EXPECT_GT(sum(ccd.strain_rounds), 0u) << "the frames where ccd pushed springs over the limit";
}

// Where the limit cannot be met (a pin pulled far away), the substeps left above it are counted
// in frames.csv, never silent, and the rounds stop at the cap.
TEST(CcdRung, UnmetStrainLimitIsCountedPerSubstep)
{
    Scene s = load_scene((test::source_dir() / "cases" / "hard" / "pin-pulled-away.toml").string());
    const FrameCounts ccd = run_with(s, Response::ccd, 4);
    for (std::size_t f = 1; f < ccd.max_strain.size(); ++f) {
        EXPECT_GT(ccd.max_strain[f], s.cloth.strain_limit) << "frame " << f + 1;
        EXPECT_EQ(ccd.strain_unmet[f], static_cast<std::uint64_t>(s.time.substeps)) << "frame " << f + 1;
        EXPECT_EQ(ccd.strain_rounds[f], static_cast<std::uint64_t>(kCcdStrainRounds * s.time.substeps));
    }
}

// sliver-triangles (cases/hard/: triangles 0.09 long and 2e-7 tall, hanging from two corners):
// the swept check could not prove a shearing sliver apart (the fixed axes must turn by less than
// gap / length per interval), so every pair was "close", the fail-safe froze the whole cloth at
// its first substep (kinetic energy 0, 3.4 s a frame) and it never moved. It must stay
// intersection-free, move (it falls: the centre of mass lower in every frame, and still falling
// at the last) and finish its frames. (Some frames still put the whole cloth into one zone, which
// turns rigidly about the two pins: kinetic energy near 0 in those frames.)
TEST(CcdRung, SliverTrianglesMoveAndStayIntersectionFree)
{
    const Scene s = load_scene((test::source_dir() / "cases" / "hard" / "sliver-triangles.toml").string());
    constexpr int kFrames = 6;
    const FrameCounts ccd = run_with(s, Response::ccd, kFrames);
    ASSERT_EQ(ccd.kinetic_energy.size(), static_cast<std::size_t>(kFrames));
    const double y0 = s.cloth.origin.y();  // the cloth starts within 1e-6 of it
    for (std::size_t f = 0; f < ccd.penetrations.size(); ++f) {
        EXPECT_EQ(ccd.penetrations[f], 0u) << "frame " << f + 1;
        EXPECT_EQ(ccd.crossings[f], 0u) << "frame " << f + 1;
        EXPECT_LT(ccd.com_y[f], y0 - 1e-4) << "frame " << f + 1;
    }
    // It keeps falling (measured: 1.4 mm at frame 1, 14 mm at frame 6; frozen: 0.5 um).
    EXPECT_LT(ccd.com_y.back(), ccd.com_y.front() - 5e-3);
    EXPECT_GT(ccd.kinetic_energy.front(), 1e-4);
}

}  // namespace
}  // namespace fixdec
