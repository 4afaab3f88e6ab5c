#include "core/broadphase/broadphase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

namespace fixdec {
namespace {

TEST(BroadphaseFactory, EveryNamedBackendIsConstructedUnderItsName)
{
    const auto& names = broadphase_names();
    for (const char* expected : {"brute", "fixdec-seed", "fixdec", "dbscan", "spatial-hash", "grid", "fcl", "kdtree"})
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
    for (const std::string& name : names) {
        BroadphaseConfig config;
        config.backend = name;
        EXPECT_EQ(make_broadphase(config)->name(), name);
    }
}

TEST(BroadphaseFactory, UnknownBackendNamesTheValidOnes)
{
    BroadphaseConfig config;
    config.backend = "octree";
    try {
        make_broadphase(config);
        FAIL() << "no exception";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("octree"), std::string::npos);
        for (const std::string& name : broadphase_names()) EXPECT_NE(what.find(name), std::string::npos) << name;
    }
}

TEST(BroadphaseFactory, BadBackendOptionsThrowInputError)
{
    auto rejected = [](BroadphaseConfig c) { EXPECT_THROW(make_broadphase(c), InputError) << c.backend; };
    BroadphaseConfig c;
    c.backend = "fixdec";
    c.k = 0;
    rejected(c);
    c.k = 2;
    c.threads = 0;
    rejected(c);
    c = BroadphaseConfig{};
    c.backend = "fixdec-seed";
    c.k = 0;
    rejected(c);
    c.k = 2;
    c.centroid_stride = -1;
    rejected(c);
    c = BroadphaseConfig{};
    c.backend = "dbscan";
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
