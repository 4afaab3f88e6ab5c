#include "oracle/cross_check.hpp"

#include "oracle/ccd_gjk.hpp"
#include "oracle/exact_triangle_test.hpp"
#include "oracle/fcl_distance.hpp"
#include "oracle/mesh_io/mesh.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <tuple>

namespace fixdec::oracle {
namespace {

// Random triangles in a small cube, so that many overlap and many cross; every seventh one
// collapsed (on an axis-parallel line: exactly collinear); a fan of triangles sharing vertices.
struct Soup {
    Positions V;
    std::vector<Triangle> F;
};

Soup crowded_soup(std::uint64_t seed, std::uint32_t n)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Soup s;
    s.V.resize(3, 3 * n);
    for (std::uint32_t t = 0; t < n; ++t) {
        const Vec3 c(u(rng), u(rng), u(rng));
        for (std::uint32_t k = 0; k < 3; ++k) {
            Vec3 p = c + 0.3 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
            if (t % 7 == 0) p = c + Vec3(0.1 * k, 0, 0);
            s.V.col(3 * t + k) = p;
        }
        s.F.push_back({3 * t, 3 * t + 1, 3 * t + 2});
    }
    for (std::uint32_t t = 1; t + 1 < n; t += 3) s.F.push_back({3 * t, 3 * (t + 1) + 1, 3 * t + 2});
    return s;
}

bool share_vertex(const Triangle& a, const Triangle& b)
{
    for (auto i : a)
        for (auto j : b)
            if (i == j) return true;
    return false;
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

using Judged = std::tuple<std::uint32_t, std::uint32_t, bool>;  // (a, b, CGAL intersects)

// The pairs a cross-check must be compared on, found without the oracle code: every pair of
// non-degenerate triangles that share no vertex and whose boxes overlap, with the exact verdict.
std::vector<Judged> cross_check_pairs_by_brute_force(const Positions& V, const std::vector<Triangle>& F)
{
    std::vector<Judged> out;
    for (std::uint32_t a = 0; a < F.size(); ++a) {
        if (triangle_is_degenerate(V, F[a])) continue;
        for (std::uint32_t b = a + 1; b < F.size(); ++b)
            if (!share_vertex(F[a], F[b]) && !triangle_is_degenerate(V, F[b]) && boxes_overlap(V, F[a], F[b]))
                out.emplace_back(a, b, triangles_intersect(V, F[a], F[b]));
    }
    return out;
}

std::vector<Judged> judged(const std::vector<CrossCheckComparison>& rows, std::string_view method)
{
    std::vector<Judged> out;
    for (const CrossCheckComparison& c : rows)
        if (c.method == method) out.emplace_back(c.a, c.b, c.cgal_intersect);
    return out;
}

TEST(CrossCheck, PairsAreTheVertexDisjointNonDegenerateOverlappingOnes)
{
    const Soup s = crowded_soup(3, 90);
    const auto expected = cross_check_pairs_by_brute_force(s.V, s.F);
    std::size_t hits = 0;
    for (const auto& [a, b, hit] : expected) hits += hit;
    ASSERT_GT(hits, 20u);
    ASSERT_GT(expected.size() - hits, 20u);
    std::vector<Judged> got;
    for (const CrossCheckPair& p : cross_check_pairs(s.V, s.F)) got.emplace_back(p.a, p.b, p.cgal_intersect);
    EXPECT_EQ(got, expected);
}

// The two cross-check oracles must judge the same pairs with the same exact verdict: FCL once per
// pair, libccd once per method (gjk, mpr), all in pair order. Drift in either (a filter added to
// one of them, a pair left out, the other verdict) shows here.
TEST(CrossCheck, FclAndLibccdCompareTheSamePairs)
{
    const Soup s = crowded_soup(5, 90);
    const auto expected = cross_check_pairs_by_brute_force(s.V, s.F);
    ASSERT_GT(expected.size(), 100u);
    const auto fcl = compare_fcl_with_cgal(s.V, s.F);
    const auto ccd = compare_ccd_with_cgal(s.V, s.F);
    EXPECT_EQ(fcl.size(), expected.size());
    EXPECT_EQ(ccd.size(), 2 * expected.size());
    EXPECT_EQ(judged(fcl, "fcl"), expected);
    EXPECT_EQ(judged(ccd, "gjk"), expected);
    EXPECT_EQ(judged(ccd, "mpr"), expected);
    for (std::size_t k = 0; k + 1 < ccd.size(); k += 2) {
        EXPECT_EQ(ccd[k].method, "gjk");
        EXPECT_EQ(ccd[k + 1].method, "mpr");
    }
}

// A backend with a scripted verdict: pins the one loop, independent of either library.
class ScriptedBackend final : public CrossCheckBackend {
public:
    int prepared = 0;
    void prepare(const Positions&, const std::vector<Triangle>&) override { ++prepared; }
    void compare(const Positions&, const std::vector<Triangle>&, const CrossCheckPair& p,
                 std::vector<CrossCheckComparison>& out) override
    {
        // Says "intersecting" for every pair, with a distance of a + b; pair (1, 3) non-finite.
        CrossCheckComparison& c = out.emplace_back();
        c.a = p.a;
        c.b = p.b;
        c.cgal_intersect = p.cgal_intersect;
        c.method = "scripted";
        c.library_intersect = true;
        c.finite = !(p.a == 1 && p.b == 3);
        c.distance = p.a + p.b;
    }
    std::string detail(const CrossCheckComparison& c) const override
    {
        return "scripted " + std::to_string(c.a) + " " + std::to_string(c.b);
    }
};

TEST(CrossCheck, LoopRecordsEveryDisagreementAndNonFiniteVerdict)
{
    // Triangle 0 in z = 0; 1 crosses it; 2 stands beside it (boxes overlap, apart); 3 shares
    // vertex 0 with 0 (never compared with it) and is crossed by 1; 4 is far away. The
    // cross-check pairs: (0, 1) crossing, (0, 2) apart, (1, 3) crossing.
    Positions V(3, 15);
    const Vec3 pts[15] = {{0, 0, 0},       {1, 0, 0},     {0, 1, 0},     {0.2, 0.2, -0.5}, {0.3, 0.2, 1},
                          {0.2, 0.3, 1},   {0.2, 0.2, 0}, {0.3, 0.2, 0}, {0.2, 0.3, 0},    {0.8, 0.8, -0.5},
                          {0.8, 0.8, 0.5}, {0.9, 0.7, 0}, {5, 5, 5},     {6, 5, 5},        {5, 6, 5}};
    for (int i = 0; i < 15; ++i) V.col(i) = pts[i];
    const std::vector<Triangle> F{{0, 1, 2}, {3, 4, 5}, {9, 10, 11}, {0, 7, 8}, {12, 13, 14}};
    const std::vector<Judged> pairs{{0, 1, true}, {0, 2, false}, {1, 3, true}};
    ASSERT_EQ(cross_check_pairs_by_brute_force(V, F), pairs);

    FrameInput in;
    in.frame = 6;
    in.x = &V;
    in.triangles = &F;
    ScriptedBackend backend;
    FrameVerdict v;
    check_cross_check("scripted-oracle", in, backend, v);
    EXPECT_EQ(backend.prepared, 1);
    // The backend says "intersecting" everywhere and is non-finite on (1, 3): records for the
    // pair CGAL calls apart and for the non-finite one, in pair order.
    const std::vector<std::pair<std::uint32_t, std::uint32_t>> expected{{0, 2}, {1, 3}};
    EXPECT_EQ(v.oracle_disagreements, expected.size());
    ASSERT_EQ(v.discrepancies.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
        const Discrepancy& d = v.discrepancies[k];
        const auto [a, b] = expected[k];
        EXPECT_EQ(d.kind, DiscrepancyKind::oracle_disagreement);
        EXPECT_EQ(d.oracle, "scripted-oracle");
        EXPECT_EQ(d.frame, 6);
        EXPECT_EQ(d.ids, (std::vector<std::int64_t>{a, b}));
        ASSERT_EQ(d.coordinates.size(), 6u);
        EXPECT_EQ(d.coordinates[0], Vec3(V.col(F[a][0])));
        EXPECT_EQ(d.coordinates[5], Vec3(V.col(F[b][2])));
        EXPECT_EQ(d.distance, static_cast<double>(a + b));
        EXPECT_EQ(d.detail, "scripted " + std::to_string(a) + " " + std::to_string(b));
    }
}

TEST(CrossCheck, NoPairsNoPrepare)
{
    Positions V(3, 3);
    V << 0, 1, 0, 0, 0, 1, 0, 0, 0;
    const std::vector<Triangle> F{{0, 1, 2}};
    FrameInput in;
    in.x = &V;
    in.triangles = &F;
    ScriptedBackend backend;
    FrameVerdict v;
    check_cross_check("scripted-oracle", in, backend, v);
    EXPECT_EQ(backend.prepared, 0);
    EXPECT_EQ(v.oracle_disagreements, 0u);
    in.triangles = nullptr;
    EXPECT_THROW(check_cross_check("scripted-oracle", in, backend, v), InputError);
}

}  // namespace
}  // namespace fixdec::oracle
