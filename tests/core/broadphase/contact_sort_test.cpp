#include "core/broadphase/contact_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace fixdec {
namespace {

std::vector<ParticlePair> random_pairs(std::mt19937& rng, std::uint32_t n, std::size_t m, std::uint32_t hot_i)
{
    std::uniform_int_distribution<std::uint32_t> any(0, n - 1);
    std::vector<ParticlePair> pairs;
    while (pairs.size() < m) {
        std::uint32_t a = pairs.size() % 3 == 0 ? hot_i : any(rng), b = any(rng);
        if (a == b) continue;
        pairs.push_back(make_pair_canonical(a, b));
    }
    return pairs;
}

TEST(ContactSort, MatchesStdSortOnEveryPath)
{
    std::mt19937 rng(5);
    ContactSorter sorter;
    // Small (comparison sort), cloth-like (short runs), and with one particle in a third of all
    // pairs (a long run): duplicates included.
    for (auto [n, m] : {std::pair<std::uint32_t, std::size_t>{100, 50}, {5000, 20000}, {60000, 200000}, {300, 300}}) {
        auto pairs = random_pairs(rng, n, m, n / 2);
        auto expected = pairs;
        std::sort(expected.begin(), expected.end());
        sorter.sort(pairs, n);
        EXPECT_TRUE(pairs == expected) << "n = " << n << " m = " << m;
    }
}

TEST(ContactSort, SortedAndEmptyInputs)
{
    ContactSorter sorter;
    std::vector<ParticlePair> none;
    sorter.sort(none, 10);
    EXPECT_TRUE(none.empty());
    std::vector<ParticlePair> sorted;
    for (std::uint32_t i = 0; i < 999; ++i) sorted.push_back({i, i + 1});
    auto copy = sorted;
    sorter.sort(copy, 1000);
    EXPECT_TRUE(copy == sorted);
    std::reverse(copy.begin(), copy.end());
    sorter.sort(copy, 1000);
    EXPECT_TRUE(copy == sorted);
}

}  // namespace
}  // namespace fixdec
