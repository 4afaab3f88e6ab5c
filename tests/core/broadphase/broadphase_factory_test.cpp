#include "core/broadphase/broadphase.hpp"
#include "support/backend_params.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

namespace fixdec {
namespace {

TEST(BroadphaseFactory, EveryNamedBackendIsConstructedUnderItsName)
{
    const auto& names = broadphase_names();
    const std::vector<std::string> expected = {"brute",        "fixdec-seed", "fixdec", "dbscan",
                                               "spatial-hash", "grid",        "fcl",    "kdtree"};
    // The order is part of the interface: --help, error messages and the fuzzer's pick use it.
    EXPECT_EQ(names, expected);
    for (const BroadphaseBackend b : enum_values<BroadphaseBackend>()) {
        BroadphaseConfig config;
        config.backend = b;
        EXPECT_EQ(make_broadphase(config)->name(), name_of(b));
        EXPECT_EQ(parse_broadphase_backend(name_of(b)), b);
    }
}

TEST(BroadphaseFactory, UnknownBackendNamesTheValidOnes)
{
    // Exact names only: a near miss is as unknown as a made-up name.
    for (const char* bad : {"octree", "", "Fixdec", "fixdec_seed", "grid "}) {
        try {
            parse_broadphase_backend(bad);
            ADD_FAILURE() << "no exception for '" << bad << "'";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("unknown broadphase backend '" + std::string(bad) + "'"), std::string::npos) << what;
            EXPECT_NE(what.find("(valid: brute, fixdec-seed, fixdec, dbscan, spatial-hash, grid, fcl, kdtree)"),
                      std::string::npos)
                << what;
        }
    }
}

TEST(BroadphaseFactory, FixdecFamilyIsTheTwoFixdecBackends)
{
    for (const BroadphaseBackend b : enum_values<BroadphaseBackend>())
        EXPECT_EQ(is_fixdec_family(b), b == BroadphaseBackend::fixdec || b == BroadphaseBackend::fixdec_seed) << b;
}

TEST(BroadphaseFactory, BadBackendOptionsThrowInputError)
{
    auto rejected = [](BroadphaseConfig c) { EXPECT_THROW(make_broadphase(c), InputError) << c.backend; };
    BroadphaseConfig c;
    c.backend = BroadphaseBackend::fixdec;
    c.k = 0;
    rejected(c);
    c.k = 2;
    c.threads = 0;
    rejected(c);
    c = BroadphaseConfig{};
    c.backend = BroadphaseBackend::fixdec_seed;
    c.k = 0;
    rejected(c);
    c.k = 2;
    c.centroid_stride = -1;
    rejected(c);
    c = BroadphaseConfig{};
    c.backend = BroadphaseBackend::dbscan;
    c.dbscan_eps = -1.0;
    rejected(c);
    c.dbscan_eps = 0.0;
    c.dbscan_min_points = 0;
    rejected(c);
}

// Direct O(N^2) count of the pairs farther apart than the rings.
std::uint64_t direct_count(int nx, int ny, int rings)
{
    const GridTopology g{nx, ny};
    std::uint64_t n = 0;
    for (std::uint32_t a = 0; a < g.size(); ++a)
        for (std::uint32_t b = a + 1; b < g.size(); ++b) n += g.are_neighbours(a, b, rings) ? 0 : 1;
    return n;
}

TEST(BroadphaseFactory, CountNonNeighbourPairsMatchesDirectCount)
{
    for (int nx : {0, 1, 2, 3, 5, 8, 13})
        for (int ny : {0, 1, 4, 7, 11})
            for (int rings : {0, 1, 2, 3, 6})
                EXPECT_EQ(count_non_neighbour_pairs(GridTopology{nx, ny}, rings), direct_count(nx, ny, rings))
                    << nx << " x " << ny << " rings " << rings;
    // Closed form for a large grid with rings 2: N(N-1)/2 minus the neighbour pairs.
    const std::uint64_t n = 256ull * 256ull;
    const std::uint64_t ordered = [] {
        std::uint64_t s = 0;
        for (int dj = -2; dj <= 2; ++dj)
            for (int di = -2; di <= 2; ++di)
                if (di != 0 || dj != 0) s += (256ull - std::abs(di)) * (256ull - std::abs(dj));
        return s;
    }();
    EXPECT_EQ(count_non_neighbour_pairs(GridTopology{256, 256}, 2), n * (n - 1) / 2 - ordered / 2);
}

}  // namespace
}  // namespace fixdec
