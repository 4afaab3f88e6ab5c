// The contact oracle's point grid (oracle/details/point_grid.hpp) against every pair decided
// with CGAL's exact squared distance: clustered points at several scales and offsets, pairs a
// hair inside and outside r placed across cell boundaries, spreads that make the grid coarsen
// (coordinates up to +-1e308), a subnormal r, coincident points, the keep rule, and one and two
// threads.
#include "oracle/details/point_grid.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fixdec::oracle {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

std::vector<ParticlePair> brute_force(const Positions& x, double r, bool (*keep)(std::uint32_t, std::uint32_t))
{
    std::vector<ParticlePair> out;
    const EK::FT r2 = EK::FT(r) * EK::FT(r);
    for (std::uint32_t i = 0; i < x.cols(); ++i)
        for (std::uint32_t j = i + 1; j < x.cols(); ++j) {
            if (keep && !keep(i, j)) continue;
            const EK::Point_3 p(x(0, i), x(1, i), x(2, i)), q(x(0, j), x(1, j), x(2, j));
            if (CGAL::squared_distance(p, q) < r2) out.push_back({i, j});
        }
    return out;
}

std::vector<ParticlePair> grid_pairs(PointGrid& grid, const Positions& x, double r, int threads,
                                     bool (*keep)(std::uint32_t, std::uint32_t) = nullptr)
{
    WorkerPool pool(threads);
    std::vector<ParticlePair> out{{7, 7}};  // cleared by the call
    pool.execute([&] {
        grid.closer_pairs(
            x, r, pool, [keep](std::uint32_t i, std::uint32_t j) { return !keep || keep(i, j); }, out);
    });
    return out;
}

// Clusters of points around random centres: many pairs near r, many far apart.
Positions clustered(std::size_t n, double scale, double offset, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> centre(-1.0, 1.0), spread(-0.05, 0.05);
    Positions x(3, static_cast<Eigen::Index>(n));
    Vec3 c(0, 0, 0);
    for (std::size_t k = 0; k < n; ++k) {
        if (k % 40 == 0) c = Vec3(centre(rng), centre(rng), centre(rng));
        for (int a = 0; a < 3; ++a) x(a, static_cast<Eigen::Index>(k)) = offset + scale * (c[a] + spread(rng));
    }
    return x;
}

TEST(PointGrid, MatchesEveryPairOnClusteredPoints)
{
    for (const auto& [scale, offset] : {std::pair{1.0, 0.0}, std::pair{1e-6, 1e3}, std::pair{1e5, -1e7}}) {
        const Positions x = clustered(1200, scale, offset, 5);
        const double r = 0.02 * scale;
        const auto expected = brute_force(x, r, nullptr);
        EXPECT_GT(expected.size(), 500u) << scale;
        PointGrid grid;
        EXPECT_EQ(grid_pairs(grid, x, r, 1), expected) << scale;
        EXPECT_EQ(grid_pairs(grid, x, r, 2), expected) << scale;  // the same grid object, reused
    }
}

// Pairs along each axis and diagonally, one a hair closer than r and one exactly r apart, with
// the first point of each pair just below, at and just above a cell boundary of the cell size
// the grid takes (r (1 + 2^-19) for a small spread).
TEST(PointGrid, PairsAHairInsideRAcrossCellBoundaries)
{
    const double r = 0.1;
    const double w = r * (1.0 + 0x1p-19);
    // The least x (the grid's origin along x) at 0: boundaries at multiples of w.
    std::vector<Vec3> pts{Vec3(0.0, -1.0, -1.0)};
    std::vector<ParticlePair> expected;
    const Vec3 dirs[] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 0) / std::sqrt(2.0),
                         Vec3(1, -1, 1) / std::sqrt(3.0)};
    int placed = 0;
    for (int cell = 1; cell <= 6; ++cell)
        for (const double nudge : {-0x1p-50, 0.0, 0x1p-50})
            for (const Vec3& d : dirs)
                for (const double gap : {std::nextafter(r, 0.0), r}) {
                    // Each pair far from the others (10 r along z per pair).
                    const Vec3 a(cell * w * (1.0 + nudge), 0.0, 10.0 * r * placed);
                    const Vec3 b = a + d * gap;
                    pts.push_back(a);
                    pts.push_back(b);
                    ++placed;
                }
    Positions x(3, static_cast<Eigen::Index>(pts.size()));
    for (std::size_t k = 0; k < pts.size(); ++k) x.col(static_cast<Eigen::Index>(k)) = pts[k];
    expected = brute_force(x, r, nullptr);
    EXPECT_GT(expected.size(), 40u);  // the axis pairs a hair inside r, at least
    PointGrid grid;
    EXPECT_EQ(grid_pairs(grid, x, r, 1), expected);
    EXPECT_EQ(grid_pairs(grid, x, r, 2), expected);
}

// A spread of +-1e308 (the quarter coordinates keep the spread finite) coarsens the grid to 2^20
// cells per axis; close pairs near the origin and at the extremes are still found.
TEST(PointGrid, HugeSpreadsCoarsenTheGrid)
{
    const double r = 1e-3;
    Positions x(3, 8);
    x.col(0) = Vec3(-1e308, 0, 0);
    x.col(1) = Vec3(-1e308, 0, 0.5e-3);
    x.col(2) = Vec3(1e308, 1e308, -1e308);
    x.col(3) = Vec3(1e308, 1e308, -1e308);
    x.col(4) = Vec3(0, 0, 0);
    x.col(5) = Vec3(0.9e-3, 0, 0);
    x.col(6) = Vec3(0, 1e-3, 0);  // exactly r from 4: no contact
    x.col(7) = Vec3(1e-300, -1e-300, 0);
    const auto expected = brute_force(x, r, nullptr);
    EXPECT_EQ(expected, (std::vector<ParticlePair>{{0, 1}, {2, 3}, {4, 5}, {4, 7}, {5, 7}}));
    PointGrid grid;
    EXPECT_EQ(grid_pairs(grid, x, r, 1), expected);
    EXPECT_EQ(grid_pairs(grid, x, r, 2), expected);
}

// A subnormal r among subnormal coordinates, and every point at one place.
TEST(PointGrid, SubnormalRadiusAndCoincidentPoints)
{
    const double r = 1e-310;
    Positions x(3, 4);
    x.col(0) = Vec3(0, 0, 0);
    x.col(1) = Vec3(5e-311, 0, 0);
    x.col(2) = Vec3(0, 2e-310, 0);
    x.col(3) = Vec3(1.0, 1.0, 1.0);
    const auto expected = brute_force(x, r, nullptr);
    EXPECT_EQ(expected, (std::vector<ParticlePair>{{0, 1}}));
    PointGrid grid;
    EXPECT_EQ(grid_pairs(grid, x, r, 1), expected);

    Positions same(3, 50);
    for (int k = 0; k < 50; ++k) same.col(k) = Vec3(0.3, -0.7, 1e6);
    EXPECT_EQ(grid_pairs(grid, same, 1e-9, 2).size(), 50u * 49u / 2u);
    EXPECT_EQ(grid_pairs(grid, same, 1e-9, 1), brute_force(same, 1e-9, nullptr));
}

bool odd_sum(std::uint32_t i, std::uint32_t j) { return (i + j) % 2 == 1; }

TEST(PointGrid, KeepRuleFiltersPairs)
{
    const Positions x = clustered(600, 1.0, 0.0, 9);
    const auto expected = brute_force(x, 0.03, odd_sum);
    EXPECT_GT(expected.size(), 200u);
    PointGrid grid;
    EXPECT_EQ(grid_pairs(grid, x, 0.03, 1, odd_sum), expected);
    EXPECT_EQ(grid_pairs(grid, x, 0.03, 2, odd_sum), expected);
}

TEST(PointGrid, NoPointsNoPairs)
{
    PointGrid grid;
    EXPECT_TRUE(grid_pairs(grid, Positions(3, 0), 0.1, 2).empty());
    Positions one(3, 1);
    one.col(0) = Vec3(1, 2, 3);
    EXPECT_TRUE(grid_pairs(grid, one, 0.1, 1).empty());
}

}  // namespace
}  // namespace fixdec::oracle
