#include "oracle/ccd_gjk.hpp"

#include "oracle/exact_triangle_test.hpp"
#include "oracle/mesh_io/mesh.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

namespace fixdec::oracle {
namespace {

// Pairs of triangles of size `scale` where one vertex of the second pokes through the first
// one's plane by depth * scale near its centroid: a shallow crossing, as in crumpled cloth.
struct Soup {
    Positions V;
    std::vector<Triangle> F;
};

Soup shallow_crossings(double scale, double depth, int pairs, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    Soup s;
    s.V.resize(3, 6 * pairs);
    for (int p = 0; p < pairs; ++p) {
        // Pairs spread far apart so that only the intended pairs are candidates.
        const Vec3 offset(10.0 * scale * p, 0, 0);
        Vec3 a[3];
        for (auto& v : a) v = Vec3(u(rng), u(rng), 0) * scale;
        const Vec3 c = (a[0] + a[1] + a[2]) / 3;
        const Vec3 b[3] = {c + Vec3(0, 0, -depth * scale), c + Vec3(u(rng), u(rng), 1) * scale,
                           c + Vec3(u(rng), u(rng), 1) * scale};
        const auto base = static_cast<std::uint32_t>(6 * p);
        for (int k = 0; k < 3; ++k) {
            s.V.col(base + k) = a[k] + offset;
            s.V.col(base + 3 + k) = b[k] + offset;
        }
        s.F.push_back({base, base + 1, base + 2});
        s.F.push_back({base + 3, base + 4, base + 5});
    }
    return s;
}

bool share_vertex(const Triangle& a, const Triangle& b)
{
    for (auto i : a)
        for (auto j : b)
            if (i == j) return true;
    return false;
}

using Record = std::tuple<std::uint32_t, std::uint32_t, std::string>;

// The records the oracle must write, found without it: every pair of non-degenerate triangles
// that share no vertex (all of them, no broad phase), libccd's GJK and MPR called here, CGAL's
// exact verdict from the triangle-triangle predicate.
std::multiset<Record> ccd_disagreements_by_brute_force(const Positions& V, const std::vector<Triangle>& F)
{
    std::multiset<Record> out;
    const auto n = static_cast<std::uint32_t>(F.size());
    for (std::uint32_t a = 0; a < n; ++a) {
        if (triangle_is_degenerate(V, F[a])) continue;
        const Vec3 ta[3] = {V.col(F[a][0]), V.col(F[a][1]), V.col(F[a][2])};
        for (std::uint32_t b = a + 1; b < n; ++b) {
            if (share_vertex(F[a], F[b]) || triangle_is_degenerate(V, F[b])) continue;
            const Vec3 tb[3] = {V.col(F[b][0]), V.col(F[b][1]), V.col(F[b][2])};
            const bool exact = triangles_intersect(V, F[a], F[b]);
            const std::string what = exact ? " miss" : " false hit";
            if (ccd_gjk_intersect(ta, tb) != exact) out.insert({a, b, "gjk" + what});
            if (ccd_mpr_intersect(ta, tb) != exact) out.insert({a, b, "mpr" + what});
        }
    }
    return out;
}

std::multiset<Record> records_of(const FrameVerdict& v)
{
    std::multiset<Record> out;
    for (const Discrepancy& d : v.discrepancies)
        if (d.ids.size() == 2)
            out.insert({static_cast<std::uint32_t>(d.ids[0]), static_cast<std::uint32_t>(d.ids[1]), d.detail});
    return out;
}

TEST(CcdGjk, AgreesOnAPlainCrossingAndASeparation)
{
    const Vec3 a[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const Vec3 crossing[3] = {{0.2, 0.2, -0.5}, {0.3, 0.2, 1}, {0.2, 0.3, 1}};
    const Vec3 apart[3] = {{0.2, 0.2, 0.5}, {0.3, 0.2, 1}, {0.2, 0.3, 1}};
    EXPECT_TRUE(ccd_gjk_intersect(a, crossing));
    EXPECT_TRUE(ccd_gjk_intersect(crossing, a));
    EXPECT_TRUE(ccd_mpr_intersect(a, crossing));
    EXPECT_TRUE(ccd_mpr_intersect(crossing, a));
    EXPECT_FALSE(ccd_gjk_intersect(a, apart));
    EXPECT_FALSE(ccd_gjk_intersect(apart, a));
    EXPECT_FALSE(ccd_mpr_intersect(a, apart));
    EXPECT_FALSE(ccd_mpr_intersect(apart, a));
}

// libccd's absolute tolerances at cloth scale (edges about 0.01): the harness must find the
// real intersections it misses by itself and log each one.
TEST(CcdGjk, FindsLibccdMissesAtClothScale)
{
    const Soup s = shallow_crossings(0.01, 1e-3, 400, 1);
    std::size_t real = 0;
    for (std::size_t p = 0; p < s.F.size(); p += 2) real += triangles_intersect(s.V, s.F[p], s.F[p + 1]);
    EXPECT_GT(real, 380u);  // nearly every constructed pair crosses (CGAL, exact; slivers may not)
    const auto expected = ccd_disagreements_by_brute_force(s.V, s.F);
    std::size_t gjk_miss = 0, mpr_miss = 0;
    for (const auto& [a, b, detail] : expected) {
        gjk_miss += detail == "gjk miss";
        mpr_miss += detail == "mpr miss";
    }
    EXPECT_GT(gjk_miss + mpr_miss, 0u);

    FrameInput in;
    in.frame = 9;
    in.x = &s.V;
    in.triangles = &s.F;
    FrameVerdict v;
    make_ccd_oracle()->check(in, v);
    EXPECT_GT(v.oracle_disagreements, 0u);
    ASSERT_EQ(v.discrepancies.size(), v.oracle_disagreements);
    std::size_t gjk = 0, mpr = 0;
    for (const Discrepancy& d : v.discrepancies) {
        EXPECT_EQ(d.kind, DiscrepancyKind::oracle_disagreement);
        EXPECT_EQ(d.oracle, "libccd");
        EXPECT_EQ(d.frame, 9);
        ASSERT_EQ(d.ids.size(), 2u);
        EXPECT_EQ(d.coordinates.size(), 6u);
        // Each record is a real intersection (checked again, exactly) that libccd missed.
        const Triangle& ta = s.F[d.ids[0]];
        const Triangle& tb = s.F[d.ids[1]];
        EXPECT_TRUE(triangles_intersect(s.V, ta, tb));
        gjk += d.detail == "gjk miss";
        mpr += d.detail == "mpr miss";
    }
    EXPECT_EQ(gjk, gjk_miss);
    EXPECT_EQ(mpr, mpr_miss);
    EXPECT_EQ(records_of(v), expected);

    // The same pairs scaled to edges about 1 are missed less often: the tolerance is absolute.
    const Soup big = shallow_crossings(1.0, 1e-3, 400, 1);
    std::size_t big_miss = 0;
    for (const auto& [a, b, detail] : ccd_disagreements_by_brute_force(big.V, big.F))
        big_miss += detail == "gjk miss" || detail == "mpr miss";
    EXPECT_LT(big_miss, gjk_miss + mpr_miss);
}

TEST(CcdGjkData, ThickClothMissesAreLogged)
{
    FIXDEC_REQUIRE_DATA();
    const Mesh m = read_mesh(test::data_dir() / "ipc_toolkit_tests_data/thick-cloth/t1.ply");
    const auto expected = ccd_disagreements_by_brute_force(m.V, m.F);
    ASSERT_GT(expected.size(), 0u);
    FrameInput in;
    in.x = &m.V;
    in.triangles = &m.F;
    FrameVerdict v;
    make_ccd_oracle()->check(in, v);
    EXPECT_EQ(v.oracle_disagreements, expected.size());
    EXPECT_EQ(v.discrepancies.size(), expected.size());
    EXPECT_EQ(records_of(v), expected);
}

}  // namespace
}  // namespace fixdec::oracle
