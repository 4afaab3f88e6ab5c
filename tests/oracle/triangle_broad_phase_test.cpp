#include "oracle/triangle_broad_phase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace fixdec::oracle {
namespace {

struct Soup {
    Positions V;
    std::vector<Triangle> F;
    std::set<std::uint32_t> degenerate;  // by construction
};

// Random small triangles in the unit cube, every fifth one collapsed (collinear vertices, or a
// repeated index), some sharing vertices.
Soup soup(std::uint64_t seed, std::uint32_t n)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Soup s;
    s.V.resize(3, 3 * n);
    for (std::uint32_t t = 0; t < n; ++t) {
        const Vec3 c(u(rng), u(rng), u(rng));
        // Collapsed ones lie on a line parallel to an axis: exactly collinear after rounding.
        Vec3 d = Vec3::Zero();
        d[t % 3] = 0.05 + 0.05 * u(rng);
        for (std::uint32_t k = 0; k < 3; ++k)
            s.V.col(3 * t + k) = t % 5 == 0 ? Vec3(c + (k == 2 ? 0.5 : k) * d)
                                            : Vec3(c + 0.15 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
        if (t % 10 == 5) {
            s.F.push_back({3 * t, 3 * t + 1, 3 * t + 1});  // a repeated index
        } else {
            s.F.push_back({3 * t, 3 * t + 1, 3 * t + 2});
        }
        if (t % 5 == 0 || t % 10 == 5) s.degenerate.insert(t);
    }
    for (std::uint32_t t = 1; t + 1 < n; t += 7) {
        s.F.push_back({3 * t, 3 * (t + 1) + 1, 3 * t + 2});  // shares two vertices with t
    }
    return s;
}

bool boxes_overlap(const Positions& V, const Triangle& a, const Triangle& b)
{
    for (int axis = 0; axis < 3; ++axis) {
        const double alo = std::min({V(axis, a[0]), V(axis, a[1]), V(axis, a[2])});
        const double ahi = std::max({V(axis, a[0]), V(axis, a[1]), V(axis, a[2])});
        const double blo = std::min({V(axis, b[0]), V(axis, b[1]), V(axis, b[2])});
        const double bhi = std::max({V(axis, b[0]), V(axis, b[1]), V(axis, b[2])});
        if (ahi < blo || bhi < alo) return false;
    }
    return true;
}

using PairSet = std::set<IndexPair>;

PairSet as_set(const std::vector<IndexPair>& pairs)
{
    PairSet s;
    for (const auto& [a, b] : pairs) {
        EXPECT_LT(a, b);
        EXPECT_TRUE(s.insert({a, b}).second) << "pair (" << a << ", " << b << ") reported twice";
    }
    return s;
}

// Every pair whose boxes overlap, found by brute force, split by the constructed degeneracy.
TEST(TriangleBroadPhase, GivesExactlyTheOverlappingBoxesSplitByDegeneracy)
{
    const Soup s = soup(7, 150);
    PairSet regular, collapsed;
    for (std::uint32_t i = 0; i < s.F.size(); ++i)
        for (std::uint32_t j = i + 1; j < s.F.size(); ++j)
            if (boxes_overlap(s.V, s.F[i], s.F[j]))
                (s.degenerate.count(i) || s.degenerate.count(j) ? collapsed : regular).insert({i, j});
    ASSERT_GT(regular.size(), 50u);
    ASSERT_GT(collapsed.size(), 10u);

    TriangleBroadPhase broad_phase;
    TriangleCandidates c;
    broad_phase.find(s.V, s.F, c);
    EXPECT_EQ(std::vector<std::uint32_t>(s.degenerate.begin(), s.degenerate.end()), c.degenerate);
    ASSERT_EQ(c.is_degenerate.size(), s.F.size());
    for (std::uint32_t t = 0; t < s.F.size(); ++t) EXPECT_EQ(c.is_degenerate[t] != 0, s.degenerate.count(t) == 1) << t;
    EXPECT_EQ(as_set(c.regular), regular);
    EXPECT_EQ(as_set(c.collapsed), collapsed);
    EXPECT_EQ(c.size(), regular.size() + collapsed.size());
}

// The buffers kept between calls change nothing: a second mesh, then the first again.
TEST(TriangleBroadPhase, ReusedBuffersGiveTheSamePairs)
{
    const Soup a = soup(1, 120), b = soup(2, 60);
    TriangleBroadPhase reused;
    TriangleCandidates first, again, other, fresh_other;
    reused.find(a.V, a.F, first);
    reused.find(b.V, b.F, other);
    reused.find(a.V, a.F, again);
    TriangleBroadPhase fresh;
    fresh.find(b.V, b.F, fresh_other);
    EXPECT_EQ(first.regular, again.regular);
    EXPECT_EQ(first.collapsed, again.collapsed);
    EXPECT_EQ(first.degenerate, again.degenerate);
    EXPECT_EQ(other.regular, fresh_other.regular);
    EXPECT_EQ(other.collapsed, fresh_other.collapsed);
    EXPECT_FALSE(first.regular.empty());
}

TEST(TriangleBroadPhase, EmptyMeshGivesNothing)
{
    const Positions V(3, 0);
    TriangleBroadPhase broad_phase;
    TriangleCandidates c;
    c.regular.push_back({0, 1});
    broad_phase.find(V, {}, c);
    EXPECT_EQ(c.size(), 0u);
    EXPECT_TRUE(c.degenerate.empty());
    EXPECT_TRUE(c.is_degenerate.empty());
}

}  // namespace
}  // namespace fixdec::oracle
