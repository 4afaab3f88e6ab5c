#include "oracle/fcl_distance.hpp"

#include "oracle/exact_triangle_test.hpp"
#include "oracle/fp_traps_suspended.hpp"
#include "oracle/mesh_io/mesh.hpp"
#include "support/data_dir.hpp"

#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace fixdec::oracle {
namespace {

TEST(FclDistance, DistanceOfSeparatedAndCrossingTriangles)
{
    Positions V(3, 6);
    V.col(0) = Vec3(0, 0, 0);
    V.col(1) = Vec3(1, 0, 0);
    V.col(2) = Vec3(0, 1, 0);
    // Overlapping boxes, separated triangles: the nearest points are (0.5, 0.5, 0) on the first
    // one's long edge and (0.6, 0.6, 0) on the second one's vertical edge.
    V.col(3) = Vec3(0.6, 0.6, -0.5);
    V.col(4) = Vec3(0.6, 0.6, 0.5);
    V.col(5) = Vec3(1, 1, 0);
    const std::vector<Triangle> F{{0, 1, 2}, {3, 4, 5}};
    auto r = compare_fcl_with_cgal(V, F);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_FALSE(r[0].cgal_intersect);
    EXPECT_NEAR(r[0].distance, 0.1 * std::sqrt(2.0), 1e-12);
    V.col(3) = Vec3(0.2, 0.2, -0.5);
    V.col(4) = Vec3(0.3, 0.2, 1);
    V.col(5) = Vec3(0.2, 0.3, 1);
    r = compare_fcl_with_cgal(V, F);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_TRUE(r[0].cgal_intersect);
    EXPECT_EQ(r[0].distance, 0.0);

    FrameInput in;
    in.x = &V;
    in.triangles = &F;
    FrameVerdict v;
    make_fcl_oracle()->check(in, v);
    EXPECT_EQ(v.oracle_disagreements, 0u);
    EXPECT_TRUE(v.discrepancies.empty());
}

TEST(FclDistanceData, AgreesOnTheIpcCubesAndCloth)
{
    FIXDEC_REQUIRE_DATA();
    for (const char* f :
         {"ipc_toolkit_tests_data/two-cubes-intersecting.ply", "ipc_toolkit_tests_data/thick-cloth/t1.ply"}) {
        const Mesh m = read_mesh(test::data_dir() / f);
        std::size_t positives = 0;
        for (const CrossCheckComparison& c : compare_fcl_with_cgal(m.V, m.F)) {
            EXPECT_EQ(c.distance <= 0.0, c.cgal_intersect) << f << " " << c.a << " " << c.b;
            positives += c.cgal_intersect;
        }
        EXPECT_GT(positives, 0u) << f;
    }
}

bool share_vertex(const Triangle& a, const Triangle& b)
{
    for (auto i : a)
        for (auto j : b)
            if (i == j) return true;
    return false;
}

// The answer the oracle must give, found without it: every pair of non-degenerate triangles that
// share no vertex (all of them, no broad phase), FCL's triangle distance called here, CGAL's exact
// verdict from the triangle-triangle predicate.
std::set<std::pair<std::uint32_t, std::uint32_t>> fcl_disagreements_by_brute_force(const Mesh& m)
{
    const FpTrapsSuspended fcl_arithmetic;
    std::set<std::pair<std::uint32_t, std::uint32_t>> out;
    const auto n = static_cast<std::uint32_t>(m.F.size());
    for (std::uint32_t a = 0; a < n; ++a) {
        if (triangle_is_degenerate(m.V, m.F[a])) continue;
        for (std::uint32_t b = a + 1; b < n; ++b) {
            if (share_vertex(m.F[a], m.F[b]) || triangle_is_degenerate(m.V, m.F[b])) continue;
            const fcl::Vector3d s[3] = {m.V.col(m.F[a][0]), m.V.col(m.F[a][1]), m.V.col(m.F[a][2])};
            const fcl::Vector3d t[3] = {m.V.col(m.F[b][0]), m.V.col(m.F[b][1]), m.V.col(m.F[b][2])};
            fcl::Vector3d P, Q;
            const double d = fcl::detail::TriangleDistance<double>::triDistance(s, t, P, Q);
            const bool fcl_hit = std::isfinite(d) && d <= 0.0;
            if (!std::isfinite(d) || fcl_hit != triangles_intersect(m.V, m.F[a], m.F[b])) out.insert({a, b});
        }
    }
    return out;
}

// two-boxes-bad-self-union.ply (a failed boolean union) is full of exactly touching faces,
// where FCL's rounded distance is a tiny positive number or a zero that CGAL disproves: the
// oracle must log every such pair, and only those, as an oracle_disagreement with FCL's distance
// as the margin.
TEST(FclDistanceData, DisagreementsOnTouchingFacesAreLogged)
{
    FIXDEC_REQUIRE_DATA();
    const Mesh m = read_mesh(test::data_dir() / "libigl_tests_data/two-boxes-bad-self-union.ply");
    const auto expected = fcl_disagreements_by_brute_force(m);
    ASSERT_GT(expected.size(), 0u);

    FrameInput in;
    in.frame = 1;
    in.x = &m.V;
    in.triangles = &m.F;
    FrameVerdict v;
    make_fcl_oracle()->check(in, v);
    EXPECT_EQ(v.oracle_disagreements, expected.size());
    ASSERT_EQ(v.discrepancies.size(), expected.size());
    std::set<std::pair<std::uint32_t, std::uint32_t>> got;
    const double size = (m.V.rowwise().maxCoeff() - m.V.rowwise().minCoeff()).norm();
    for (const Discrepancy& d : v.discrepancies) {
        EXPECT_EQ(d.kind, DiscrepancyKind::oracle_disagreement);
        EXPECT_EQ(d.oracle, "fcl");
        ASSERT_EQ(d.ids.size(), 2u);
        got.insert({static_cast<std::uint32_t>(d.ids[0]), static_cast<std::uint32_t>(d.ids[1])});
        EXPECT_EQ(d.coordinates.size(), 6u);
        // Rounding-level margins: these pairs touch or nearly touch.
        EXPECT_LT(d.distance, 1e-9 * size);
        EXPECT_TRUE(d.detail.find("fcl miss") == 0 || d.detail.find("fcl false hit") == 0) << d.detail;
    }
    EXPECT_EQ(got, expected);
    // A cross-check measures disagreements only: it never claims to count engine errors.
    EXPECT_EQ(make_fcl_oracle()->measures(), std::vector<Metric>{Metric::oracle_disagreements});
}

}  // namespace
}  // namespace fixdec::oracle
