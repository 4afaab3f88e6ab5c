// FixDeC's tile layout alone (core/broadphase/details/fixdec_tile_layout.hpp): the tiles cover
// every particle once, each radius bounds its tile, the boxes hold the members, the bound check
// and invalid positions are reported, and a shape's self-pair lanes are its non-neighbour pairs.
#include "core/broadphase/details/fixdec_tile_layout.hpp"
#include "core/cloth/synthetic_configurations.hpp"
#include "core/geometry/exact_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fixdec {
namespace {

using namespace broadphase_backends::fixdec_details;

TileScale scale_of(const SyntheticConfiguration& c, int k, bool tight)
{
    return TileScale{c.thickness, 1.0 / c.thickness, k * c.max_spring_length, tight};
}

void measure_all(TileLayout& layout, const Positions& x, const TileScale& scale)
{
    for (std::size_t t = 0; t < layout.size(); ++t) layout.measure(t, x, scale);
}

TEST(FixdecTileLayout, TilesCoverEveryParticleOnceWithItsGridCoordinates)
{
    for (const auto& [nx, ny] : {std::pair{13, 7}, {40, 40}, {5, 5}, {1, 9}, {24, 2}})
        for (int k = 1; k <= 4; ++k) {
            const std::string what = std::to_string(nx) + "x" + std::to_string(ny) + " k=" + std::to_string(k);
            const GridTopology grid{nx, ny};
            TileLayout layout(k);
            ASSERT_TRUE(layout.build(grid, 2)) << what;
            EXPECT_FALSE(layout.build(grid, 2)) << what << ": the same grid and rings rebuild nothing";
            const int w = 2 * k + 1;
            EXPECT_EQ(layout.size(), static_cast<std::size_t>(((nx + w - 1) / w) * ((ny + w - 1) / w))) << what;
            std::vector<int> seen(grid.size(), 0);
            for (const Tile& t : layout.tiles()) {
                EXPECT_LE(t.i1 - t.i0 + 1, w) << what;
                EXPECT_LE(t.j1 - t.j0 + 1, w) << what;
                EXPECT_EQ(t.count, static_cast<std::uint32_t>((t.i1 - t.i0 + 1) * (t.j1 - t.j0 + 1))) << what;
                const TileLanes lanes = layout.lanes(t);
                for (std::uint32_t u = 0; u < t.count; ++u) {
                    const std::uint32_t p = layout.particle(t.slot + u);
                    ASSERT_LT(p, grid.size()) << what;
                    ++seen[p];
                    EXPECT_EQ(lanes.gi[u], static_cast<float>(grid.col(p))) << what;
                    EXPECT_EQ(lanes.gj[u], static_cast<float>(grid.row(p))) << what;
                    EXPECT_TRUE(grid.col(p) >= t.i0 && grid.col(p) <= t.i1 && grid.row(p) >= t.j0 &&
                                grid.row(p) <= t.j1)
                        << what;
                }
                // Padding slots up to a multiple of four fail every float test.
                for (std::uint32_t u = t.count; u < (t.count + 3) / 4 * 4; ++u) {
                    EXPECT_EQ(lanes.x[u], kFar) << what;
                    EXPECT_EQ(lanes.gi[u], -kFar) << what;
                }
            }
            for (std::uint32_t p = 0; p < grid.size(); ++p) EXPECT_EQ(seen[p], 1) << what << " particle " << p;
        }
}

TEST(FixdecTileLayout, EachRadiusBoundsItsTileAndTheBoxesHoldTheMembers)
{
    for (const SyntheticConfiguration& c : {crumpled_ball(40, 3), accordion_fold(33, 5, 0.6), flat_sheet(20)})
        for (int k : {1, 2, 4})
            for (bool tight : {true, false}) {
                const std::string what = c.name + " k=" + std::to_string(k) + (tight ? " tight" : " fixed");
                TileLayout layout(k);
                layout.build(c.grid, c.neighbour_rings);
                const TileScale scale = scale_of(c, k, tight);
                measure_all(layout, c.x, scale);
                EXPECT_EQ(layout.first_bad_particle(), kNoParticle) << what;
                EXPECT_EQ(layout.bound_violations(), 0u) << what;
                for (const Tile& t : layout.tiles()) {
                    ASSERT_FALSE(t.wide) << what;
                    EXPECT_EQ(t.c, c.x.col(layout.centre_particle(t))) << what;
                    double farthest = 0.0;
                    const TileLanes lanes = layout.lanes(t);
                    for (std::uint32_t u = 0; u < t.count; ++u) {
                        const Vec3 xp = c.x.col(layout.particle(t.slot + u));
                        EXPECT_LE(compare_distance(xp, t.c, t.radius), 0) << what << ": a member outside its sphere";
                        farthest = std::max(farthest, (xp - t.c).norm());
                        EXPECT_LE(t.rn * c.thickness, t.radius * (1.0 + 0x1p-18) + 1e-300) << what;
                        EXPECT_GE(t.rn * c.thickness, t.radius) << what << ": rn is not rounded up";
                        const float local[3] = {lanes.x[u], lanes.y[u], lanes.z[u]};
                        for (int a = 0; a < 3; ++a) {
                            EXPECT_EQ(local[a], static_cast<float>((xp[a] - t.c[a]) / c.thickness)) << what;
                            EXPECT_GE(local[a], t.lo[a]) << what;
                            EXPECT_LE(local[a], t.hi[a]) << what;
                            EXPECT_GT(xp[a], t.wlo[a] + 0.49 * c.thickness)
                                << what << ": world box not inflated by r / 2";
                            EXPECT_LT(xp[a], t.whi[a] - 0.49 * c.thickness) << what;
                        }
                    }
                    if (tight) {
                        EXPECT_NEAR(t.radius, farthest, farthest * 1e-9)
                            << what << ": tight radius is the farthest member";
                    } else {
                        // k * SL_max, raised by the rounding allowance only.
                        EXPECT_GE(t.radius, k * c.max_spring_length) << what;
                        EXPECT_LE(t.radius, k * c.max_spring_length * (1.0 + 0x1p-36)) << what;
                    }
                }
            }
}

TEST(FixdecTileLayout, BoundViolationsMakeBigTilesAndAreCountedAlike)
{
    SyntheticConfiguration c = crumpled_ball(30, 4);
    const std::uint32_t p = 5 * 30 + 7, q = 25 * 30 + 22;
    c.x.col(p) = c.x.col(q) + Vec3(0.1 * c.thickness, 0.0, 0.0);
    for (bool tight : {true, false}) {
        TileLayout layout(2);
        layout.build(c.grid, c.neighbour_rings);
        measure_all(layout, c.x, scale_of(c, 2, tight));
        EXPECT_EQ(layout.bound_violations(), 1u);
        EXPECT_EQ(layout.count_bound_violations(c.x, 2 * c.max_spring_length), 1u);
        int big = 0;
        for (const Tile& t : layout.tiles()) {
            bool holds_p = false;
            for (std::uint32_t u = 0; u < t.count; ++u) holds_p = holds_p || layout.particle(t.slot + u) == p;
            EXPECT_EQ(t.big, holds_p);
            big += t.big;
            // Fixed mode grows the violating tile's sphere to its measured radius.
            if (holds_p) {
                EXPECT_LE(compare_distance(c.x.col(p), t.c, t.radius), 0);
            }
        }
        EXPECT_EQ(big, 1);
    }
}

TEST(FixdecTileLayout, InvalidPositionsAreReportedLowestFirst)
{
    SyntheticConfiguration c = flat_sheet(20);
    c.x.col(211).x() = std::numeric_limits<double>::quiet_NaN();
    c.x.col(57).y() = std::numeric_limits<double>::infinity();
    TileLayout layout(2);
    layout.build(c.grid, c.neighbour_rings);
    measure_all(layout, c.x, scale_of(c, 2, true));
    EXPECT_EQ(layout.first_bad_particle(), 57u);  // the centre of its tile (17, 2)
    // A member that is not a centre, alone; then a bad centre with a lower bad member in its tile.
    SyntheticConfiguration member_only = flat_sheet(20);
    member_only.x.col(211).x() = std::numeric_limits<double>::quiet_NaN();
    measure_all(layout, member_only.x, scale_of(member_only, 2, true));
    EXPECT_EQ(layout.first_bad_particle(), 211u);
    c.x.col(15).z() = -std::numeric_limits<double>::infinity();  // (15, 0), in the tile of 57
    measure_all(layout, c.x, scale_of(c, 2, true));
    EXPECT_EQ(layout.first_bad_particle(), 15u);
}

TEST(FixdecTileLayout, TilesFarLargerThanTheContactDistanceAreWide)
{
    SyntheticConfiguration c = crumpled_ball(20, 1);
    TileLayout layout(2);
    layout.build(c.grid, c.neighbour_rings);
    const double r = c.thickness * 1e-13;  // tile radii above 2^40 r
    measure_all(layout, c.x, TileScale{r, 1.0 / r, 2 * c.max_spring_length, true});
    for (const Tile& t : layout.tiles()) {
        EXPECT_TRUE(t.wide);
        EXPECT_TRUE(t.self_test);
    }
}

// Row u of a shape's lanes holds exactly the later slots farther apart than the rings.
TEST(FixdecTileLayout, SelfPairLanesAreTheLaterNonNeighbourSlots)
{
    for (int rings : {1, 2, 3})
        for (const auto& [nx, ny] : {std::pair{9, 9}, {12, 7}}) {
            const GridTopology grid{nx, ny};
            TileLayout layout(4);
            layout.build(grid, rings);
            for (const Tile& t : layout.tiles()) {
                const TileShape& shape = layout.shape(t);
                const std::uint32_t groups = (t.count + 3) / 4;
                bool any = false;
                for (std::uint32_t u = 0; u < t.count; ++u)
                    for (std::uint32_t v = 0; v < 4 * groups; ++v) {
                        const bool bit = (shape.lanes[u * groups + v / 4] >> (v % 4)) & 1u;
                        const bool want =
                            v > u && v < t.count &&
                            grid.chebyshev(layout.particle(t.slot + u), layout.particle(t.slot + v)) > rings;
                        EXPECT_EQ(bit, want) << "rings " << rings << " slots " << u << ", " << v;
                        any = any || want;
                    }
                EXPECT_EQ(shape.has_pairs, any);
            }
        }
}

}  // namespace
}  // namespace fixdec
