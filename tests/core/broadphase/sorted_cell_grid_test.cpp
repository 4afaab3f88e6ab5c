#include "core/broadphase/sorted_cell_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace fixdec {
namespace {

// Every pair of points whose coordinates differ by less than the cell edge on every axis must be
// visited exactly once through for_each_forward_cell_pair (same cell or a forward neighbour).
void check_neighbour_pairs(const std::vector<Vec3>& points, double cell, const char* what)
{
    Vec3 origin = points[0];
    for (const Vec3& p : points) origin = origin.cwiseMin(p);
    SortedCellGrid grid;
    grid.build(static_cast<std::uint32_t>(points.size()), origin, cell, [&](std::uint32_t k) { return points[k]; });
    // Cells partition the points.
    std::multiset<std::uint32_t> seen(grid.order().begin(), grid.order().end());
    ASSERT_EQ(seen.size(), points.size());
    for (std::uint32_t k = 0; k < points.size(); ++k) ASSERT_EQ(seen.count(k), 1u) << what;
    std::multiset<std::pair<std::uint32_t, std::uint32_t>> visited;
    grid.for_each_forward_cell_pair([&](std::uint32_t a, std::uint32_t b) {
        for (std::uint32_t s = grid.begin(a); s < grid.end(a); ++s)
            for (std::uint32_t t = (a == b ? s + 1 : grid.begin(b)); t < grid.end(b); ++t) {
                const std::uint32_t p = grid.order()[s], q = grid.order()[t];
                visited.insert({std::min(p, q), std::max(p, q)});
            }
    });
    // The runs give the same pairs, each once: slot s of cell a with the later slots of run 0
    // and every slot of runs 1-4 (what the uniform grid tests).
    std::multiset<std::pair<std::uint32_t, std::uint32_t>> by_runs;
    grid.for_each_cell_forward_runs([&](std::uint32_t a, const SortedCellGrid::ForwardRuns& runs) {
        ASSERT_EQ(runs.begin[0], grid.begin(a)) << what;
        for (std::uint32_t s = grid.begin(a); s < grid.end(a); ++s)
            for (int o = 0; o < 5; ++o)
                for (std::uint32_t t = o == 0 ? s + 1 : runs.begin[o]; t < runs.end[o]; ++t) {
                    const std::uint32_t p = grid.order()[s], q = grid.order()[t];
                    by_runs.insert({std::min(p, q), std::max(p, q)});
                }
    });
    ASSERT_TRUE(by_runs == visited) << what << ": the runs visit " << by_runs.size() << " pairs, the cell pairs "
                                    << visited.size();
    for (std::uint32_t p = 0; p < points.size(); ++p)
        for (std::uint32_t q = p + 1; q < points.size(); ++q) {
            const Vec3 d = (points[p] - points[q]).cwiseAbs();
            const auto n = visited.count({p, q});
            ASSERT_LE(n, 1u) << what << ": pair visited twice";
            if (d.maxCoeff() < cell * (1.0 - 0x1p-21)) {
                ASSERT_EQ(n, 1u) << what << ": close pair " << p << ", " << q << " missed";
            }
        }
}

TEST(SortedCellGrid, VisitsEveryClosePairExactlyOnce)
{
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Vec3> cloud;
    for (int k = 0; k < 600; ++k) cloud.emplace_back(u(rng), u(rng), 0.1 * u(rng));
    check_neighbour_pairs(cloud, 0.15, "cloud");
    // Dense keys (counting sort, 32-bit) and sparse keys (radix sort, 64-bit keys: about 10^5
    // cells per axis): a tight cluster plus far outliers.
    std::vector<Vec3> sparse = cloud;
    for (int k = 0; k < 20; ++k) sparse.emplace_back(1e4 * u(rng), 1e4 * u(rng), 1e4 * u(rng));
    check_neighbour_pairs(sparse, 0.15, "sparse");
    // Points exactly on cell boundaries (multiples of the cell edge).
    std::vector<Vec3> lattice;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) lattice.emplace_back(0.25 * i, 0.25 * j, 0.0);
    check_neighbour_pairs(lattice, 0.25 * (1.0 + 0x1p-20), "lattice");
}

TEST(SortedCellGrid, ClampsHugeExtentsWithoutLosingPairs)
{
    // 2^40 cells along x would overflow the key: the clamp lumps the far points together, and
    // close pairs are still visited.
    std::vector<Vec3> points{Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(0x1p+40, 0, 0), Vec3(0x1p+40 + 0.5, 0, 0),
                             Vec3(0x1p+39, 0, 0)};
    check_neighbour_pairs(points, 1.0, "clamped");
}

}  // namespace
}  // namespace fixdec
