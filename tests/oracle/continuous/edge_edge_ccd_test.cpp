// Exact edge-edge continuous check: hand-built cases with answers derived by hand, coplanar and
// parallel configurations, degenerate edges, argument-order and time-reversal invariance, and
// randomized cross-checks.
#include "oracle/continuous/edge_edge_ccd.hpp"

#include "ccd_test_support.hpp"
#include "core/types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace fixdec::oracle {
namespace {

using namespace test_support;

std::optional<double> first(const Query& q)
{
    return edge_edge_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
}

bool hit(const Query& q) { return edge_edge_ccd(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]); }

Query swapped_edges(const Query& q) { return {q[2], q[3], q[0], q[1], q[6], q[7], q[4], q[5]}; }
Query flipped_a(const Query& q) { return {q[1], q[0], q[2], q[3], q[5], q[4], q[6], q[7]}; }
Query flipped_b(const Query& q) { return {q[0], q[1], q[3], q[2], q[4], q[5], q[7], q[6]}; }

const CcdUnderTest edge_edge{
    first, hit,
    [](const std::array<Vec3, 8>& d) { return edge_edge_ccd(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]); },
    static_segment_segment,
    [](const Query& q) {
        return std::vector<Query>{swapped_edges(q), flipped_a(q), flipped_b(q), flipped_a(swapped_edges(q))};
    }};

// Swapping the edges, or the ends of either edge, may not change the answer or the time.
void expect_same_under_reordering(const Query& q) { test_support::expect_same_under_reordering(edge_edge, q); }

// Edge a fixed on the x axis from -1 to 1; edge b moves from (b0, b1) to (c0, c1).
Query fixed_a(const RationalPoint& b0, const RationalPoint& b1, const RationalPoint& c0, const RationalPoint& c1)
{
    const RationalPoint a0 = pt(-1, 0, 0), a1 = pt(1, 0, 0);
    return {a0, a1, b0, b1, a0, a1, c0, c1};
}

TEST(EdgeEdgeCcd, CrossingEdgesHitAtTheCrossingTime)
{
    const Query q = fixed_a(pt(0, -1, 1), pt(0, 1, 1), pt(0, -1, -3), pt(0, 1, -3));
    ASSERT_TRUE(first(q).has_value());
    EXPECT_DOUBLE_EQ(*first(q), 0.25);
    expect_same_under_reordering(q);
    // Passing beyond a's end point misses; passing exactly over it touches.
    EXPECT_FALSE(hit(fixed_a(pt(1 + tiny, -1, 1), pt(1 + tiny, 1, 1), pt(1 + tiny, -1, -1), pt(1 + tiny, 1, -1))));
    const Query end = fixed_a(pt(1, -1, 1), pt(1, 1, 1), pt(1, -1, -1), pt(1, 1, -1));
    EXPECT_TRUE(hit(end));
    expect_same_under_reordering(end);
    // b's end point reaches a's interior exactly at t = 1 (a T junction), or stops short.
    const Query t_junction = fixed_a(pt(0, 1, 1), pt(0, 1, 2), pt(0, 0, 0), pt(0, 0, 1));
    ASSERT_TRUE(first(t_junction).has_value());
    EXPECT_DOUBLE_EQ(*first(t_junction), 1.0);
    expect_same_under_reordering(t_junction);
    EXPECT_FALSE(hit(fixed_a(pt(0, 1, 1), pt(0, 1, 2), pt(0, tiny, 0), pt(0, tiny, 1))));
}

TEST(EdgeEdgeCcd, ParallelEdgesInParallelPlanesMiss)
{
    const Query q = fixed_a(pt(-1, 0, 1), pt(1, 0, 1), pt(3, 2, tiny), pt(5, 2, tiny));
    EXPECT_FALSE(hit(q));
    expect_same_under_reordering(q);
    // Skew edges moving together (translation) never meet.
    const RationalPoint d = pt(Rational(3, 7), -2, 5);
    const Query skew{pt(-1, 0, 0),
                     pt(1, 0, 0),
                     pt(0, -1, 1),
                     pt(0, 1, 1),
                     pt(-1 + d[0], d[1], d[2]),
                     pt(1 + d[0], d[1], d[2]),
                     pt(d[0], -1 + d[1], 1 + d[2]),
                     pt(d[0], 1 + d[1], 1 + d[2])};
    EXPECT_FALSE(hit(skew));
}

TEST(EdgeEdgeCcd, CoplanarCrossingAndParallelCases)
{
    // Coplanar, not parallel: b (vertical in the plane z = 0) sweeps over a from x = 3 to
    // x = -3; its x is 3 - 6t and first meets a's end x = 1 at t = 1/3.
    const Query sweep = fixed_a(pt(3, -1, 0), pt(3, 1, 0), pt(-3, -1, 0), pt(-3, 1, 0));
    ASSERT_TRUE(first(sweep).has_value());
    EXPECT_NEAR(*first(sweep), 1.0 / 3.0, 1e-15);
    expect_same_under_reordering(sweep);
    // Coplanar, not parallel, never meeting.
    const Query apart = fixed_a(pt(3, -1, 0), pt(3, 1, 0), pt(2, 1, 0), pt(2, 3, 0));
    EXPECT_FALSE(hit(apart));
    expect_same_under_reordering(apart);
    // Collinear, b slides along the x axis from [2, 3] to [0, 1]: b0 = 2 - 2t meets a1 = 1 at 1/2.
    const Query collinear = fixed_a(pt(2, 0, 0), pt(3, 0, 0), pt(0, 0, 0), pt(1, 0, 0));
    ASSERT_TRUE(first(collinear).has_value());
    EXPECT_DOUBLE_EQ(*first(collinear), 0.5);
    expect_same_under_reordering(collinear);
    // Collinear, stopping a hair short.
    EXPECT_FALSE(hit(fixed_a(pt(2, 0, 0), pt(3, 0, 0), pt(1 + tiny, 0, 0), pt(2 + tiny, 0, 0))));
    // Parallel in the plane: approaching but not reaching, and reaching exactly at t = 1.
    const Query near = fixed_a(pt(-1, 1, 0), pt(1, 1, 0), pt(-1, tiny, 0), pt(1, tiny, 0));
    EXPECT_FALSE(hit(near));
    expect_same_under_reordering(near);
    const Query reach = fixed_a(pt(-1, 1, 0), pt(1, 1, 0), pt(0, 0, 0), pt(2, 0, 0));
    ASSERT_TRUE(first(reach).has_value());
    EXPECT_DOUBLE_EQ(*first(reach), 1.0);
    expect_same_under_reordering(reach);
}

// Crossing at t = 0 and sliding within the plane while still crossing: contact from the start.
TEST(EdgeEdgeCcd, CoplanarCrossingAtTheStartIsContact)
{
    const Query q = fixed_a(pt(0, -1, 0), pt(0, 1, 0), pt(Rational(1, 2), -1, 0), pt(Rational(1, 2), 1, 0));
    ASSERT_TRUE(first(q).has_value());
    EXPECT_DOUBLE_EQ(*first(q), 0.0);
    expect_same_under_reordering(q);
}

TEST(EdgeEdgeCcd, DegenerateEdges)
{
    // b is a single point moving through a's interior, or beside it.
    const Query point_through = fixed_a(pt(Rational(1, 2), 0, 1), pt(Rational(1, 2), 0, 1), pt(Rational(1, 2), 0, -1),
                                        pt(Rational(1, 2), 0, -1));
    ASSERT_TRUE(first(point_through).has_value());
    EXPECT_DOUBLE_EQ(*first(point_through), 0.5);
    expect_same_under_reordering(point_through);
    const Query point_beside = fixed_a(pt(Rational(1, 2), tiny, 1), pt(Rational(1, 2), tiny, 1),
                                       pt(Rational(1, 2), tiny, -1), pt(Rational(1, 2), tiny, -1));
    EXPECT_FALSE(hit(point_beside));
    expect_same_under_reordering(point_beside);
    // Both edges are points: they meet iff the two points coincide at some time.
    const Query points_meet{pt(0, 0, 0), pt(0, 0, 0), pt(2, 2, 2), pt(2, 2, 2),
                            pt(2, 2, 2), pt(2, 2, 2), pt(0, 0, 0), pt(0, 0, 0)};
    ASSERT_TRUE(first(points_meet).has_value());
    EXPECT_DOUBLE_EQ(*first(points_meet), 0.5);
    EXPECT_FALSE(hit({pt(0, 0, 0), pt(0, 0, 0), pt(2, 2, 2), pt(2, 2, 2), pt(2, 2, 2), pt(2, 2, 2), pt(0, 0, tiny),
                      pt(0, 0, tiny)}));
    // An edge that collapses to a point exactly when it reaches the other edge.
    const Query collapsing{pt(-1, 0, 0), pt(1, 0, 0), pt(0, -1, 1), pt(0, 1, 1),
                           pt(-1, 0, 0), pt(1, 0, 0), pt(0, 1, -1), pt(0, -1, -1)};
    ASSERT_TRUE(first(collapsing).has_value());
    EXPECT_DOUBLE_EQ(*first(collapsing), 0.5);
    expect_same_under_reordering(collapsing);
    // Identical edges, and all 8 points equal: contact at t = 0.
    const Query same = fixed_a(pt(-1, 0, 0), pt(1, 0, 0), pt(-1, 0, 5), pt(1, 0, 5));
    ASSERT_TRUE(first(same).has_value());
    EXPECT_DOUBLE_EQ(*first(same), 0.0);
    const RationalPoint o = pt(3, 1, 2);
    EXPECT_TRUE(hit({o, o, o, o, o, o, o, o}));
}

TEST(EdgeEdgeCcd, DoubleInputIsConvertedExactlyAndNonFiniteIsRejected)
{
    const Vec3 a0(-1, 0, 0), a1(1, 0, 0);
    EXPECT_TRUE(edge_edge_ccd(a0, a1, Vec3(0.1, -1, 1), Vec3(0.1, 1, 1), a0, a1, Vec3(0.1, -1, -1), Vec3(0.1, 1, -1)));
    const double off = std::nextafter(1.0, 2.0);
    EXPECT_FALSE(edge_edge_ccd(a0, a1, Vec3(off, -1, 1), Vec3(off, 1, 1), a0, a1, Vec3(off, -1, -1), Vec3(off, 1, -1)));
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(edge_edge_ccd(a0, a1, Vec3(0, inf, 0), a1, a0, a1, a0, a1), InputError);
}

// Random queries on a coarse integer grid, checked by the shared harness (ccd_test_support.hpp).
TEST(EdgeEdgeCcd, RandomDegenerateQueriesAreConsistent)
{
    const std::array<std::array<Rational, 3>, 3> m{{{1, 1, 0}, {0, Rational(-2, 3), 0}, {4, 0, 1}}};
    expect_random_degenerate_queries_consistent(edge_edge, 99, m, pt(-1, Rational(5, 2), Rational(1, 7)));
}

// Constructed contacts: random trajectories for a and for b's first end; a random time t* and
// parameters u, w in [0, 1] (ends included); b's other end at t1 is solved so that
// a(u) = b(w) at t*. The check must report contact at or before t*.
TEST(EdgeEdgeCcd, ConstructedContactsAreAlwaysFound)
{
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> eighth(0, 8), quarter(0, 4);
    for (int k = 0; k < 300; ++k) {
        Query q;
        for (auto& p : q) p = random_point(rng, 4, 2);
        const Rational ts(eighth(rng), 8);
        const Rational u(quarter(rng), 4);
        Rational w(quarter(rng), 4);
        if (sgn(w) == 0) w = 1;  // b1 must carry weight to be solvable
        const RationalPoint contact = lerp(lerp(q[0], q[4], ts), lerp(q[1], q[5], ts), u);
        const RationalPoint b0 = lerp(q[2], q[6], ts);
        // (1 - w) b0(t*) + w b1(t*) = contact, b1(t*) = (1 - t*) b1_t0 + t* b1_t1.
        RationalPoint b1;
        for (int i = 0; i < 3; ++i) b1[i] = (contact[i] - (1 - w) * b0[i]) / w;
        if (sgn(ts) == 0) {
            q[3] = b1;
        } else {
            for (int i = 0; i < 3; ++i) q[7][i] = (b1[i] - (1 - ts) * q[3][i]) / ts;
        }
        const auto t = first(q);
        ASSERT_TRUE(t.has_value()) << "query " << k;
        EXPECT_LE(*t, ts.get_d() + 1e-15) << "query " << k;
        EXPECT_TRUE(hit(reversed(q)));
        EXPECT_TRUE(hit(swapped_edges(q)));
    }
}

}  // namespace
}  // namespace fixdec::oracle
