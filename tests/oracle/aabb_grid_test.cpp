#include "oracle/aabb_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace fixdec::oracle {
namespace {

std::vector<IndexPair> brute_force(const std::vector<Aabb>& boxes)
{
    std::vector<IndexPair> out;
    for (std::uint32_t i = 0; i < boxes.size(); ++i)
        for (std::uint32_t j = i + 1; j < boxes.size(); ++j)
            if (boxes[i].overlaps(boxes[j])) out.emplace_back(i, j);
    return out;
}

std::vector<IndexPair> brute_force(const std::vector<Aabb>& a, const std::vector<Aabb>& b)
{
    std::vector<IndexPair> out;
    for (std::uint32_t i = 0; i < a.size(); ++i)
        for (std::uint32_t j = 0; j < b.size(); ++j)
            if (a[i].overlaps(b[j])) out.emplace_back(i, j);
    return out;
}

std::vector<IndexPair> sorted(std::vector<IndexPair> v)
{
    std::sort(v.begin(), v.end());
    return v;
}

// Boxes on an integer lattice touch exactly (shared faces, edges and corners) very often.
std::vector<Aabb> lattice_boxes(std::mt19937& rng, int n, int span)
{
    std::uniform_int_distribution<int> pos(0, 20), size(0, span);
    std::vector<Aabb> boxes(n);
    for (Aabb& b : boxes)
        for (int k = 0; k < 3; ++k) {
            b.lo[k] = 0.1 * pos(rng);
            b.hi[k] = b.lo[k] + 0.1 * size(rng);
        }
    return boxes;
}

TEST(AabbGrid, SameSetAsBruteForceIncludingTouchingBoxes)
{
    std::mt19937 rng(7);
    for (int span : {0, 1, 3, 25}) {
        const auto boxes = lattice_boxes(rng, 300, span);
        const auto got = overlapping_pairs(boxes);
        EXPECT_EQ(sorted(got), brute_force(boxes)) << "span " << span;
        // Each pair reported once.
        auto s = sorted(got);
        EXPECT_EQ(std::adjacent_find(s.begin(), s.end()), s.end());
    }
}

TEST(AabbGrid, BipartiteSameSetAsBruteForce)
{
    std::mt19937 rng(11);
    const auto a = lattice_boxes(rng, 200, 2);
    const auto b = lattice_boxes(rng, 150, 6);
    EXPECT_EQ(sorted(overlapping_pairs(a, b)), brute_force(a, b));
    EXPECT_TRUE(overlapping_pairs(a, {}).empty());
    // The two sets are swept against each other: ties of lower x bounds (lattice boxes share
    // them often), points (span 0) and boxes of one set only in some cells; each pair once.
    for (int span_a : {0, 1, 3, 25})
        for (int span_b : {0, 2, 25}) {
            const auto p = lattice_boxes(rng, 250, span_a);
            const auto q = lattice_boxes(rng, 120, span_b);
            const auto got = sorted(overlapping_pairs(p, q));
            EXPECT_EQ(got, brute_force(p, q)) << "spans " << span_a << " " << span_b;
            EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end());
        }
}

TEST(AabbGrid, MixedHugeAndTinyBoxes)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Aabb> boxes;
    for (int i = 0; i < 400; ++i) boxes.push_back(inflated(aabb_of(Vec3(u(rng), u(rng), u(rng))), 1e-3));
    for (int i = 0; i < 5; ++i) boxes.push_back(aabb_of(Vec3(-1, -1, -1), Vec3(u(rng), u(rng), u(rng))));
    EXPECT_EQ(sorted(overlapping_pairs(boxes)), brute_force(boxes));
}

TEST(AabbGrid, AllPointsCoincide)
{
    std::vector<Aabb> boxes(20, aabb_of(Vec3(0.5, 0.5, 0.5)));
    EXPECT_EQ(overlapping_pairs(boxes).size(), 20u * 19u / 2u);
}

TEST(AabbGrid, InflatedContainsEveryPointWithinR)
{
    // x - r and x + r rounded outward: the exact bounds x -/+ r lie inside.
    const double x = 0.1, r = 0.3;
    const Aabb b = inflated(aabb_of(Vec3(x, x, x)), r);
    EXPECT_LE(b.lo[0], std::nextafter(x - r, -1.0));
    EXPECT_GE(b.hi[0], std::nextafter(x + r, 1.0));
}

}  // namespace
}  // namespace fixdec::oracle
