// The one harness of the continuous-check tests (vertex-face and edge-edge alike): rational
// points, random small-integer queries (which are full of coplanar / collinear / coincident
// degeneracies), exact affine maps, simple static contact tests written independently of the
// library's algorithm (2D projection and orientation signs) to cross-check it at sampled rational
// times, and the invariance and randomized checks both kinds of query run (CcdUnderTest).
#pragma once

#include "core/types.hpp"
#include "oracle/continuous/rational_point.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <functional>
#include <optional>
#include <random>
#include <vector>

namespace fixdec::oracle::test_support {

using Query = std::array<RationalPoint, 8>;  // Sample-Queries row order

inline RationalPoint pt(const Rational& x, const Rational& y, const Rational& z) { return {x, y, z}; }

inline RationalPoint lerp(const RationalPoint& a, const RationalPoint& b, const Rational& t)
{
    RationalPoint r;
    for (int k = 0; k < 3; ++k) r[k] = a[k] + t * (b[k] - a[k]);
    return r;
}

inline RationalPoint sub(const RationalPoint& a, const RationalPoint& b)
{
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

inline RationalPoint cross3(const RationalPoint& a, const RationalPoint& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline Rational dot3(const RationalPoint& a, const RationalPoint& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Coordinates in {-range, ..., range} / den: small grids make exact degeneracies frequent.
inline RationalPoint random_point(std::mt19937& rng, int range, int den = 1)
{
    std::uniform_int_distribution<int> d(-range, range);
    return {Rational(d(rng), den), Rational(d(rng), den), Rational(d(rng), den)};
}

// The query with time reversed (t -> 1 - t): the t0 and t1 rows swap.
inline Query reversed(const Query& q) { return {q[4], q[5], q[6], q[7], q[0], q[1], q[2], q[3]}; }

// An exact invertible affine map x -> M x + b applied to every point.
inline Query mapped(const Query& q, const std::array<std::array<Rational, 3>, 3>& m, const RationalPoint& b)
{
    Query r;
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 3; ++k) r[i][k] = m[k][0] * q[i][0] + m[k][1] * q[i][1] + m[k][2] * q[i][2] + b[k];
    return r;
}

// Orientation of (a, b, c) after dropping coordinate `axis`.
inline int orient2(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c, int axis)
{
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const Rational d = (b[u] - a[u]) * (c[v] - a[v]) - (b[v] - a[v]) * (c[u] - a[u]);
    return sgn(d);
}

inline int dominant_axis(const RationalPoint& n)
{
    int best = 0;
    for (int k = 1; k < 3; ++k)
        if (abs(n[k]) > abs(n[best])) best = k;
    return best;
}

enum class Static { hit, miss, skipped };

// Point in a NON-degenerate triangle (static): coplanarity, then signs in the 2D projection
// along the dominant normal axis. Degenerate triangles are skipped.
inline Static static_point_triangle(const RationalPoint& p, const RationalPoint& a, const RationalPoint& b,
                                    const RationalPoint& c)
{
    const RationalPoint n = cross3(sub(b, a), sub(c, a));
    if (sgn(dot3(n, n)) == 0) return Static::skipped;
    if (sgn(dot3(n, sub(p, a))) != 0) return Static::miss;
    const int ax = dominant_axis(n);
    const int s = orient2(a, b, c, ax);
    const bool in = orient2(a, b, p, ax) * s >= 0 && orient2(b, c, p, ax) * s >= 0 && orient2(c, a, p, ax) * s >= 0;
    return in ? Static::hit : Static::miss;
}

// Two segments with non-parallel, non-zero directions (static); others are skipped.
inline Static static_segment_segment(const RationalPoint& a0, const RationalPoint& a1, const RationalPoint& b0,
                                     const RationalPoint& b1)
{
    const RationalPoint m = cross3(sub(a1, a0), sub(b1, b0));
    if (sgn(dot3(m, m)) == 0) return Static::skipped;
    if (sgn(dot3(m, sub(b0, a0))) != 0) return Static::miss;
    const int ax = dominant_axis(m);
    const bool hit = orient2(a0, a1, b0, ax) * orient2(a0, a1, b1, ax) <= 0 &&
                     orient2(b0, b1, a0, ax) * orient2(b0, b1, a1, ax) <= 0;
    return hit ? Static::hit : Static::miss;
}

const Rational tiny(1, mpz_class(1) << 40);  // 2^-40

// A query's points as doubles (exact for the dyadic coordinates the tests use).
inline std::array<Vec3, 8> to_doubles(const Query& q)
{
    std::array<Vec3, 8> d;
    for (int i = 0; i < 8; ++i) d[i] = Vec3(q[i][0].get_d(), q[i][1].get_d(), q[i][2].get_d());
    return d;
}

inline bool exactly_doubles(const Query& q)
{
    const auto d = to_doubles(q);
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 3; ++k)
            if (Rational(d[i][k]) != q[i][k]) return false;
    return true;
}

// One kind of continuous check as the shared tests see it.
struct CcdUnderTest {
    std::function<std::optional<double>(const Query&)> first;     // exact earliest contact
    std::function<bool(const Query&)> hit;                        // exact decision
    std::function<bool(const std::array<Vec3, 8>&)> hit_doubles;  // the filtered double entry point
    // Contact at one instant, from the independent static test above.
    std::function<Static(const RationalPoint&, const RationalPoint&, const RationalPoint&, const RationalPoint&)>
        static_contact;
    // Argument orders that describe the same geometry (the answer and the time may not change).
    std::function<std::vector<Query>(const Query&)> reorderings;
};

// Same answer and time under every reordering and under time reversal; the filtered double entry
// point gives the same answer whenever the query is exactly doubles.
inline void expect_same_under_reordering(const CcdUnderTest& c, const Query& q)
{
    const auto t = c.first(q);
    for (const Query& r : c.reorderings(q)) {
        const auto tr = c.first(r);
        ASSERT_EQ(tr.has_value(), t.has_value());
        if (t) {
            EXPECT_NEAR(*tr, *t, 1e-15);
        }
        EXPECT_EQ(c.hit(r), t.has_value());
    }
    EXPECT_EQ(c.hit(reversed(q)), t.has_value()) << "time reversal";
    if (exactly_doubles(q)) {
        EXPECT_EQ(c.hit_doubles(to_doubles(q)), t.has_value()) << "filtered double entry point";
        EXPECT_EQ(c.hit_doubles(to_doubles(reversed(q))), t.has_value()) << "filtered, time reversal";
    }
}

// Random queries on a coarse integer grid. Cross-checks: invariance (above) and under an exact
// affine map; and whenever the independent static test finds contact at a sampled time k/8, the
// continuous check reports a contact no later than that time.
inline void expect_random_degenerate_queries_consistent(const CcdUnderTest& c, unsigned seed,
                                                        const std::array<std::array<Rational, 3>, 3>& m,
                                                        const RationalPoint& shift)
{
    std::mt19937 rng(seed);
    int hits = 0, sampled_hits = 0;
    for (int k = 0; k < 400; ++k) {
        Query q;
        for (auto& p : q) p = random_point(rng, 1);
        const auto t = c.first(q);
        hits += t.has_value();
        expect_same_under_reordering(c, q);
        EXPECT_EQ(c.hit(mapped(q, m, shift)), t.has_value()) << "affine map, query " << k;
        for (int s = 0; s <= 8; ++s) {
            const Rational ts(s, 8);
            const Static st = c.static_contact(lerp(q[0], q[4], ts), lerp(q[1], q[5], ts), lerp(q[2], q[6], ts),
                                               lerp(q[3], q[7], ts));
            if (st != Static::hit) continue;
            ++sampled_hits;
            ASSERT_TRUE(t.has_value()) << "missed contact at t = " << s << "/8, query " << k;
            EXPECT_LE(*t, ts.get_d() + 1e-15);
            break;
        }
    }
    // Both outcomes occur, so the invariance checks compared something on both sides.
    EXPECT_GT(hits, 20);
    EXPECT_LT(hits, 380);
    EXPECT_GT(sampled_hits, 10);
}

}  // namespace fixdec::oracle::test_support
