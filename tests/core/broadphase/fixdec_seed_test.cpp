// The seed-style FixDeC baseline: its statistics, and the miss its fixed spheres allow when
// strain limiting fails (which the engineered backend does not).
#include "broadphase_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace fixdec {
namespace {

using test::input_of;
using test::run_backend;

// Moves particle `p` onto particle `q` (far apart on the grid): p's springs stretch far beyond
// SL_max and (p, q) becomes a contact.
SyntheticConfiguration stretched(SyntheticConfiguration c, std::uint32_t p, std::uint32_t q)
{
    c.x.col(p) = c.x.col(q) + Vec3(0.1 * c.thickness, 0.0, 0.0);
    return c;
}

TEST(FixdecSeed, BoundViolationIsReportedAndCanHideAContact)
{
    // The seed's fixed spheres have no remedy: p was moved onto q, far outside its own cluster's
    // sphere, and the clusters of p and q do not touch, so the seed backend misses (p, q).
    const SyntheticConfiguration base = accordion_fold(32, 8, 0.6);
    const std::uint32_t p = base.grid.index(5, 1), q = base.grid.index(26, 30);
    const SyntheticConfiguration c = stretched(base, p, q);
    const BroadphaseInput in = input_of(c);
    BroadphaseConfig config;
    config.backend = BroadphaseBackend::fixdec_seed;
    const auto got = run_backend(config, in);
    EXPECT_GT(got.stats.bound_violations, 0u);
    EXPECT_FALSE(std::binary_search(got.contacts.begin(), got.contacts.end(), make_pair_canonical(p, q)));
    EXPECT_EQ(run_backend(config, input_of(base)).stats.bound_violations, 0u);
    EXPECT_TRUE(run_backend(config, input_of(base)).contacts ==
                run_backend(BroadphaseBackend::brute, input_of(base)).contacts);
}

TEST(FixdecSeed, StatisticsDescribeTheClusters)
{
    const SyntheticConfiguration c = accordion_fold(30, 8, 0.6);
    for (int k : {1, 2, 3}) {
        BroadphaseConfig config;
        config.backend = BroadphaseBackend::fixdec_seed;
        config.k = k;
        const auto got = run_backend(config, input_of(c));
        const int w = 2 * k + 1;
        EXPECT_EQ(got.stats.clusters, static_cast<std::uint64_t>(((30 + w - 1) / w) * ((30 + w - 1) / w)));
        EXPECT_EQ(got.stats.border_clusters, got.stats.clusters);  // a folded sheet: every sphere meets another
        EXPECT_EQ(got.stats.noise_points, 0u);
        EXPECT_TRUE(got.contacts == run_backend(BroadphaseBackend::brute, input_of(c)).contacts) << "k = " << k;
    }
}

// A stride above 2k + 1 left the particles between the patches in no cluster: 252 of 672 contacts
// missed with 0 bound violations. It is refused, naming the limit; 2k + 1 itself is the tiling.
TEST(FixdecSeed, StrideAboveTwoKPlusOneIsRefused)
{
    const SyntheticConfiguration c = accordion_fold(30, 8, 0.6);
    for (int k : {1, 2, 3}) {
        BroadphaseConfig config;
        config.backend = BroadphaseBackend::fixdec_seed;
        config.k = k;
        config.centroid_stride = 2 * k + 2;
        try {
            make_broadphase(config);
            ADD_FAILURE() << "stride " << config.centroid_stride << " accepted with k = " << k;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("2k + 1 = " + std::to_string(2 * k + 1)), std::string::npos)
                << e.what();
        }
        config.centroid_stride = 2 * k + 1;
        const auto got = run_backend(config, input_of(c));
        EXPECT_EQ(got.stats.noise_points, 0u);
        EXPECT_TRUE(got.contacts == run_backend(BroadphaseBackend::brute, input_of(c)).contacts) << "k = " << k;
    }
}

// Two clusters whose centroids are exactly 2R apart, with r = 2^-60: |ca - cb| = 2 < 2R + r
// exactly, so their spheres touch, but 2R + r rounds to 2 in doubles. The test rounds outward.
TEST(FixdecSeed, SphereReachIsRoundedOutward)
{
    GridTopology g;
    g.nx = 6;
    g.ny = 3;
    Positions x(3, g.size());
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) x.col(g.index(i, j)) = Vec3(i < 3 ? 0.0 : 2.0, 0.0, 0.0);
    BroadphaseInput in;
    in.x = &x;
    in.grid = g;
    in.thickness = 0x1p-60;
    in.neighbour_rings = 1;
    in.max_spring_length = 1.0;  // R = k * SL_max = 1
    ASSERT_EQ(2.0 * 1.0 + in.thickness, 2.0) << "2R + r must round down for this test";
    BroadphaseConfig config;
    config.backend = BroadphaseBackend::fixdec_seed;
    config.k = 1;
    const auto got = run_backend(config, in);
    EXPECT_EQ(got.stats.clusters, 2u);
    EXPECT_EQ(got.stats.border_clusters, 2u) << "spheres touching within r were judged apart";
    EXPECT_EQ(got.stats.bound_violations, 0u);
}

}  // namespace
}  // namespace fixdec
