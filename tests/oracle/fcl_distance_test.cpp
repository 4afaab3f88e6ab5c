#include "oracle/fcl_distance.hpp"

#include "oracle/mesh_io/mesh.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
    EXPECT_NEAR(r[0].fcl_distance, 0.1 * std::sqrt(2.0), 1e-12);
    V.col(3) = Vec3(0.2, 0.2, -0.5);
    V.col(4) = Vec3(0.3, 0.2, 1);
    V.col(5) = Vec3(0.2, 0.3, 1);
    r = compare_fcl_with_cgal(V, F);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_TRUE(r[0].cgal_intersect);
    EXPECT_EQ(r[0].fcl_distance, 0.0);

    FrameInput in;
    in.x = &V;
    in.triangles = &F;
    FrameVerdict v;
    make_oracle("fcl")->check(in, v);
    EXPECT_EQ(v.oracle_disagreements, 0u);
    EXPECT_TRUE(v.discrepancies.empty());
}

TEST(FclDistanceData, AgreesOnTheIpcCubesAndCloth)
{
    FIXDEC_REQUIRE_DATA();
    for (const char* f : {"ipc_toolkit_tests_data/two-cubes-intersecting.ply", "ipc_toolkit_tests_data/thick-cloth/t1.ply"}) {
        const Mesh m = read_mesh(test::data_dir() / f);
        std::size_t positives = 0;
        for (const FclComparison& c : compare_fcl_with_cgal(m.V, m.F)) {
            EXPECT_EQ(c.fcl_distance <= 0.0, c.cgal_intersect) << f << " " << c.a << " " << c.b;
            positives += c.cgal_intersect;
        }
        EXPECT_GT(positives, 0u) << f;
    }
}

// two-boxes-bad-self-union.ply (a failed boolean union) is full of exactly touching faces,
// where FCL's rounded distance is a tiny positive number or a zero that CGAL disproves: the
// oracle must log every such pair as an oracle_disagreement with FCL's distance as the margin.
TEST(FclDistanceData, DisagreementsOnTouchingFacesAreLogged)
{
    FIXDEC_REQUIRE_DATA();
    const Mesh m = read_mesh(test::data_dir() / "libigl_tests_data/two-boxes-bad-self-union.ply");
    std::size_t expected = 0;
    for (const FclComparison& c : compare_fcl_with_cgal(m.V, m.F)) expected += (c.fcl_distance <= 0.0) != c.cgal_intersect;
    ASSERT_GT(expected, 0u);

    FrameInput in;
    in.frame = 1;
    in.x = &m.V;
    in.triangles = &m.F;
    FrameVerdict v;
    make_oracle("fcl")->check(in, v);
    EXPECT_EQ(v.oracle_disagreements, expected);
    ASSERT_EQ(v.discrepancies.size(), expected);
    const double size = (m.V.rowwise().maxCoeff() - m.V.rowwise().minCoeff()).norm();
    for (const Discrepancy& d : v.discrepancies) {
        EXPECT_EQ(d.kind, DiscrepancyKind::oracle_disagreement);
        EXPECT_EQ(d.oracle, "fcl");
        EXPECT_EQ(d.ids.size(), 2u);
        EXPECT_EQ(d.coordinates.size(), 6u);
        // Rounding-level margins: these pairs touch or nearly touch.
        EXPECT_LT(d.distance, 1e-9 * size);
        EXPECT_TRUE(d.detail.find("fcl miss") == 0 || d.detail.find("fcl false hit") == 0) << d.detail;
    }
    EXPECT_EQ(v.penetrations, 0u);  // a cross-check never counts engine errors
}

} // namespace
} // namespace fixdec::oracle
