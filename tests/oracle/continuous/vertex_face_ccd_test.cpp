// Exact vertex-face continuous check: hand-built cases with answers derived by hand, degenerate
// inputs, argument-order and time-reversal invariance, and randomized cross-checks.
#include "oracle/continuous/vertex_face_ccd.hpp"

#include "ccd_test_support.hpp"
#include "core/types.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace fixdec::oracle {
namespace {

using namespace test_support;

std::optional<double> first(const Query& q)
{
    return vertex_face_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
}

bool hit(const Query& q) { return vertex_face_ccd(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]); }

// The face's corners in every order describe the same face.
std::vector<Query> face_permutations(const Query& q)
{
    std::vector<Query> out;
    std::array<int, 3> perm{1, 2, 3};
    do {
        out.push_back({q[0], q[perm[0]], q[perm[1]], q[perm[2]], q[4], q[perm[0] + 4], q[perm[1] + 4], q[perm[2] + 4]});
    } while (std::next_permutation(perm.begin(), perm.end()));
    return out;
}

const CcdUnderTest vertex_face{
    first, hit,
    [](const std::array<Vec3, 8>& d) { return vertex_face_ccd(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]); },
    static_point_triangle, face_permutations};

// The answer (and the first-contact time) may not depend on the order of the face's corners.
void expect_same_under_face_permutations(const Query& q) { expect_same_under_reordering(vertex_face, q); }

// Static triangle (0,0,0), (1,0,0), (0,1,0) and a point moving from p0 to p1.
Query static_triangle(const RationalPoint& p0, const RationalPoint& p1)
{
    const RationalPoint a = pt(0, 0, 0), b = pt(1, 0, 0), c = pt(0, 1, 0);
    return {p0, a, b, c, p1, a, b, c};
}

TEST(VertexFaceCcd, PointThroughCentreHitsAtHalfTime)
{
    const Query q = static_triangle(pt(Rational(1, 3), Rational(1, 3), 1), pt(Rational(1, 3), Rational(1, 3), -1));
    ASSERT_TRUE(first(q).has_value());
    EXPECT_DOUBLE_EQ(*first(q), 0.5);
    expect_same_under_face_permutations(q);
}

TEST(VertexFaceCcd, ParallelMotionAboveMisses)
{
    const Query q =
        static_triangle(pt(Rational(1, 5), Rational(1, 5), tiny), pt(Rational(9, 10), Rational(1, 10), tiny));
    EXPECT_FALSE(hit(q));
    expect_same_under_face_permutations(q);
    // Triangle and point translating together in the plane's directions, the point a hair
    // above it (a z shift would round 1e-300 away: the check is exact for the doubles given).
    const Vec3 d(0.3, -0.2, 0.0);
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), p(0.25, 0.25, 1e-300);
    EXPECT_FALSE(vertex_face_ccd(p, a, b, c, Vec3(p + d), Vec3(a + d), Vec3(b + d), Vec3(c + d)));
}

TEST(VertexFaceCcd, TouchingExactlyAtTheEndHitsAndStoppingShortMisses)
{
    const Query touch = static_triangle(pt(Rational(1, 4), Rational(1, 4), 1), pt(Rational(1, 4), Rational(1, 4), 0));
    ASSERT_TRUE(first(touch).has_value());
    EXPECT_DOUBLE_EQ(*first(touch), 1.0);
    expect_same_under_face_permutations(touch);
    const Query short_of =
        static_triangle(pt(Rational(1, 4), Rational(1, 4), 1), pt(Rational(1, 4), Rational(1, 4), tiny));
    EXPECT_FALSE(hit(short_of));
    // Touching at the start.
    const Query start = static_triangle(pt(Rational(1, 4), Rational(1, 4), 0), pt(Rational(1, 4), Rational(1, 4), 1));
    ASSERT_TRUE(first(start).has_value());
    EXPECT_DOUBLE_EQ(*first(start), 0.0);
}

TEST(VertexFaceCcd, CrossingExactlyAtAnEdgeOrACornerHits)
{
    const Query edge = static_triangle(pt(Rational(1, 2), 0, 1), pt(Rational(1, 2), 0, -1));
    EXPECT_TRUE(hit(edge));
    expect_same_under_face_permutations(edge);
    const Query hyp = static_triangle(pt(Rational(1, 2), Rational(1, 2), -1), pt(Rational(1, 2), Rational(1, 2), 3));
    ASSERT_TRUE(first(hyp).has_value());
    EXPECT_DOUBLE_EQ(*first(hyp), 0.25);
    expect_same_under_face_permutations(hyp);
    const Query corner = static_triangle(pt(1, 0, 1), pt(1, 0, -1));
    EXPECT_TRUE(hit(corner));
    expect_same_under_face_permutations(corner);
    const Query outside_edge = static_triangle(pt(Rational(1, 2), -tiny, 1), pt(Rational(1, 2), -tiny, -1));
    EXPECT_FALSE(hit(outside_edge));
    expect_same_under_face_permutations(outside_edge);
    const Query outside_corner = static_triangle(pt(1 + tiny, 0, 1), pt(1 + tiny, 0, -1));
    EXPECT_FALSE(hit(outside_corner));
}

// A face whose normal turns while the point rises: coplanarity 18 t^2 - 6 t + 1/4 = 0, i.e.
// t = (2 -/+ sqrt 2) / 12, both irrational. Derivation: a = (-1,-1,0), b = (2,-1,0),
// c(t) = (-1, 2, 1 - 3t) give n = (0, -3 (1 - 3t), 9); p(t) = (x, -1 + 2t, 1/36) gives
// n . (p - a) = -3 (1 - 3t) 2t + 9/36. The face's xy shadow is the fixed triangle
// (-1,-1), (2,-1), (-1,2), so the point is inside iff its xy is.
TEST(VertexFaceCcd, IrrationalContactTimeIsDecidedExactly)
{
    const RationalPoint a = pt(-1, -1, 0), b = pt(2, -1, 0), c0 = pt(-1, 2, 1), c1 = pt(-1, 2, -2);
    const Rational h(1, 36);
    const Query inside{pt(0, -1, h), a, b, c0, pt(0, 1, h), a, b, c1};
    const auto t = first(inside);
    ASSERT_TRUE(t.has_value());
    EXPECT_NEAR(*t, (2.0 - std::sqrt(2.0)) / 12.0, 1e-15);
    expect_same_under_face_permutations(inside);
    // Same coplanarity roots (x does not enter f since n_x = 0), shadow outside: x = 3.
    const Query outside{pt(3, -1, h), a, b, c0, pt(3, 1, h), a, b, c1};
    EXPECT_FALSE(hit(outside));
    expect_same_under_face_permutations(outside);
}

TEST(VertexFaceCcd, CoplanarSlidingEntersThroughTheBoundary)
{
    const Query enters = static_triangle(pt(-1, Rational(1, 4), 0), pt(1, Rational(1, 4), 0));
    ASSERT_TRUE(first(enters).has_value());
    EXPECT_DOUBLE_EQ(*first(enters), 0.5);
    expect_same_under_face_permutations(enters);
    const Query misses = static_triangle(pt(2, 2, 0), pt(3, 1, 0));
    EXPECT_FALSE(hit(misses));
    expect_same_under_face_permutations(misses);
    // Grazing the corner (1,0,0) only, then a hair beside it.
    const Query corner = static_triangle(pt(1, -1, 0), pt(1, 1, 0));
    ASSERT_TRUE(first(corner).has_value());
    EXPECT_DOUBLE_EQ(*first(corner), 0.5);
    expect_same_under_face_permutations(corner);
    EXPECT_FALSE(hit(static_triangle(pt(1 + tiny, -1, 0), pt(1 + tiny, 1, 0))));
    // Sliding along the hypotenuse line x + y = 1 from outside: meets b at t = 1/2.
    const Query along = static_triangle(pt(2, -1, 0), pt(0, 1, 0));
    ASSERT_TRUE(first(along).has_value());
    EXPECT_DOUBLE_EQ(*first(along), 0.5);
    // The triangle moves in its plane and sweeps over a resting point.
    const RationalPoint p = pt(5, Rational(1, 4), 0);
    const Query sweep{p, pt(0, 0, 0), pt(1, 0, 0), pt(0, 1, 0), p, pt(8, 0, 0), pt(9, 0, 0), pt(8, 1, 0)};
    ASSERT_TRUE(first(sweep).has_value());
    // Edge bc, x + y = 1 + 8t, reaches (5, 1/4) when 5 + 1/4 = 1 + 8t.
    EXPECT_NEAR(*first(sweep), 4.25 / 8.0, 1e-15);
    expect_same_under_face_permutations(sweep);
}

// Cloth at rest: a point lying inside the face at t = 0 and staying in its plane is a contact
// from the start (static touching), whatever it does afterwards.
TEST(VertexFaceCcd, PointRestingInTheFaceIsContactAtTheStart)
{
    const RationalPoint p = pt(Rational(1, 4), Rational(1, 4), 0);
    const Query resting = static_triangle(p, p);
    ASSERT_TRUE(first(resting).has_value());
    EXPECT_DOUBLE_EQ(*first(resting), 0.0);
    expect_same_under_face_permutations(resting);
    const Query leaving = static_triangle(p, pt(5, 5, 0));
    ASSERT_TRUE(first(leaving).has_value());
    EXPECT_DOUBLE_EQ(*first(leaving), 0.0);
    expect_same_under_face_permutations(leaving);
}

TEST(VertexFaceCcd, DegenerateTrianglesAreTheirEdges)
{
    // Collinear corners: the triangle is the segment [0, 2] on the x axis.
    const RationalPoint a = pt(0, 0, 0), b = pt(1, 0, 0), c = pt(2, 0, 0);
    const Query through{pt(Rational(3, 2), 0, 1), a, b, c, pt(Rational(3, 2), 0, -1), a, b, c};
    ASSERT_TRUE(first(through).has_value());
    EXPECT_DOUBLE_EQ(*first(through), 0.5);
    expect_same_under_face_permutations(through);
    const Query beside{pt(Rational(3, 2), Rational(1, 10), 1),  a, b, c,
                       pt(Rational(3, 2), Rational(1, 10), -1), a, b, c};
    EXPECT_FALSE(hit(beside));
    expect_same_under_face_permutations(beside);
    const Query beyond{pt(3, 0, 1), a, b, c, pt(3, 0, -1), a, b, c};
    EXPECT_FALSE(hit(beyond));
    // All three corners coincide: the face is a point.
    const RationalPoint o = pt(1, 1, 1);
    const Query at_point{pt(1, 1, 0), o, o, o, pt(1, 1, 4), o, o, o};
    ASSERT_TRUE(first(at_point).has_value());
    EXPECT_DOUBLE_EQ(*first(at_point), 0.25);
    expect_same_under_face_permutations(at_point);
    EXPECT_FALSE(hit({pt(1, 1 + tiny, 0), o, o, o, pt(1, 1 + tiny, 4), o, o, o}));
    // The vertex coincides with a corner throughout (static contact), and all 8 points equal.
    EXPECT_TRUE(hit(static_triangle(pt(0, 1, 0), pt(0, 1, 0))));
    EXPECT_TRUE(hit({o, o, o, o, o, o, o, o}));
}

// The face flattens to a segment exactly when the point passes its plane: c(t) = (1, 1 - 2t, 0)
// is collinear with a = (0,0,0), b = (2,0,0) at t = 1/2, when p(t) = (x, 0, 1 - 2t) reaches z = 0.
TEST(VertexFaceCcd, FaceCollapsingAtTheMomentOfContact)
{
    const RationalPoint a = pt(0, 0, 0), b = pt(2, 0, 0);
    const Query on{pt(Rational(3, 2), 0, 1), a, b, pt(1, 1, 0), pt(Rational(3, 2), 0, -1), a, b, pt(1, -1, 0)};
    ASSERT_TRUE(first(on).has_value());
    EXPECT_DOUBLE_EQ(*first(on), 0.5);
    expect_same_under_face_permutations(on);
    const Query off{pt(Rational(5, 2), 0, 1), a, b, pt(1, 1, 0), pt(Rational(5, 2), 0, -1), a, b, pt(1, -1, 0)};
    EXPECT_FALSE(hit(off));
    expect_same_under_face_permutations(off);
}

TEST(VertexFaceCcd, DoubleInputIsConvertedExactlyAndNonFiniteIsRejected)
{
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    // 0.1 is not 1/10 in binary; the check is exact for the double, and the point hits.
    EXPECT_TRUE(vertex_face_ccd(Vec3(0.1, 0.1, 1), a, b, c, Vec3(0.1, 0.1, -1), a, b, c));
    const double below = std::nextafter(0.0, -1.0);
    EXPECT_FALSE(vertex_face_ccd(Vec3(0.5, below, 1), a, b, c, Vec3(0.5, below, -1), a, b, c));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(vertex_face_ccd(Vec3(nan, 0, 0), a, b, c, Vec3(0, 0, 0), a, b, c), InputError);
    EXPECT_THROW(vertex_face_first_contact(Vec3(0, 0, 0), a, b, c, Vec3(0, 0, 0), a, b,
                                           Vec3(std::numeric_limits<double>::infinity(), 0, 0)),
                 InputError);
}

// Random queries on a coarse integer grid (coplanar, collinear and coincident configurations
// galore), checked by the shared harness (ccd_test_support.hpp).
TEST(VertexFaceCcd, RandomDegenerateQueriesAreConsistent)
{
    const std::array<std::array<Rational, 3>, 3> m{{{0, 2, 1}, {Rational(1, 3), 0, 0}, {1, -1, 5}}};
    expect_random_degenerate_queries_consistent(vertex_face, 20240611, m, pt(Rational(7, 5), -3, Rational(1, 9)));
}

// Constructed contacts: random face trajectories, a random time t* (0 and 1 included) and
// barycentric weights (some zero: edges and corners); the point's end position is solved so that
// it sits exactly at those weights at t*. The check must report a contact at or before t*.
TEST(VertexFaceCcd, ConstructedContactsAreAlwaysFound)
{
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> tnum(0, 8), w(0, 3);
    for (int k = 0; k < 300; ++k) {
        Query q;
        for (auto& p : q) p = random_point(rng, 4, 2);
        const Rational ts(tnum(rng), 8);
        std::array<Rational, 3> wt{w(rng), w(rng), w(rng)};
        if (sgn(wt[0] + wt[1] + wt[2]) == 0) wt[0] = 1;
        const Rational sum = wt[0] + wt[1] + wt[2];
        RationalPoint target;
        for (int i = 0; i < 3; ++i)
            target[i] =
                (wt[0] * lerp(q[1], q[5], ts)[i] + wt[1] * lerp(q[2], q[6], ts)[i] + wt[2] * lerp(q[3], q[7], ts)[i]) /
                sum;
        if (sgn(ts) == 0) {
            q[0] = target;
        } else {
            // (1 - t*) p0 + t* p1 = target
            for (int i = 0; i < 3; ++i) q[4][i] = (target[i] - (1 - ts) * q[0][i]) / ts;
        }
        const auto t = first(q);
        ASSERT_TRUE(t.has_value()) << "query " << k;
        EXPECT_LE(*t, ts.get_d() + 1e-15) << "query " << k;
        EXPECT_GE(*t, 0.0);
        EXPECT_TRUE(hit(reversed(q)));
    }
}

}  // namespace
}  // namespace fixdec::oracle
