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

// Near-list reuse off unless asked for: most tests here look at the tile pass itself.
BroadphaseConfig fixdec_config(int k, const char* mode, int threads = 1, double skin = 0.0)
{
    BroadphaseConfig c;
    c.backend = BroadphaseBackend::fixdec;
    c.k = k;
    c.radius_mode = *enum_from_name<RadiusMode>(mode);
    c.threads = threads;
    c.skin = skin;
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
    for (const SyntheticConfiguration& c :
         {crumpled_ball(40, 21), accordion_fold(40, 8, 0.6), accordion_fold(37, 5, 0.6)}) {
        const BroadphaseInput in = input_of(c);
        const auto want = run_backend(BroadphaseBackend::brute, in);
        for (int k : {1, 2, 3, 4})
            for (const char* mode : {"tight", "fixed"}) {
                const auto got = run_backend(fixdec_config(k, mode), in);
                const std::string what = c.name + " k=" + std::to_string(k) + " " + mode;
                expect_well_formed(got, in, what);
                EXPECT_TRUE(got.contacts == want.contacts)
                    << what << ": " << first_difference(got.contacts, want.contacts);
                EXPECT_EQ(got.stats.bound_violations, 0u) << what;
                const int w = 2 * k + 1;
                EXPECT_EQ(got.stats.clusters,
                          static_cast<std::uint64_t>(((c.grid.nx + w - 1) / w) * ((c.grid.ny + w - 1) / w)));
                EXPECT_LE(got.stats.border_clusters, got.stats.clusters);
            }
    }
}

// The cull's tightness, the bound: the float pair tests of a tile pass stay within 3x the
// true contacts on the benchmark's configurations (at 64 x 64 here, several seeds of the crumple),
// and k = 1 and 3 stay within it too. The previous kernel (blocks of four members, a folded
// tile's whole pair list) measured 3.9x-27.5x here and failed all fifteen.
TEST(Fixdec, PairTestsStayWithinThreeTimesTheContacts)
{
    std::vector<SyntheticConfiguration> configs = {accordion_fold(64), accordion_fold(48, 5, 0.6)};
    for (std::uint64_t seed : {1u, 2u, 3u}) configs.push_back(crumpled_ball(64, seed));
    for (const SyntheticConfiguration& c : configs) {
        const BroadphaseInput in = input_of(c);
        for (int k : {1, 2, 3}) {
            const auto got = run_backend(fixdec_config(k, "tight"), in);
            const std::string what = c.name + " k=" + std::to_string(k);
            ASSERT_GT(got.contacts.size(), 1000u) << what << ": the configuration should be dense in contacts";
            EXPECT_LE(got.stats.candidates, 3 * got.contacts.size()) << what;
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
    const auto want = run_backend(BroadphaseBackend::brute, in);
    ASSERT_TRUE(std::binary_search(want.contacts.begin(), want.contacts.end(),
                                   make_pair_canonical(c.grid.index(1, 7), c.grid.index(4, 7))));
    for (int k : {1, 2, 3})
        for (const char* mode : {"tight", "fixed"}) {
            const auto got = run_backend(fixdec_config(k, mode), in);
            EXPECT_TRUE(got.contacts == want.contacts)
                << "k=" << k << " " << mode << ": " << first_difference(got.contacts, want.contacts);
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
    const auto want = run_backend(BroadphaseBackend::brute, in);
    ASSERT_TRUE(std::binary_search(want.contacts.begin(), want.contacts.end(),
                                   make_pair_canonical(base.grid.index(5, 1), base.grid.index(26, 30))));
    for (const char* mode : {"tight", "fixed"})
        for (int k : {1, 2}) {
            const auto got = run_backend(fixdec_config(k, mode), in);
            EXPECT_GT(got.stats.bound_violations, 0u) << mode << " k=" << k;
            EXPECT_TRUE(got.contacts == want.contacts)
                << mode << " k=" << k << ": " << first_difference(got.contacts, want.contacts);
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
    EXPECT_TRUE(got.contacts == run_backend(BroadphaseBackend::brute, in).contacts);
}

TEST(Fixdec, RejectsInvalidSpringBound)
{
    SyntheticConfiguration c = flat_sheet(8);
    for (double bad : {-1.0, std::nan(""), static_cast<double>(INFINITY)}) {
        c.max_spring_length = bad;
        EXPECT_THROW(run_backend(BroadphaseBackend::fixdec, input_of(c)), InputError) << bad;
        EXPECT_THROW(run_backend(BroadphaseBackend::fixdec_seed, input_of(c)), InputError) << bad;
    }
}

TEST(Fixdec, ThreadsGiveTheSameResultAndStatistics)
{
    // 128: enough tile pairs that both workers find contacts (their sorted lists are merged).
    for (const SyntheticConfiguration& c : {crumpled_ball(64, 2), accordion_fold(64), crumpled_ball(128, 1)}) {
        const BroadphaseInput in = input_of(c);
        for (int threads : {2, 3}) {
            // Call by call against one thread: the tile size may change after the first call
            // (the crumpled ball is dense), the same way for both.
            auto single = make_broadphase(fixdec_config(2, "tight", 1));
            auto backend = make_broadphase(fixdec_config(2, "tight", threads));
            for (int call = 0; call < 3; ++call) {
                test::RunResult one, got;
                single->find_contacts(in, one.contacts, one.stats);
                backend->find_contacts(in, got.contacts, got.stats);
                EXPECT_EQ(got.stats.clusters, one.stats.clusters);
                EXPECT_TRUE(got.contacts == one.contacts) << c.name << " threads=" << threads << " call " << call;
                EXPECT_EQ(got.stats.candidates, one.stats.candidates);
                EXPECT_EQ(got.stats.border_clusters, one.stats.border_clusters);
                EXPECT_EQ(got.stats.noise_points, one.stats.noise_points);
            }
        }
    }
}

std::uint64_t tiles_of(const SyntheticConfiguration& c, int k)
{
    const int w = 2 * k + 1;
    return static_cast<std::uint64_t>(((c.grid.nx + w - 1) / w) * ((c.grid.ny + w - 1) / w));
}

// The tile size follows the contact density of the previous call: (2k+1)-tiles after a dilute
// call, (2 dense_k + 1)-tiles after a dense one (more than 1.2 contacts per particle), back after
// one below 0.95. Every call is exact, at either size and across the switches.
TEST(Fixdec, DenseClothSwitchesToLargerTilesAndBack)
{
    const SyntheticConfiguration dense = crumpled_ball(64, 2), dilute = accordion_fold(64);
    const BroadphaseInput in_dense = input_of(dense), in_dilute = input_of(dilute);
    const auto want_dense = run_backend(BroadphaseBackend::brute, in_dense),
               want_dilute = run_backend(BroadphaseBackend::brute, in_dilute);
    ASSERT_GT(want_dense.contacts.size(), 1.2 * dense.x.cols());
    ASSERT_LT(want_dilute.contacts.size(), 0.95 * dilute.x.cols());
    ASSERT_EQ(tiles_of(dense, 2), tiles_of(dilute, 2));
    for (double skin : {0.0, 0.25}) {
        auto backend = make_broadphase(fixdec_config(2, "tight", 1, skin));
        struct Call {
            bool dense;
            int k;  // the tile size this call must use
        };
        const Call calls[] = {{false, 2}, {true, 2},  {true, 4}, {true, 4}, {false, 4},
                              {false, 2}, {false, 2}, {true, 2}, {true, 4}};
        int n = 0;
        for (const Call& call : calls) {
            test::RunResult got;
            backend->find_contacts(call.dense ? in_dense : in_dilute, got.contacts, got.stats);
            const auto& want = call.dense ? want_dense : want_dilute;
            const std::string what = "skin " + std::to_string(skin) + " call " + std::to_string(n++);
            EXPECT_TRUE(got.contacts == want.contacts) << what << ": " << first_difference(got.contacts, want.contacts);
            EXPECT_EQ(got.stats.clusters, tiles_of(call.dense ? dense : dilute, call.k)) << what;
        }
    }
    // Between the thresholds (0.95 to 1.2 per particle) the size stays as it is: the
    // crumpled ball with its last 22 rows moved far away as a flat sheet (those rows' springs break,
    // which tight mode's result does not depend on).
    SyntheticConfiguration between = dense;
    const SyntheticConfiguration flat = flat_sheet(64);
    for (int j = 42; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            const std::uint32_t p = between.grid.index(i, j);
            between.x.col(p) = flat.x.col(p) + Vec3(0.0, 0.0, 10.0);
        }
    const BroadphaseInput in_between = input_of(between);
    const auto want_between = run_backend(BroadphaseBackend::brute, in_between);
    ASSERT_GT(want_between.contacts.size(), 0.95 * between.x.cols());
    ASSERT_LT(want_between.contacts.size(), 1.2 * between.x.cols());
    {
        auto backend = make_broadphase(fixdec_config(2, "tight"));
        // (input, tile size of this call): dilute, between (stays at 2), dense, between (now at
        // 4, stays at 4), dilute (still 4), dilute (back to 2).
        const std::pair<const BroadphaseInput*, int> calls[] = {{&in_dilute, 2}, {&in_between, 2}, {&in_between, 2},
                                                                {&in_dense, 2},  {&in_between, 4}, {&in_between, 4},
                                                                {&in_dilute, 4}, {&in_dilute, 2}};
        int n = 0;
        for (const auto& [in, k] : calls) {
            test::RunResult got;
            backend->find_contacts(*in, got.contacts, got.stats);
            const auto& want = in == &in_dense ? want_dense : in == &in_dilute ? want_dilute : want_between;
            EXPECT_TRUE(got.contacts == want.contacts)
                << "call " << n << ": " << first_difference(got.contacts, want.contacts);
            EXPECT_EQ(got.stats.clusters, tiles_of(dense, k)) << "call " << n;
            ++n;
        }
    }
    // dense_k = 0, or equal to k: one tile size whatever the density.
    for (int dense_k : {0, 2}) {
        BroadphaseConfig config = fixdec_config(2, "tight");
        config.dense_k = dense_k;
        auto backend = make_broadphase(config);
        for (int call = 0; call < 3; ++call) {
            test::RunResult got;
            backend->find_contacts(in_dense, got.contacts, got.stats);
            EXPECT_TRUE(got.contacts == want_dense.contacts) << "dense_k " << dense_k;
            EXPECT_EQ(got.stats.clusters, tiles_of(dense, 2)) << "dense_k " << dense_k << " call " << call;
        }
    }
}

TEST(Fixdec, DenseTileSizeOutsideItsRangeIsRejected)
{
    for (int dense_k : {-1, 17}) {
        BroadphaseConfig config = fixdec_config(2, "tight");
        config.dense_k = dense_k;
        EXPECT_THROW(make_broadphase(config), InputError) << dense_k;
    }
    for (int dense_k : {1, 16}) {
        BroadphaseConfig config = fixdec_config(2, "tight");
        config.dense_k = dense_k;
        EXPECT_NO_THROW(make_broadphase(config)) << dense_k;
    }
}

TEST(Fixdec, OneObjectServesInputsOfChangingSize)
{
    auto backend = make_broadphase(fixdec_config(2, "tight"));
    for (int n : {40, 16, 33, 7, 40}) {
        const SyntheticConfiguration c = crumpled_ball(n, 4);
        test::RunResult got;
        backend->find_contacts(input_of(c), got.contacts, got.stats);
        EXPECT_TRUE(got.contacts == run_backend(BroadphaseBackend::brute, input_of(c)).contacts) << "n = " << n;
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
    const auto want = run_backend(BroadphaseBackend::brute, in);
    ASSERT_TRUE(std::binary_search(want.contacts.begin(), want.contacts.end(), ParticlePair{100, 400}));
    for (const char* mode : {"tight", "fixed"}) {
        const auto got = run_backend(fixdec_config(2, mode), in);
        EXPECT_TRUE(got.contacts == want.contacts) << mode << ": " << first_difference(got.contacts, want.contacts);
        EXPECT_GT(got.stats.bound_violations, 0u);
    }
}

// Near-list reuse: a sequence of configurations moving by steps below, near and far beyond the
// skin (r * skin per particle). Every call must give exactly brute force's pairs; calls after a
// small step must be answered from the near list (fewer pair tests than a tile pass); after a
// large one the list must be rebuilt.
TEST(Fixdec, NearListReuseIsExactUnderMotion)
{
    const double skin = 0.125;
    for (int threads : {1, 2}) {
        SyntheticConfiguration c = crumpled_ball(48, 5);
        const double r = c.thickness;
        auto reusing = make_broadphase(fixdec_config(2, "tight", threads, skin));
        auto plain = make_broadphase(fixdec_config(2, "tight", threads, 0.0));
        std::uint64_t state = 12345;
        auto uniform = [&] {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            return static_cast<double>(state >> 11) * 0x1p-53 * 2.0 - 1.0;
        };
        // Per-step largest displacement as a fraction of the allowance r * skin.
        const double steps[] = {0.2, 0.2, 0.2, 0.2, 0.9, 3.0, 0.1, 0.5, 0.5, 0.5, 10.0, 0.3, 0.0, 1.0};
        int reused = 0, rebuilt = 0;
        for (std::size_t s = 0; s < std::size(steps); ++s) {
            const double step = steps[s] * r * skin / std::sqrt(3.0);
            for (Eigen::Index p = 0; p < c.x.cols(); ++p) c.x.col(p) += Vec3(uniform(), uniform(), uniform()) * step;
            const BroadphaseInput in = input_of(c);
            const auto want = run_backend(BroadphaseBackend::brute, in);
            test::RunResult got, full;
            reusing->find_contacts(in, got.contacts, got.stats);
            plain->find_contacts(in, full.contacts, full.stats);
            expect_well_formed(got, in, "step " + std::to_string(s));
            ASSERT_TRUE(got.contacts == want.contacts)
                << "threads " << threads << " step " << s << ": " << first_difference(got.contacts, want.contacts);
            EXPECT_EQ(got.stats.bound_violations, full.stats.bound_violations) << "step " << s;
            // A reuse call tests the kept pairs only; a rebuild runs a wider tile pass.
            if (got.stats.candidates < full.stats.candidates)
                ++reused;
            else
                ++rebuilt;
        }
        EXPECT_GE(reused, 5) << "threads " << threads;
        EXPECT_GE(rebuilt, 3) << "threads " << threads;
    }
}

// Motion far beyond the skin every call (as in a crumpling frame): after the first call (no
// motion known yet: a list is built) no wider pass is run, every call tests what a plain tile pass
// tests, and the contacts are brute force's.
TEST(Fixdec, FastMotionBuildsNoNearList)
{
    const double skin = 0.25;
    SyntheticConfiguration c = crumpled_ball(32, 2);
    const double r = c.thickness;
    auto reusing = make_broadphase(fixdec_config(2, "tight", 1, skin));
    auto plain = make_broadphase(fixdec_config(2, "tight", 1, 0.0));
    for (int call = 0; call < 8; ++call) {
        // Every particle moves 3 r * skin along x (one way, then back).
        if (call > 0)
            for (Eigen::Index p = 0; p < c.x.cols(); ++p) c.x(0, p) += (call % 2 ? 3.0 : -3.0) * r * skin;
        const BroadphaseInput in = input_of(c);
        test::RunResult got, full;
        reusing->find_contacts(in, got.contacts, got.stats);
        plain->find_contacts(in, full.contacts, full.stats);
        ASSERT_TRUE(got.contacts == run_backend(BroadphaseBackend::brute, in).contacts) << "call " << call;
        if (call == 0)
            EXPECT_GT(got.stats.candidates, full.stats.candidates);  // the wider pass of a new list
        else
            EXPECT_EQ(got.stats.candidates, full.stats.candidates) << "call " << call;
    }
}

// A particle moved onto a far one (a bound violation) between two calls: the reuse call must
// see the new contact (the displacement check rebuilds) and report the violation.
TEST(Fixdec, NearListRebuildsWhenAParticleJumps)
{
    SyntheticConfiguration c = accordion_fold(32, 4, 0.6);
    auto reusing = make_broadphase(fixdec_config(2, "fixed", 1, 0.25));
    test::RunResult first;
    reusing->find_contacts(input_of(c), first.contacts, first.stats);
    const SyntheticConfiguration moved = stretched(c, 5, 700);
    test::RunResult got;
    reusing->find_contacts(input_of(moved), got.contacts, got.stats);
    const auto want = run_backend(BroadphaseBackend::brute, input_of(moved));
    EXPECT_TRUE(got.contacts == want.contacts) << first_difference(got.contacts, want.contacts);
    EXPECT_GT(got.stats.bound_violations, 0u);
    EXPECT_NE(std::find(got.contacts.begin(), got.contacts.end(), ParticlePair{5, 700}), got.contacts.end());
}

TEST(Fixdec, SkinOutsideItsRangeIsRejected)
{
    for (double skin : {-0.1, 1.5, std::nan("")}) {
        BroadphaseConfig c = fixdec_config(2, "tight", 1, skin);
        EXPECT_THROW(make_broadphase(c), InputError) << skin;
    }
}

}  // namespace
}  // namespace fixdec
