// find_crossings: two sheets pushed through each other (counts from an independent 2D shadow
// computation), rigid translation (none), static touching (reported at t = 0), the broad phase
// against brute force, and bad input.
#include "oracle/continuous/crossings.hpp"

#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"
#include "oracle/mesh_io/mesh.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <random>
#include <set>
#include <tuple>

namespace fixdec::oracle {
namespace {

struct Mesh {
    Positions x;
    std::vector<Triangle> F;
};

// nx x ny vertices, unit spacing, lower corner (x0, y0), height z; squares split along the
// (i, j)-(i+1, j+1) diagonal. Appended to `m` (vertex ids offset).
void add_sheet(Mesh& m, int nx, int ny, double x0, double y0, double z)
{
    const auto base = std::uint32_t(m.x.cols());
    m.x.conservativeResize(3, m.x.cols() + nx * ny);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) m.x.col(base + j * nx + i) = Vec3(x0 + i, y0 + j, z);
    for (int j = 0; j + 1 < ny; ++j)
        for (int i = 0; i + 1 < nx; ++i) {
            const std::uint32_t a = base + j * nx + i, b = a + 1, c = a + nx, d = c + 1;
            m.F.push_back({a, b, d});
            m.F.push_back({a, d, c});
        }
}

double cross2(const Vec3& o, const Vec3& a, const Vec3& b)
{
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Independent counts on the xy shadow (generic positions: no ties, so doubles are fine).
bool shadow_in_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const double s1 = cross2(a, b, p), s2 = cross2(b, c, p), s3 = cross2(c, a, p);
    return (s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0);
}

bool shadow_segments_cross(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1)
{
    return cross2(a0, a1, b0) * cross2(a0, a1, b1) < 0 && cross2(b0, b1, a0) * cross2(b0, b1, a1) < 0;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> edge_set(const std::vector<Triangle>& F)
{
    std::set<std::pair<std::uint32_t, std::uint32_t>> e;
    for (const auto& t : F)
        for (int k = 0; k < 3; ++k) e.insert(std::minmax(t[k], t[(k + 1) % 3]));
    return e;
}

TEST(FindCrossings, SheetPushedThroughAnotherSheet)
{
    // A: 6 x 6 at z = 0, static. B: 4 x 4 offset by (1.37, 1.21), from z = 1 down to z = -1.
    Mesh m;
    add_sheet(m, 6, 6, 0.0, 0.0, 0.0);
    const auto na = std::uint32_t(m.x.cols());
    const std::size_t fa = m.F.size();
    add_sheet(m, 4, 4, 1.37, 1.21, 1.0);
    Positions x1 = m.x;
    for (auto v = na; v < x1.cols(); ++v) x1(2, v) = -1.0;

    // Expected, from the xy shadows: every vertex of one sheet over a triangle of the other,
    // every edge of A crossing an edge of B.
    std::size_t vf = 0, ee = 0;
    const std::vector<Triangle> FA(m.F.begin(), m.F.begin() + fa), FB(m.F.begin() + fa, m.F.end());
    for (std::uint32_t v = 0; v < m.x.cols(); ++v)
        for (const auto& t : v < na ? FB : FA)
            vf += shadow_in_triangle(m.x.col(v), m.x.col(t[0]), m.x.col(t[1]), m.x.col(t[2]));
    for (const auto& [a0, a1] : edge_set(FA))
        for (const auto& [b0, b1] : edge_set(FB))
            ee += shadow_segments_cross(m.x.col(a0), m.x.col(a1), m.x.col(b0), m.x.col(b1));
    ASSERT_GT(vf, 0u);
    ASSERT_GT(ee, 0u);
    std::printf("  shadow counts: %zu vertex-face, %zu edge-edge\n", vf, ee);

    const auto crossings = find_crossings(m.x, x1, m.F);
    std::size_t got_vf = 0, got_ee = 0;
    std::set<std::tuple<std::string, std::array<std::int64_t, 4>>> seen;
    for (const auto& c : crossings) {
        EXPECT_TRUE(seen.insert({c.kind, c.ids}).second) << "duplicate crossing";
        EXPECT_NEAR(c.t, 0.5, 1e-15);  // B passes z = 0 at t = 1/2
        if (c.kind == "vertex_face") {
            ++got_vf;
            EXPECT_NE(c.ids[0] < na, c.ids[1] < na) << "vertex and face of different sheets";
        } else {
            ASSERT_EQ(c.kind, "edge_edge");
            ++got_ee;
            EXPECT_LT(c.ids[0], c.ids[1]);
            EXPECT_LT(c.ids[2], c.ids[3]);
            EXPECT_LT(std::make_pair(c.ids[0], c.ids[1]), std::make_pair(c.ids[2], c.ids[3]));
        }
    }
    EXPECT_EQ(got_vf, vf);
    EXPECT_EQ(got_ee, ee);
    EXPECT_TRUE(std::is_sorted(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) {
        return std::tie(a.kind, a.ids) < std::tie(b.kind, b.ids);
    }));
}

TEST(FindCrossings, RigidTranslationHasNone)
{
    Mesh m;
    add_sheet(m, 7, 5, 0.0, 0.0, 0.0);
    Positions x1 = m.x;
    x1.colwise() += Vec3(0.3, -0.7, 2.5);
    EXPECT_TRUE(find_crossings(m.x, x1, m.F).empty());
    EXPECT_TRUE(find_crossings(m.x, m.x, m.F).empty());  // and standing still
}

// Cloth semantics: a vertex resting on a triangle is reported, with t = 0, even if it stays.
TEST(FindCrossings, StaticTouchingIsReportedAtTimeZero)
{
    Positions x(3, 4);
    x.col(0) = Vec3(0, 0, 0);
    x.col(1) = Vec3(1, 0, 0);
    x.col(2) = Vec3(0, 1, 0);
    x.col(3) = Vec3(0.25, 0.25, 0);
    const std::vector<Triangle> F{{0, 1, 2}};
    const auto c = find_crossings(x, x, F);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].kind, "vertex_face");
    EXPECT_EQ(c[0].ids, (std::array<std::int64_t, 4>{3, 0, 1, 2}));
    EXPECT_EQ(c[0].t, 0.0);
}

// The grid broad phase may not lose any pair: compare with testing every pair exactly.
TEST(FindCrossings, BroadPhaseMatchesBruteForce)
{
    Mesh m;
    add_sheet(m, 5, 5, 0.0, 0.0, 0.0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(-2.5, 2.5);
    Positions x1 = m.x;
    for (int v = 0; v < x1.cols(); ++v) x1.col(v) += Vec3(d(rng), d(rng), d(rng));

    std::set<std::tuple<std::string, std::array<std::int64_t, 4>>> expected;
    for (std::uint32_t v = 0; v < m.x.cols(); ++v)
        for (const auto& t : m.F) {
            if (v == t[0] || v == t[1] || v == t[2]) continue;
            if (vertex_face_ccd(m.x.col(v), m.x.col(t[0]), m.x.col(t[1]), m.x.col(t[2]), x1.col(v), x1.col(t[0]),
                                x1.col(t[1]), x1.col(t[2])))
                expected.insert({"vertex_face", {v, t[0], t[1], t[2]}});
        }
    const auto edges = edge_set(m.F);
    for (auto p = edges.begin(); p != edges.end(); ++p)
        for (auto q = std::next(p); q != edges.end(); ++q) {
            const auto [a0, a1] = *p;
            const auto [b0, b1] = *q;
            if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1) continue;
            if (edge_edge_ccd(m.x.col(a0), m.x.col(a1), m.x.col(b0), m.x.col(b1), x1.col(a0), x1.col(a1), x1.col(b0),
                              x1.col(b1)))
                expected.insert({"edge_edge", {a0, a1, b0, b1}});
        }
    ASSERT_GT(expected.size(), 10u);
    std::printf("  brute force: %zu crossings\n", expected.size());
    std::set<std::tuple<std::string, std::array<std::int64_t, 4>>> got;
    for (const auto& c : find_crossings(m.x, x1, m.F)) {
        EXPECT_GE(c.t, 0.0);
        EXPECT_LE(c.t, 1.0);
        got.insert({c.kind, c.ids});
    }
    EXPECT_EQ(got, expected);
}

// EXTERNAL (ipc-toolkit python/tests/test_ccd.py): the step two-cubes-close -> two-cubes-
// intersecting is not collision-free, with 0 <= toi <= 1.
TEST(FindCrossingsData, TwoCubesStepIsNotCollisionFree)
{
    FIXDEC_REQUIRE_DATA();
    const auto dir = test::data_dir() / "ipc_toolkit_tests_data";
    const auto a = read_mesh(dir / "two-cubes-close.ply");
    const auto b = read_mesh(dir / "two-cubes-intersecting.ply");
    ASSERT_EQ(a.F, b.F);
    const auto c = find_crossings(a.V, b.V, a.F);
    ASSERT_FALSE(c.empty());
    double toi = 1.0;
    for (const auto& x : c) toi = std::min(toi, x.t);
    EXPECT_GE(toi, 0.0);
    EXPECT_LE(toi, 1.0);
    std::printf("  two cubes: %zu crossings, first contact t = %.6f\n", c.size(), toi);
}

// DERIVED (shared/data/README.txt): thick-cloth t0 has no intersecting triangle pair and t1 has
// 46, so the linear step between them must pass through a vertex-face or edge-edge contact.
TEST(FindCrossingsData, ThickClothStepCrosses)
{
    FIXDEC_REQUIRE_DATA();
    const auto dir = test::data_dir() / "ipc_toolkit_tests_data" / "thick-cloth";
    const auto a = read_mesh(dir / "t0.ply");
    const auto b = read_mesh(dir / "t1.ply");
    ASSERT_EQ(a.F, b.F);
    EXPECT_TRUE(find_crossings(a.V, a.V, a.F).empty()) << "no contact within t0 itself";
    const auto c = find_crossings(a.V, b.V, a.F);
    EXPECT_FALSE(c.empty());
    std::printf("  thick cloth: %zu crossings\n", c.size());
}

TEST(FindCrossings, BadInputIsRejected)
{
    Positions x(3, 3);
    x << 0, 1, 0, 0, 0, 1, 0, 0, 0;
    const std::vector<Triangle> F{{0, 1, 2}};
    EXPECT_THROW(find_crossings(x, Positions(3, 2), F), InputError);
    EXPECT_THROW(find_crossings(x, x, {{0, 1, 3}}), InputError);
    Positions bad = x;
    bad(1, 1) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(find_crossings(x, bad, F), InputError);
    bad(1, 1) = std::numeric_limits<double>::infinity();
    EXPECT_THROW(find_crossings(bad, x, F), InputError);
    bad(1, 1) = 1e200;  // finite, but beyond the grid's overflow-safe range
    EXPECT_THROW(find_crossings(x, bad, F), InputError);
    EXPECT_TRUE(find_crossings(x, x, {}).empty());
    EXPECT_TRUE(find_crossings(Positions(3, 0), Positions(3, 0), {}).empty());
}

}  // namespace
}  // namespace fixdec::oracle
