#include "oracle/cgal_oracle.hpp"

#include "oracle/oracle.hpp"

#include <gtest/gtest.h>

namespace fixdec::oracle {
namespace {

Positions cols(std::initializer_list<Vec3> pts)
{
    Positions V(3, static_cast<Eigen::Index>(pts.size()));
    Eigen::Index i = 0;
    for (const Vec3& p : pts) V.col(i++) = p;
    return V;
}

TEST(CgalOracle, ReportsPenetrationsWithCoordinates)
{
    const Positions V = cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, -1}, {0.3, 0.2, 1}, {0.2, 0.3, 1}});
    const std::vector<Triangle> F{{0, 1, 2}, {3, 4, 5}};
    FrameInput in;
    in.frame = 4;
    in.x = &V;
    in.triangles = &F;
    FrameVerdict v;
    auto oracle = make_oracle("cgal");
    EXPECT_EQ(oracle->name(), "cgal");
    oracle->check(in, v);
    EXPECT_EQ(v.penetrations, 1u);
    ASSERT_EQ(v.discrepancies.size(), 1u);
    const Discrepancy& d = v.discrepancies[0];
    EXPECT_EQ(d.kind, DiscrepancyKind::penetration);
    EXPECT_EQ(d.frame, 4);
    EXPECT_EQ(d.ids, (std::vector<std::int64_t>{0, 1}));
    ASSERT_EQ(d.coordinates.size(), 6u);
    EXPECT_EQ(d.coordinates[3], Vec3(0.2, 0.2, -1));
    EXPECT_EQ(d.detail, "intersecting triangles; adjacency: no shared vertex");
}

// A zero-area triangle (the vertical segment x = y = 0.2) piercing a sheet: one penetration
// record, judged as the segment it is, and one degenerate_triangle record with its 3 vertices.
TEST(CgalOracle, ReportsADegenerateTriangleAndItsPenetration)
{
    const Positions V = cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, -1}, {0.2, 0.2, 0}, {0.2, 0.2, 1}});
    const std::vector<Triangle> F{{0, 1, 2}, {3, 4, 5}};
    FrameInput in;
    in.frame = 2;
    in.x = &V;
    in.triangles = &F;
    FrameVerdict v;
    make_cgal_oracle()->check(in, v);
    EXPECT_EQ(v.penetrations, 1u);
    ASSERT_EQ(v.discrepancies.size(), 2u);
    EXPECT_EQ(v.discrepancies[0].kind, DiscrepancyKind::penetration);
    EXPECT_EQ(v.discrepancies[0].ids, (std::vector<std::int64_t>{0, 1}));
    const Discrepancy& d = v.discrepancies[1];
    EXPECT_EQ(d.kind, DiscrepancyKind::degenerate_triangle);
    EXPECT_EQ(d.oracle, "cgal");
    EXPECT_EQ(d.frame, 2);
    EXPECT_EQ(d.ids, (std::vector<std::int64_t>{1}));
    ASSERT_EQ(d.coordinates.size(), 3u);
    EXPECT_EQ(d.coordinates[2], Vec3(0.2, 0.2, 1));
}

TEST(CgalOracle, AFrameWithoutTrianglesIsAnInputError)
{
    const Positions V = cols({{0, 0, 0}});
    FrameInput in;
    in.x = &V;
    FrameVerdict v;
    EXPECT_THROW(make_cgal_oracle()->check(in, v), InputError);
}

}  // namespace
}  // namespace fixdec::oracle
