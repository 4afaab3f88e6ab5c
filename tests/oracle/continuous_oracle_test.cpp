// The continuous oracle: crossings within a substep found with the right primitives and time,
// near misses and incident primitives not reported, a translating sheet clean.
#include "oracle/continuous_oracle.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace fixdec::oracle {
namespace {

struct Substep {
    Positions x0, x1;
    std::vector<Triangle> F;
    SubstepInput in() const
    {
        SubstepInput s;
        s.frame = 7;
        s.substep = 3;
        s.x_start = &x0;
        s.x_end = &x1;
        s.triangles = &F;
        s.thickness = 0.01;
        return s;
    }
};

FrameVerdict judge(const Substep& s)
{
    auto oracle = make_oracle("continuous");
    EXPECT_TRUE(oracle->judges_substeps());
    EXPECT_EQ(oracle->measures(), std::vector<Metric>{Metric::crossings});
    FrameVerdict v;
    oracle->check_substep(s.in(), v);
    return v;
}

// Triangle (0, 1, 2) in z = 0; vertex 3 falls from z = 1 to z = -3 above (x, y).
Substep falling_vertex(double x, double y)
{
    Substep s;
    s.x0.resize(3, 4);
    s.x0.col(0) = Vec3(0, 0, 0);
    s.x0.col(1) = Vec3(1, 0, 0);
    s.x0.col(2) = Vec3(0, 1, 0);
    s.x0.col(3) = Vec3(x, y, 1);
    s.x1 = s.x0;
    s.x1.col(3) = Vec3(x, y, -3);
    s.F = {{0, 1, 2}};
    return s;
}

TEST(ContinuousOracle, VertexThroughTriangleIsACrossingWithItsTime)
{
    const Substep s = falling_vertex(0.2, 0.3);
    const FrameVerdict v = judge(s);
    EXPECT_EQ(v.crossings, 1u);
    ASSERT_EQ(v.discrepancies.size(), 1u);
    const Discrepancy& d = v.discrepancies[0];
    EXPECT_EQ(d.kind, DiscrepancyKind::crossing);
    EXPECT_EQ(d.oracle, "continuous");
    EXPECT_EQ(d.frame, 7);
    EXPECT_EQ(d.substep, 3);
    EXPECT_EQ(d.ids, (std::vector<std::int64_t>{3, 0, 1, 2}));
    EXPECT_NEAR(d.time_of_impact, 0.25, 1e-16);  // z = 1 - 4t is 0 at t = 1/4
    ASSERT_EQ(d.coordinates.size(), 8u);
    EXPECT_EQ(d.coordinates[0], Vec3(0.2, 0.3, 1));   // the vertex at the start
    EXPECT_EQ(d.coordinates[4], Vec3(0.2, 0.3, -3));  // and at the end
    EXPECT_EQ(d.coordinates[6], Vec3(1, 0, 0));
    EXPECT_NE(d.detail.find("vertex 3"), std::string::npos);
    // The end-of-frame check counts nothing.
    FrameInput in;
    in.x = &s.x1;
    in.triangles = &s.F;
    FrameVerdict end;
    make_oracle("continuous")->check(in, end);
    EXPECT_EQ(end.crossings, 0u);
    EXPECT_TRUE(end.discrepancies.empty());
}

TEST(ContinuousOracle, VertexPassingBesideTheTriangleIsNone)
{
    const FrameVerdict v = judge(falling_vertex(0.6, 0.41));  // x + y = 1.01: just outside
    EXPECT_EQ(v.crossings, 0u);
    EXPECT_TRUE(v.discrepancies.empty());
}

TEST(ContinuousOracle, EdgeThroughEdgeIsACrossing)
{
    // A = (0, 1, 2) in y = 0 below z = 0; B = (3, 4, 5) in x = 0 above z = h, h from 1 to -0.5:
    // B's lower edge (3, 4) meets A's upper edge (0, 1) at the origin when h = 0, t = 2/3, and
    // then runs inside A; no vertex ever meets the other triangle.
    Substep s;
    s.x0.resize(3, 6);
    s.x0.col(0) = Vec3(-1, 0, 0);
    s.x0.col(1) = Vec3(1, 0, 0);
    s.x0.col(2) = Vec3(0, 0, -1);
    s.x0.col(3) = Vec3(0, -1, 1);
    s.x0.col(4) = Vec3(0, 1, 1);
    s.x0.col(5) = Vec3(0, 0, 2);
    s.x1 = s.x0;
    for (int v = 3; v < 6; ++v) s.x1(2, v) -= 1.5;
    s.F = {{0, 1, 2}, {3, 4, 5}};
    const FrameVerdict v = judge(s);
    EXPECT_EQ(v.crossings, 1u);
    ASSERT_EQ(v.discrepancies.size(), 1u);
    const Discrepancy& d = v.discrepancies[0];
    EXPECT_EQ(d.ids, (std::vector<std::int64_t>{0, 1, 3, 4}));
    EXPECT_NEAR(d.time_of_impact, 2.0 / 3.0, 1e-15);
    EXPECT_NE(d.detail.find("edge_edge"), std::string::npos);
    ASSERT_EQ(d.coordinates.size(), 8u);
    EXPECT_EQ(d.coordinates[2], Vec3(0, -1, 1));
    EXPECT_EQ(d.coordinates[6], Vec3(0, -1, -0.5));
}

TEST(ContinuousOracle, IncidentPrimitivesAreNeverCrossings)
{
    // A hinge, (0, 1, 2) and (1, 0, 3) sharing the edge (0, 1), folding 60 degrees, and a third
    // triangle sharing vertex 0 only. Every corner touches its own triangles and every edge its
    // adjacent edges at every t: none of those pairs is reported, and no other pair meets.
    Substep s;
    s.x0.resize(3, 6);
    s.x0.col(0) = Vec3(0, 0, 0);
    s.x0.col(1) = Vec3(1, 0, 0);
    s.x0.col(2) = Vec3(0.5, 1, 0);
    s.x0.col(3) = Vec3(0.5, -1, 0);
    s.x0.col(4) = Vec3(-1, 0, 0);
    s.x0.col(5) = Vec3(-1, -0.5, 0);
    s.x1 = s.x0;
    s.x1.col(3) = Vec3(0.5, -0.5, 0.8660254037844386);
    s.F = {{0, 1, 2}, {1, 0, 3}, {0, 4, 5}};
    EXPECT_EQ(judge(s).crossings, 0u);
    s.x1 = s.x0;  // standing still, flat
    EXPECT_EQ(judge(s).crossings, 0u);
}

TEST(ContinuousOracle, TranslatingFlatSheetHasNoCrossing)
{
    const int n = 12;
    Substep s;
    s.x0.resize(3, n * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) s.x0.col(j * n + i) = Vec3(0.1 * i, 0.1 * j, 0.0);
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
            s.F.push_back({a, b, d});
            s.F.push_back({a, d, c});
        }
    auto oracle = make_oracle("continuous");
    FrameVerdict v;
    for (int step = 0; step < 8; ++step) {  // one oracle over several substeps, as in a run
        s.x1 = s.x0;
        s.x1.colwise() += Vec3(0.03, -0.02, 0.05);
        SubstepInput in = s.in();
        in.substep = step;
        oracle->check_substep(in, v);
        s.x0 = s.x1;
    }
    EXPECT_EQ(v.crossings, 0u);
    EXPECT_TRUE(v.discrepancies.empty());
}

// Resting contact: touching at t = 0 is a crossing at t = 0 (find_crossings' semantics), also
// when the vertex then leaves; arriving only at the end is one at t = 1.
TEST(ContinuousOracle, TouchingAtTheStartIsACrossingAtTimeZero)
{
    Substep rest = falling_vertex(0.25, 0.25);
    rest.x0.col(3) = Vec3(0.25, 0.25, 0);
    rest.x1.col(3) = Vec3(0.25, 0.25, 1);  // leaves upward
    const FrameVerdict leaving = judge(rest);
    ASSERT_EQ(leaving.discrepancies.size(), 1u);
    EXPECT_EQ(leaving.discrepancies[0].time_of_impact, 0.0);
    rest.x1 = rest.x0;  // stays
    const FrameVerdict staying = judge(rest);
    ASSERT_EQ(staying.discrepancies.size(), 1u);
    EXPECT_EQ(staying.discrepancies[0].time_of_impact, 0.0);
    // Edge-edge: two crossed edges of two triangles touching at the start.
    Substep ee;
    ee.x0.resize(3, 6);
    ee.x0.col(0) = Vec3(-1, 0, 0);
    ee.x0.col(1) = Vec3(1, 0, 0);
    ee.x0.col(2) = Vec3(0, 0, -1);
    ee.x0.col(3) = Vec3(0, -1, 0);
    ee.x0.col(4) = Vec3(0, 1, 0);
    ee.x0.col(5) = Vec3(0, 0, 1);
    ee.x1 = ee.x0;
    for (int v = 3; v < 6; ++v) ee.x1(2, v) += 0.5;  // B rises away from A
    ee.F = {{0, 1, 2}, {3, 4, 5}};
    const FrameVerdict touch = judge(ee);
    ASSERT_EQ(touch.discrepancies.size(), 1u);
    EXPECT_EQ(touch.discrepancies[0].ids, (std::vector<std::int64_t>{0, 1, 3, 4}));
    EXPECT_EQ(touch.discrepancies[0].time_of_impact, 0.0);

    Substep arriving = falling_vertex(0.25, 0.25);
    arriving.x1.col(3) = Vec3(0.25, 0.25, 0);  // from z = 1 down onto the triangle at t = 1
    const FrameVerdict end = judge(arriving);
    ASSERT_EQ(end.discrepancies.size(), 1u);
    EXPECT_EQ(end.discrepancies[0].time_of_impact, 1.0);
}

// A resting contact is counted once, in the substep where it began: the substep after an arrival
// at t = 1 starts touching and reports nothing; a contact present in the very first substep the
// oracle judges is reported at t = 0.
TEST(ContinuousOracle, RestingContactIsCountedWhereItBegan)
{
    auto oracle = make_oracle("continuous");
    Substep arriving = falling_vertex(0.25, 0.25);
    arriving.x1.col(3) = Vec3(0.25, 0.25, 0);
    FrameVerdict v;
    oracle->check_substep(arriving.in(), v);
    ASSERT_EQ(v.crossings, 1u);
    EXPECT_EQ(v.discrepancies.at(0).time_of_impact, 1.0);
    Substep resting = arriving;
    resting.x0 = arriving.x1;  // the next substep starts where this one ended
    resting.x1 = resting.x0;
    for (int k = 0; k < 3; ++k) {
        FrameVerdict again;
        oracle->check_substep(resting.in(), again);
        EXPECT_EQ(again.crossings, 0u) << "substep " << k;
        EXPECT_TRUE(again.discrepancies.empty());
    }
    // The vertex is pushed through the triangle from resting on it: the contact began earlier.
    Substep through = resting;
    through.x1.col(3) = Vec3(0.25, 0.25, -1);
    FrameVerdict pushed;
    oracle->check_substep(through.in(), pushed);
    EXPECT_EQ(pushed.crossings, 0u);
    // It leaves below and comes back up through the triangle: a new contact, counted.
    Substep below = falling_vertex(0.25, 0.25);
    below.x0.col(3) = Vec3(0.25, 0.25, -1);
    below.x1.col(3) = Vec3(0.25, 0.25, 1);
    FrameVerdict back;
    oracle->check_substep(below.in(), back);
    ASSERT_EQ(back.crossings, 1u);
    EXPECT_EQ(back.discrepancies.at(0).time_of_impact, 0.5);
}

TEST(ContinuousOracle, BadSubstepInputIsAnInputError)
{
    Substep s = falling_vertex(0.2, 0.3);
    auto oracle = make_oracle("continuous");
    FrameVerdict v;
    SubstepInput in = s.in();
    in.x_end = nullptr;
    EXPECT_THROW(oracle->check_substep(in, v), InputError);
    s.x1(0, 3) = std::numeric_limits<double>::infinity();
    EXPECT_THROW(oracle->check_substep(s.in(), v), InputError);
    s.x1.conservativeResize(3, 3);
    EXPECT_THROW(oracle->check_substep(s.in(), v), InputError);
}

}  // namespace
}  // namespace fixdec::oracle
