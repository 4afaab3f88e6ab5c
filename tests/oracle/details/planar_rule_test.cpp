// The planar fast path (oracle/details/planar_rule.hpp) against the rule itself on CGAL's exact
// kernel (Epeck): triangle pairs on small lattices in each axis-aligned plane, scaled by an
// inexact spacing and offset (collinear, touching and overlapping configurations by the
// thousand), with no, one and two shared vertices; the exact 2D orientation against Epeck's on
// points that are collinear in exact arithmetic, or off it by one rounding.
#include "oracle/details/planar_rule.hpp"

#include "oracle/details/adjacency_rule.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <random>

namespace fixdec::oracle {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

bool rule_verdict(const Positions& V, const Triangle& a, const Triangle& b)
{
    return rule::triangles_intersect<EK>(a, b, [&](std::uint32_t i) { return EK::Point_3(V(0, i), V(1, i), V(2, i)); });
}

bool degenerate(const Positions& V, const Triangle& t)
{
    const auto p = [&](std::uint32_t i) { return EK::Point_3(V(0, i), V(1, i), V(2, i)); };
    return CGAL::collinear(p(t[0]), p(t[1]), p(t[2]));
}

TEST(PlanarRule, SameVerdictAsTheExactRuleOnLatticePairs)
{
    std::mt19937_64 rng(31);
    std::uniform_int_distribution<int> coord(0, 3), share(0, 2);
    const double h = 1.0 / 127.0, offset = 0.3;
    int counted[3][2] = {};  // by shared vertices: verdicts false / true
    for (int axis = 0; axis < 3; ++axis)
        for (int trial = 0; trial < 6000; ++trial) {
            Positions V(3, 6);
            const double plane = axis == 1 ? 0.0 : 0.25;  // the floor, and another plane
            for (int i = 0; i < 6; ++i) {
                const double s = offset + h * coord(rng), t = -offset + h * coord(rng);
                V(axis, i) = plane;
                V(axis == 0 ? 1 : 0, i) = s;
                V(axis == 2 ? 1 : 2, i) = t;
            }
            const int shared = share(rng);
            const Triangle a{0, 1, 2};
            Triangle b{3, 4, 5};
            if (shared >= 1) b[0] = 0;
            if (shared == 2) b[2] = 1;  // the edge (0, 1), the other way round
            if (degenerate(V, a) || degenerate(V, b)) continue;
            const std::optional<bool> fast = planar_triangles_intersect(V, a, b);
            ASSERT_TRUE(fast.has_value());
            const bool expected = rule_verdict(V, a, b);
            ASSERT_EQ(*fast, expected) << "axis " << axis << ", trial " << trial << ", shared " << shared;
            ++counted[shared][expected ? 1 : 0];
        }
    for (int s = 0; s < 3; ++s) {
        EXPECT_GT(counted[s][0], 300) << s;
        EXPECT_GT(counted[s][1], 300) << s;
    }
}

TEST(PlanarRule, LeavesOtherPairsToTheRule)
{
    Positions V(3, 6);
    V << 0, 1, 0, 0, 1, 0,  //
        0, 0, 1, 0, 0, 1,   //
        0, 0, 0, 0, 0, 0;
    ASSERT_TRUE(planar_triangles_intersect(V, {0, 1, 2}, {3, 4, 5}));
    EXPECT_TRUE(*planar_triangles_intersect(V, {0, 1, 2}, {3, 4, 5}));  // the same place twice
    V(0, 3) = 1e-300;                                                   // beyond the exact range
    EXPECT_FALSE(planar_triangles_intersect(V, {0, 1, 2}, {3, 4, 5}));
    V(0, 3) = 0.0;
    V(2, 5) = 0.1;  // not in one plane
    EXPECT_FALSE(planar_triangles_intersect(V, {0, 1, 2}, {3, 4, 5}));
}

TEST(PlanarRule, ExactOrientationOnNearlyCollinearPoints)
{
    std::mt19937_64 rng(37);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int signs[3] = {};
    for (int trial = 0; trial < 20000; ++trial) {
        // p + t (q - p) rounded: on the line pq up to one rounding of each coordinate.
        const double px = u(rng), py = u(rng), qx = u(rng) * 1e3, qy = u(rng) * 1e-3, t = u(rng);
        double rx = px + t * (qx - px), ry = py + t * (qy - py);
        if (trial % 3 == 0) {
            rx = px;  // exactly collinear: a shared x, or the same point
            ry = trial % 2 ? py : u(rng);
            if (trial % 2 == 0) {
                const double x = px;
                const int s = exact2d::orientation_sign(x, py, x, qy, x, ry);
                EXPECT_EQ(s, 0);
            }
        }
        const int s = exact2d::orientation_sign(px, py, qx, qy, rx, ry);
        const CGAL::Orientation o = CGAL::orientation(EK::Point_2(px, py), EK::Point_2(qx, qy), EK::Point_2(rx, ry));
        ASSERT_EQ(s, o == CGAL::LEFT_TURN ? 1 : o == CGAL::RIGHT_TURN ? -1 : 0) << trial;
        ++signs[s + 1];
    }
    EXPECT_GT(signs[0], 1000);
    EXPECT_GT(signs[1], 1000);
    EXPECT_GT(signs[2], 1000);
}

}  // namespace
}  // namespace fixdec::oracle
