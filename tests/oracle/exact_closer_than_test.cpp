// The exact "closer than r" decisions, checked against an independent exact computation (CGAL's
// Epeck squared_distance compared with r^2 in exact arithmetic) on random and degenerate
// configurations, at thresholds one part in 2^40 either side, in every argument order.
#include "oracle/exact_closer_than.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fixdec::oracle {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

EK::Point_3 ep(const Vec3& v) { return EK::Point_3(v[0], v[1], v[2]); }
EK::FT r2(double r) { return EK::FT(r) * EK::FT(r); }

bool epeck_point_segment(const Vec3& p, const Vec3& a, const Vec3& b, double r)
{
    if (a == b) return CGAL::squared_distance(ep(p), ep(a)) < r2(r);
    return CGAL::squared_distance(ep(p), EK::Segment_3(ep(a), ep(b))) < r2(r);
}

bool epeck_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double r)
{
    if (CGAL::collinear(ep(a), ep(b), ep(c)))
        return epeck_point_segment(p, a, b, r) || epeck_point_segment(p, b, c, r) || epeck_point_segment(p, c, a, r);
    return CGAL::squared_distance(ep(p), EK::Triangle_3(ep(a), ep(b), ep(c))) < r2(r);
}

bool epeck_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, double r)
{
    if (p0 == p1) return epeck_point_segment(p0, q0, q1, r);
    if (q0 == q1) return epeck_point_segment(q0, p0, p1, r);
    return CGAL::squared_distance(EK::Segment_3(ep(p0), ep(p1)), EK::Segment_3(ep(q0), ep(q1))) < r2(r);
}

const double below = 1.0 - std::ldexp(1.0, -40);
const double above = 1.0 + std::ldexp(1.0, -40);

TEST(ExactCloserThan, PointPointAtThresholdBothOrders)
{
    const double r = 0.01;
    for (double f : {below, above}) {
        const Vec3 p(0.3, 0.2, 0.1), q(0.3 + r * f, 0.2, 0.1);
        // 0.3 + r f is rounded, so the exact distance is whatever the doubles say: compare with
        // the independent exact answer.
        const bool expected = CGAL::squared_distance(ep(p), ep(q)) < r2(r);
        EXPECT_EQ(point_point_closer(p, q, r), expected);
        EXPECT_EQ(point_point_closer(q, p, r), expected);
    }
    // Coordinates where the difference is exact: distance r*(1 -/+ 2^-40) exactly.
    EXPECT_TRUE(point_point_closer(Vec3(0, 0, 0), Vec3(0.01 * below, 0, 0), 0.01));
    EXPECT_FALSE(point_point_closer(Vec3(0, 0, 0), Vec3(0.01 * above, 0, 0), 0.01));
    EXPECT_FALSE(point_point_closer(Vec3(0, 0, 0), Vec3(0.01, 0, 0), 0.01));  // strictly closer only
    EXPECT_FALSE(point_point_closer(Vec3(1, 1, 1), Vec3(1, 1, 1), 0.0));
}

TEST(ExactCloserThan, PointTriangleAtThresholdInEveryRegion)
{
    const double r = 0.01;
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    for (double f : {below, above}) {
        const bool inside = f < 1.0;
        const double d = r * f;
        // Above the interior, beside an edge, beyond a vertex: the exact distance is d.
        for (const Vec3& p : {Vec3(0.25, 0.25, d), Vec3(0.5, -d, 0.0), Vec3(-d, 0.0, 0.0)}) {
            EXPECT_EQ(point_triangle_closer(p, a, b, c, r), inside) << p.transpose();
            // Every rotation of the triangle's vertices and both orientations.
            EXPECT_EQ(point_triangle_closer(p, b, c, a, r), inside);
            EXPECT_EQ(point_triangle_closer(p, c, a, b, r), inside);
            EXPECT_EQ(point_triangle_closer(p, a, c, b, r), inside);
        }
    }
}

TEST(ExactCloserThan, SegmentSegmentAtThresholdBothOrders)
{
    const double r = 0.01;
    for (double f : {below, above}) {
        const bool inside = f < 1.0;
        const double d = r * f;
        // Crossing skew segments d apart (interior closest points).
        const Vec3 p0(-1, 0, 0), p1(1, 0, 0), q0(0, -1, d), q1(0, 1, d);
        // Parallel segments d apart, overlapping.
        const Vec3 s0(0, 0, 0), s1(1, 0, 0), t0(0.5, d, 0), t1(2, d, 0);
        // Collinear segments with a gap d.
        const Vec3 u0(0, 0, 0), u1(1, 0, 0), w0(1 + d, 0, 0), w1(3, 0, 0);
        for (const auto& [x0, x1, y0, y1] : {std::array<Vec3, 4>{p0, p1, q0, q1}, std::array<Vec3, 4>{s0, s1, t0, t1},
                                             std::array<Vec3, 4>{u0, u1, w0, w1}}) {
            const bool exact = epeck_segment_segment(x0, x1, y0, y1, r);
            EXPECT_EQ(segment_segment_closer(x0, x1, y0, y1, r), exact);
            EXPECT_EQ(segment_segment_closer(y0, y1, x0, x1, r), exact);
            EXPECT_EQ(segment_segment_closer(x1, x0, y1, y0, r), exact);
            EXPECT_EQ(segment_segment_closer(y1, y0, x0, x1, r), exact);
        }
        EXPECT_EQ(segment_segment_closer(p0, p1, q0, q1, r), inside);
        EXPECT_EQ(segment_segment_closer(s0, s1, t0, t1, r), inside);
    }
    // Exactly r apart (interior closest points, parallel, collinear): not strictly closer.
    EXPECT_FALSE(segment_segment_closer(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, r), Vec3(0, 1, r), r));
    EXPECT_FALSE(segment_segment_closer(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, r, 0), Vec3(2, r, 0), r));
    EXPECT_FALSE(segment_segment_closer(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1.25, 0, 0), Vec3(3, 0, 0), 0.25));
    EXPECT_FALSE(point_triangle_closer(Vec3(0.25, 0.25, r), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), r));
}

TEST(ExactCloserThan, AgreesWithEpeckOnRandomNearThresholdConfigurations)
{
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    auto rv = [&] { return Vec3(u(rng), u(rng), u(rng)); };
    int checked = 0;
    for (int i = 0; i < 800; ++i) {
        const Vec3 p = rv(), a = rv(), b = rv(), c = rv(), q = rv();
        // A radius at the approximate distance itself, so the exact comparison is delicate.
        const double pt =
            std::sqrt(CGAL::to_double(CGAL::squared_distance(ep(p), EK::Triangle_3(ep(a), ep(b), ep(c)))));
        const double ss = std::sqrt(
            CGAL::to_double(CGAL::squared_distance(EK::Segment_3(ep(p), ep(q)), EK::Segment_3(ep(a), ep(b)))));
        for (double r : {pt, std::nextafter(pt, 1.0), std::nextafter(pt, 0.0), pt * below, pt * above, 0.004}) {
            const bool e = epeck_point_triangle(p, a, b, c, r);
            ASSERT_EQ(point_triangle_closer(p, a, b, c, r), e) << i;
            ASSERT_EQ(point_triangle_closer(p, c, a, b, r), e) << i;
            ASSERT_EQ(point_triangle_closer(p, b, a, c, r), e) << i;
            ++checked;
        }
        for (double r : {ss, std::nextafter(ss, 1.0), std::nextafter(ss, 0.0), ss * below, ss * above, 0.004}) {
            const bool e = epeck_segment_segment(p, q, a, b, r);
            ASSERT_EQ(segment_segment_closer(p, q, a, b, r), e) << i;
            ASSERT_EQ(segment_segment_closer(a, b, p, q, r), e) << i;
            ASSERT_EQ(segment_segment_closer(q, p, b, a, r), e) << i;
        }
        const double pp = std::sqrt(CGAL::to_double(CGAL::squared_distance(ep(p), ep(q))));
        for (double r : {pp, std::nextafter(pp, 1.0), std::nextafter(pp, 0.0)}) {
            const bool e = CGAL::squared_distance(ep(p), ep(q)) < r2(r);
            ASSERT_EQ(point_point_closer(p, q, r), e);
            ASSERT_EQ(point_point_closer(q, p, r), e);
        }
    }
    EXPECT_EQ(checked, 800 * 6);
}

TEST(ExactCloserThan, DegenerateTrianglesAndSegments)
{
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int> g(-3, 3);
    auto gv = [&] { return Vec3(0.1 * g(rng), 0.1 * g(rng), 0.1 * g(rng)); };
    for (int i = 0; i < 600; ++i) {
        const Vec3 p = gv(), a = gv(), b = gv();
        // Collinear triangle (c on the line ab), repeated vertices, zero-length segments: on an
        // integer-like grid many distances tie exactly with r.
        const Vec3 c = a + (b - a) * 2.0;
        for (double r : {0.1, 0.2, 0.3, std::sqrt(0.02), 0.25}) {
            ASSERT_EQ(point_triangle_closer(p, a, b, c, r), epeck_point_triangle(p, a, b, c, r)) << i;
            ASSERT_EQ(point_triangle_closer(p, a, a, b, r), epeck_point_triangle(p, a, a, b, r)) << i;
            const Vec3 q = gv(), s = gv();
            ASSERT_EQ(segment_segment_closer(p, p, q, s, r), epeck_segment_segment(p, p, q, s, r)) << i;
            ASSERT_EQ(segment_segment_closer(a, b, c, p, r), epeck_segment_segment(a, b, c, p, r)) << i;
            ASSERT_EQ(segment_segment_closer(a, b, c, c + (b - a), r), epeck_segment_segment(a, b, c, c + (b - a), r))
                << i;
        }
    }
}

TEST(ExactCloserThan, ApproximateDistancesAreFiniteAndClose)
{
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_DOUBLE_EQ(approx_point_triangle_distance(Vec3(0.2, 0.2, 0.5), a, b, c), 0.5);
    EXPECT_DOUBLE_EQ(approx_point_triangle_distance(Vec3(2, 0, 0), a, b, c), 1.0);
    EXPECT_DOUBLE_EQ(approx_point_triangle_distance(Vec3(2, 0, 0), a, a, a), 2.0);
    EXPECT_DOUBLE_EQ(approx_segment_segment_distance(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0.3), Vec3(0, 1, 0.3)),
                     0.3);
    EXPECT_DOUBLE_EQ(approx_segment_segment_distance(a, b, Vec3(0, 0.5, 0), Vec3(1, 0.5, 0)), 0.5);
    EXPECT_TRUE(std::isfinite(approx_segment_segment_distance(a, a, a, a)));
}

}  // namespace
}  // namespace fixdec::oracle
