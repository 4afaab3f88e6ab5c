// One test generator for every broad phase (ipc-toolkit's brute_force_comparison habit): each
// test runs on every registered backend and must return exactly brute force's pair vector.
#include "broadphase_test_support.hpp"

#include "core/cloth/synthetic_configurations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fixdec {
namespace {

using test::expect_well_formed;
using test::first_difference;
using test::input_of;
using test::run_backend;

class BroadphaseComparison : public ::testing::TestWithParam<BroadphaseBackend> {
protected:
    // Runs the backend under test three times on the same broad phase object (the later calls
    // reuse every buffer) and brute force once; all must agree pair for pair. The first object
    // has fixdec's near-list reuse off (skin 0), so both its calls are full passes with the same
    // statistics; a second object with the default configuration (reuse on: its second call
    // answers from the near list) must give the same pairs on both calls too.
    test::RunResult compare_with_brute(const BroadphaseInput& in, const std::string& what)
    {
        const test::RunResult want = run_backend(BroadphaseBackend::brute, in);
        BroadphaseConfig config;
        config.backend = GetParam();
        config.skin = 0.0;
        auto backend = make_broadphase(config);
        test::RunResult got;
        backend->find_contacts(in, got.contacts, got.stats);
        expect_well_formed(got, in, what);
        EXPECT_TRUE(got.contacts == want.contacts) << what << ": " << first_difference(got.contacts, want.contacts);
        // fixdec may change its tile size after the first call (a dense configuration): the
        // second and third calls use the same size.
        test::RunResult again, third;
        backend->find_contacts(in, again.contacts, again.stats);
        EXPECT_TRUE(again.contacts == got.contacts) << what << ": second call differs";
        backend->find_contacts(in, third.contacts, third.stats);
        EXPECT_TRUE(third.contacts == got.contacts) << what << ": third call differs";
        EXPECT_EQ(third.stats.candidates, again.stats.candidates) << what;
        EXPECT_EQ(third.stats.clusters, again.stats.clusters) << what;

        BroadphaseConfig defaults;
        defaults.backend = GetParam();
        auto reusing = make_broadphase(defaults);
        for (int call = 0; call < 3; ++call) {
            test::RunResult r;
            reusing->find_contacts(in, r.contacts, r.stats);
            expect_well_formed(r, in, what);
            EXPECT_TRUE(r.contacts == want.contacts) << what << " (default configuration, call " << call
                                                     << "): " << first_difference(r.contacts, want.contacts);
        }
        return got;
    }
};

// Positions of an nx x ny grid placed uniformly at random in a box, with the spring bound set to
// the longest actual structural/shear spring so FixDeC's bound holds.
SyntheticConfiguration random_cloud(int nx, int ny, double box, std::uint64_t seed)
{
    SyntheticConfiguration c;
    c.name = "random";
    c.grid = GridTopology{nx, ny};
    c.h = 0.01;
    c.thickness = 0.005;
    c.neighbour_rings = 2;
    c.x.resize(3, static_cast<Eigen::Index>(c.grid.size()));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, box);
    for (Eigen::Index p = 0; p < c.x.cols(); ++p) c.x.col(p) = Vec3(u(rng), u(rng), u(rng));
    c.max_spring_length = max_structural_shear_spring(c.x, c.grid);
    return c;
}

// Two layers of an n x n sheet on a binary grid (spacing 2^-6, r = 2^-7): rows t and n-1-t are
// straight above each other, `gap` apart.
SyntheticConfiguration two_layer_fold(int n, double gap)
{
    SyntheticConfiguration c;
    c.name = "two-layer";
    c.grid = GridTopology{n, n};
    c.h = 0x1p-6;
    c.thickness = 0x1p-7;
    c.neighbour_rings = 2;
    c.x.resize(3, static_cast<Eigen::Index>(c.grid.size()));
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const bool upper = j >= n / 2;
            const int along = upper ? n - 1 - j : j;
            c.x.col(c.grid.index(i, j)) = Vec3(i * c.h, along * c.h, upper ? gap : 0.0);
        }
    c.max_spring_length = std::max(max_structural_shear_spring(c.x, c.grid), 1.1 * std::sqrt(2.0) * c.h);
    return c;
}

TEST_P(BroadphaseComparison, AccordionFolds)
{
    for (int n : {16, 24, 32, 48})
        for (int layers : {4, 8}) {
            const SyntheticConfiguration c = accordion_fold(n, layers, 0.6);
            const auto got = compare_with_brute(input_of(c), "accordion n=" + std::to_string(n));
            EXPECT_FALSE(got.contacts.empty());
        }
}

TEST_P(BroadphaseComparison, CrumpledBalls)
{
    for (int n : {16, 24, 32, 48})
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            const SyntheticConfiguration c = crumpled_ball(n, seed);
            const auto got =
                compare_with_brute(input_of(c), "crumpled n=" + std::to_string(n) + " seed=" + std::to_string(seed));
            EXPECT_FALSE(got.contacts.empty());
        }
}

TEST_P(BroadphaseComparison, RandomPointClouds)
{
    for (std::uint64_t seed : {11u, 12u, 13u, 14u}) {
        // Dense (many contacts per particle) and sparse clouds, square and elongated grids.
        compare_with_brute(input_of(random_cloud(20, 20, 0.05, seed)), "dense cloud " + std::to_string(seed));
        compare_with_brute(input_of(random_cloud(30, 7, 0.2, seed)), "sparse cloud " + std::to_string(seed));
    }
}

TEST_P(BroadphaseComparison, AllCoincidentPoints)
{
    SyntheticConfiguration c = flat_sheet(12);
    c.x.colwise() = Vec3(0.3, -0.2, 0.1);
    c.max_spring_length = 0.0;
    const BroadphaseInput in = input_of(c);
    const auto got = compare_with_brute(in, "coincident");
    // Every non-neighbour pair is at distance 0 < r.
    EXPECT_EQ(got.contacts.size(), count_non_neighbour_pairs(c.grid, c.neighbour_rings));
}

TEST_P(BroadphaseComparison, FlatSheetHasNoContacts)
{
    const SyntheticConfiguration c = flat_sheet(32);
    const auto got = compare_with_brute(input_of(c), "flat");
    EXPECT_TRUE(got.contacts.empty());
}

TEST_P(BroadphaseComparison, PairsExactlyAtTheThicknessAreNotContacts)
{
    const int n = 12;
    const SyntheticConfiguration at_r = two_layer_fold(n, 0x1p-7);
    EXPECT_TRUE(compare_with_brute(input_of(at_r), "gap = r").contacts.empty());

    const SyntheticConfiguration below = two_layer_fold(n, 0x1p-7 * (1.0 - 0x1p-40));
    const auto got = compare_with_brute(input_of(below), "gap = r (1 - 2^-40)");
    // Independently: row t pairs with row n-1-t of the other layer (n per row pair), a contact
    // when the rows are more than two apart.
    std::size_t expected = 0;
    for (int t = 0; t < n / 2; ++t)
        if ((n - 1 - t) - t > 2) expected += n;
    EXPECT_EQ(got.contacts.size(), expected);
}

TEST_P(BroadphaseComparison, BinaryGridTranslationGivesTheSameContacts)
{
    // Crumpled positions rounded to multiples of 2^-20 (and r too); adding 2^13 to every
    // coordinate is then exact, so the true contact set cannot change.
    for (std::uint64_t seed : {4u, 5u}) {
        SyntheticConfiguration c = crumpled_ball(32, seed);
        c.x = (c.x.array() * 0x1p+20).round() * 0x1p-20;
        c.thickness = std::round(c.thickness * 0x1p+20) * 0x1p-20;
        c.max_spring_length = std::ceil(max_structural_shear_spring(c.x, c.grid) * 0x1p+20) * 0x1p-20;
        const auto base = compare_with_brute(input_of(c), "binary grid");
        SyntheticConfiguration moved = c;
        moved.x.array() += 0x1p+13;
        ASSERT_TRUE(((moved.x.array() - 0x1p+13) == c.x.array()).all()) << "translation not exact";
        const auto shifted = compare_with_brute(input_of(moved), "translated by 2^13");
        EXPECT_TRUE(shifted.contacts == base.contacts) << first_difference(shifted.contacts, base.contacts);
        EXPECT_FALSE(base.contacts.empty());
    }
}

TEST_P(BroadphaseComparison, OtherNeighbourRings)
{
    // rings = 0 excludes only the particle itself, so grid neighbours can be contacts too.
    for (int rings : {0, 1, 4, 7}) {
        SyntheticConfiguration c = crumpled_ball(24, 17);
        c.neighbour_rings = rings;
        const auto got = compare_with_brute(input_of(c), "rings=" + std::to_string(rings));
        EXPECT_FALSE(got.contacts.empty());
    }
}

TEST_P(BroadphaseComparison, NonPositiveThicknessGivesNoContacts)
{
    SyntheticConfiguration c = flat_sheet(8);
    c.x.colwise() = Vec3(0.0, 0.0, 0.0);
    for (double r : {0.0, -1.0}) {
        c.thickness = r;
        const auto got = run_backend(GetParam(), input_of(c));
        EXPECT_TRUE(got.contacts.empty());
        EXPECT_EQ(got.stats.candidates, 0u);
    }
}

TEST_P(BroadphaseComparison, DegenerateGrids)
{
    for (auto [nx, ny] : {std::pair{0, 0}, {1, 1}, {1, 40}, {40, 1}, {2, 17}}) {
        SyntheticConfiguration c;
        c.grid = GridTopology{nx, ny};
        c.x = Positions::Zero(3, static_cast<Eigen::Index>(c.grid.size()));  // all coincident
        c.thickness = 0.005;
        c.max_spring_length = 0.0;
        const auto got = compare_with_brute(input_of(c), std::to_string(nx) + " x " + std::to_string(ny));
        EXPECT_EQ(got.contacts.size(), count_non_neighbour_pairs(c.grid, 2));
    }
}

TEST_P(BroadphaseComparison, MalformedInputThrowsInputError)
{
    const SyntheticConfiguration good = flat_sheet(6);
    auto expect_rejected = [&](BroadphaseInput in, const char* what) {
        EXPECT_THROW(run_backend(GetParam(), in), InputError) << what;
    };
    BroadphaseInput in = input_of(good);
    in.x = nullptr;
    expect_rejected(in, "no positions");
    in = input_of(good);
    in.grid.nx = 5;
    expect_rejected(in, "size mismatch");
    in = input_of(good);
    in.neighbour_rings = -1;
    expect_rejected(in, "negative rings");
    in = input_of(good);
    in.thickness = std::nan("");
    expect_rejected(in, "NaN thickness");
    in = input_of(good);
    in.thickness = INFINITY;
    expect_rejected(in, "infinite thickness");
    SyntheticConfiguration bad = good;
    bad.x(1, 7) = std::nan("");
    expect_rejected(input_of(bad), "NaN position");
    bad = good;
    bad.x(2, 3) = -INFINITY;
    expect_rejected(input_of(bad), "infinite position");
    bad = good;
    bad.x(0, 0) = 1e200;
    expect_rejected(input_of(bad), "position out of range");
}

TEST_P(BroadphaseComparison, CandidatesCountPairTests)
{
    const SyntheticConfiguration c = crumpled_ball(24, 9);
    const BroadphaseInput in = input_of(c);
    const auto got = run_backend(GetParam(), in);
    EXPECT_GE(got.stats.candidates, got.contacts.size());
    if (GetParam() == BroadphaseBackend::brute) {
        EXPECT_EQ(got.stats.candidates, count_non_neighbour_pairs(c.grid, c.neighbour_rings));
    } else if (GetParam() != BroadphaseBackend::dbscan && GetParam() != BroadphaseBackend::fixdec_seed) {
        // A spatial cull tests far fewer pairs than brute force on a spread-out sheet.
        EXPECT_LT(got.stats.candidates, count_non_neighbour_pairs(c.grid, c.neighbour_rings) / 4);
    }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, BroadphaseComparison, ::testing::ValuesIn(test::every_backend()),
                         test::backend_param_name);

}  // namespace
}  // namespace fixdec
