// The engineered FixDeC: configurations, the bound check, tight mode's soundness when strain
// limiting fails, threads, and buffer reuse across sizes.
#include "broadphase_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace fixdec {
namespace {

using test::expect_well_formed;
using test::first_difference;
using test::input_of;
using test::run_backend;

BroadphaseConfig fixdec_config(int k, const char* mode, int threads = 1)
{
    BroadphaseConfig c;
    c.backend = "fixdec";
    c.k = k;
    c.radius_mode = mode;
    c.threads = threads;
    return c;
}

// Moves particle `p` onto particle `q` (far apart on the grid): p's springs stretch far beyond
// SL_max, p leaves its tile's fixed sphere, and (p, q) becomes a contact.
SyntheticConfiguration stretched(SyntheticConfiguration c, std::uint32_t p, std::uint32_t q)
{
    c.x.col(p) = c.x.col(q) + Vec3(0.1 * c.thickness, 0.0, 0.0);
    return c;
}

TEST(Fixdec, EveryTileSizeAndRadiusModeMatchesBruteForce)
{
    for (const SyntheticConfiguration& c : {crumpled_ball(40, 21), accordion_fold(40, 8, 0.6), accordion_fold(37, 5, 0.6)}) {
        const BroadphaseInput in = input_of(c);
        const auto want = run_backend("brute", in);
        for (int k : {1, 2, 3, 4})
            for (const char* mode : {"tight", "fixed"}) {
                const auto got = run_backend(fixdec_config(k, mode), in);
                const std::string what = c.name + " k=" + std::to_string(k) + " " + mode;
                expect_well_formed(got, in, what);
                EXPECT_TRUE(got.contacts == want.contacts) << what << ": " << first_difference(got.contacts, want.contacts);
                EXPECT_EQ(got.stats.bound_violations, 0u) << what;
                const int w = 2 * k + 1;
                EXPECT_EQ(got.stats.clusters, static_cast<std::uint64_t>(((c.grid.nx + w - 1) / w) * ((c.grid.ny + w - 1) / w)));
                EXPECT_LE(got.stats.border_clusters, got.stats.clusters);
            }
    }
}

TEST(Fixdec, TileFoldedOntoItselfFindsItsOwnContacts)
{
    // Every row folded between columns 2 and 3: column 4 lies 0.3 h above column 1 and column 5
    // above column 0, so with 5 x 5 tiles the pairs (1, 4) are inside one tile.
    SyntheticConfiguration c = flat_sheet(15);
    for (int j = 0; j < 15; ++j)
        for (int i = 0; i < 15; ++i)
            c.x.col(c.grid.index(i, j)) = Vec3((i <= 2 ? i : 5 - i) * c.h, j * c.h, i <= 2 ? 0.0 : 0.3 * c.h);
    c.max_spring_length = std::max(c.max_spring_length, max_structural_shear_spring(c.x, c.grid));
    const BroadphaseInput in = input_of(c);
    const auto want = run_backend("brute", in);
    ASSERT_TRUE(std::binary_search(want.contacts.begin(), want.contacts.end(),
                                   make_pair_canonical(c.grid.index(1, 7), c.grid.index(4, 7))));
    for (int k : {1, 2, 3})
        for (const char* mode : {"tight", "fixed"}) {
            const auto got = run_backend(fixdec_config(k, mode), in);
            EXPECT_TRUE(got.contacts == want.contacts) << "k=" << k << " " << mode << ": " << first_difference(got.contacts, want.contacts);
        }
}

TEST(Fixdec, TightRadiusTestsNoMorePairsThanFixed)
{
    const SyntheticConfiguration c = crumpled_ball(48, 3);
    const auto tight = run_backend(fixdec_config(2, "tight"), input_of(c));
    const auto fixed = run_backend(fixdec_config(2, "fixed"), input_of(c));
    EXPECT_TRUE(tight.contacts == fixed.contacts);
    // The compressed crumple's springs are far shorter than SL_max: measured spheres are smaller.
    EXPECT_LT(tight.stats.candidates, fixed.stats.candidates);
}

TEST(Fixdec, BoundViolationIsReportedAndBothModesStayExact)
{
    const SyntheticConfiguration base = accordion_fold(32, 8, 0.6);
    const SyntheticConfiguration c = stretched(base, base.grid.index(5, 1), base.grid.index(26, 30));
    ASSERT_GT(max_structural_shear_spring(c.x, c.grid), c.max_spring_length);
    const BroadphaseInput in = input_of(c);
    const auto want = run_backend("brute", in);
    ASSERT_TRUE(std::binary_search(want.contacts.begin(), want.contacts.end(),
                                   make_pair_canonical(base.grid.index(5, 1), base.grid.index(26, 30))));
    for (const char* mode : {"tight", "fixed"})
        for (int k : {1, 2}) {
            const auto got = run_backend(fixdec_config(k, mode), in);
            EXPECT_GT(got.stats.bound_violations, 0u) << mode << " k=" << k;
            EXPECT_TRUE(got.contacts == want.contacts) << mode << " k=" << k << ": " << first_difference(got.contacts, want.contacts);
        }
    // Unstretched, no violation is reported.
    EXPECT_EQ(run_backend(fixdec_config(2, "fixed"), input_of(base)).stats.bound_violations, 0u);
}

TEST(Fixdec, TightModeIsExactWithoutAnySpringBound)
{
    // SL_max = 0 makes every member a violation; the measured radii still cover every member.
    SyntheticConfiguration c = crumpled_ball(32, 8);
    c.max_spring_length = 0.0;
    const BroadphaseInput in = input_of(c);
    const auto got = run_backend(fixdec_config(2, "tight"), in);
    EXPECT_GT(got.stats.bound_violations, 0u);
    EXPECT_TRUE(got.contacts == run_backend("brute", in).contacts);
}

TEST(Fixdec, RejectsInvalidSpringBound)
{
    SyntheticConfiguration c = flat_sheet(8);
    for (double bad : {-1.0, std::nan(""), static_cast<double>(INFINITY)}) {
        c.max_spring_length = bad;
        EXPECT_THROW(run_backend("fixdec", input_of(c)), InputError) << bad;
        EXPECT_THROW(run_backend("fixdec-seed", input_of(c)), InputError) << bad;
    }
}

TEST(Fixdec, ThreadsGiveTheSameResultAndStatistics)
{
    for (const SyntheticConfiguration& c : {crumpled_ball(64, 2), accordion_fold(64)}) {
        const BroadphaseInput in = input_of(c);
        const auto one = run_backend(fixdec_config(2, "tight", 1), in);
        for (int threads : {2, 3}) {
            auto backend = make_broadphase(fixdec_config(2, "tight", threads));
            for (int call = 0; call < 3; ++call) {
                test::RunResult got;
                backend->find_contacts(in, got.contacts, got.stats);
                EXPECT_TRUE(got.contacts == one.contacts) << c.name << " threads=" << threads << " call " << call;
                EXPECT_EQ(got.stats.candidates, one.stats.candidates);
                EXPECT_EQ(got.stats.border_clusters, one.stats.border_clusters);
                EXPECT_EQ(got.stats.noise_points, one.stats.noise_points);
            }
        }
    }
}

TEST(Fixdec, OneObjectServesInputsOfChangingSize)
{
    auto backend = make_broadphase(fixdec_config(2, "tight"));
    for (int n : {40, 16, 33, 7, 40}) {
        const SyntheticConfiguration c = crumpled_ball(n, 4);
        test::RunResult got;
        backend->find_contacts(input_of(c), got.contacts, got.stats);
        EXPECT_TRUE(got.contacts == run_backend("brute", input_of(c)).contacts) << "n = " << n;
    }
}

TEST(Fixdec, WideTilesFallBackToDoublePrecision)
{
    // One particle thrown 2^45 r away: its tile's float coordinates would be too coarse, so that
    // tile's pairs run in double; the result is still exact and the throw is a violation.
    SyntheticConfiguration c = crumpled_ball(24, 6);
    c.x.col(100) += Vec3(0x1p+45 * c.thickness, 0.0, 0.0);
    c.x.col(101) = c.x.col(100);  // a neighbour follows, so it is no contact with it...
    c.x.col(400) = c.x.col(100);  // ...but a far particle is
    const BroadphaseInput in = input_of(c);
    const auto want = run_backend("brute", in);
    ASSERT_TRUE(std::binary_search(want.contacts.begin(), want.contacts.end(), ParticlePair{100, 400}));
    for (const char* mode : {"tight", "fixed"}) {
        const auto got = run_backend(fixdec_config(2, mode), in);
        EXPECT_TRUE(got.contacts == want.contacts) << mode << ": " << first_difference(got.contacts, want.contacts);
        EXPECT_GT(got.stats.bound_violations, 0u);
    }
}

} // namespace
} // namespace fixdec
