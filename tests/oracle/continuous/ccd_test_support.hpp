// Helpers for the continuous-check tests: rational points, random small-integer queries (which
// are full of coplanar / collinear / coincident degeneracies), exact affine maps, and simple
// static contact tests written independently of the library's algorithm (2D projection and
// orientation signs) to cross-check it at sampled rational times.
#pragma once

#include "oracle/continuous/rational_point.hpp"

#include <array>
#include <cstdlib>
#include <random>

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

inline Rational dot3(const RationalPoint& a, const RationalPoint& b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Coordinates in {-range, ..., range} / den: small grids make exact degeneracies frequent.
inline RationalPoint random_point(std::mt19937& rng, int range, int den = 1)
{
    std::uniform_int_distribution<int> d(-range, range);
    return {Rational(d(rng), den), Rational(d(rng), den), Rational(d(rng), den)};
}

// The query with time reversed (t -> 1 - t): the t0 and t1 rows swap.
inline Query reversed(const Query& q)
{
    return {q[4], q[5], q[6], q[7], q[0], q[1], q[2], q[3]};
}

// An exact invertible affine map x -> M x + b applied to every point.
inline Query mapped(const Query& q, const std::array<std::array<Rational, 3>, 3>& m,
                    const RationalPoint& b)
{
    Query r;
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 3; ++k)
            r[i][k] = m[k][0] * q[i][0] + m[k][1] * q[i][1] + m[k][2] * q[i][2] + b[k];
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
inline Static static_point_triangle(const RationalPoint& p, const RationalPoint& a,
                                    const RationalPoint& b, const RationalPoint& c)
{
    const RationalPoint n = cross3(sub(b, a), sub(c, a));
    if (sgn(dot3(n, n)) == 0) return Static::skipped;
    if (sgn(dot3(n, sub(p, a))) != 0) return Static::miss;
    const int ax = dominant_axis(n);
    const int s = orient2(a, b, c, ax);
    const bool in = orient2(a, b, p, ax) * s >= 0 && orient2(b, c, p, ax) * s >= 0 &&
                    orient2(c, a, p, ax) * s >= 0;
    return in ? Static::hit : Static::miss;
}

// Two segments with non-parallel, non-zero directions (static); others are skipped.
inline Static static_segment_segment(const RationalPoint& a0, const RationalPoint& a1,
                                     const RationalPoint& b0, const RationalPoint& b1)
{
    const RationalPoint m = cross3(sub(a1, a0), sub(b1, b0));
    if (sgn(dot3(m, m)) == 0) return Static::skipped;
    if (sgn(dot3(m, sub(b0, a0))) != 0) return Static::miss;
    const int ax = dominant_axis(m);
    const bool hit = orient2(a0, a1, b0, ax) * orient2(a0, a1, b1, ax) <= 0 &&
                     orient2(b0, b1, a0, ax) * orient2(b0, b1, a1, ax) <= 0;
    return hit ? Static::hit : Static::miss;
}

} // namespace fixdec::oracle::test_support
