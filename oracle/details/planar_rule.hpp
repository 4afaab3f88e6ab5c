// The adjacency rule of adjacency_rule.hpp for a pair of non-degenerate triangles whose vertices
// all share one coordinate exactly (a cloth lying flat in an axis-aligned plane: the floor, an
// accordion's layers), decided in the other two coordinates with exact 2D orientations. There
// CGAL's filters fail on every exactly collinear or touching configuration (their intervals
// cannot certify a zero) and the coplanar predicates fall back to exact multiprecision numbers;
// the same answers here cost a few hundred double operations. The plane x_k = c maps onto the
// other two axes by an isometry, so the rule's coplanar tests are 2D tests there:
//  - no shared vertex: the closed triangles meet unless an edge's line has the other triangle
//    strictly on its outer side (separating axes; two disjoint convex polygons always have one
//    parallel to an edge);
//  - one shared vertex s, (s, a1, a2) and (s, b1, b2): the rule's segment [a1, a2] against the
//    triangle (s, b1, b2), or [b1, b2] against (s, a1, a2), each separated only by a triangle
//    edge's line (both ends strictly outside) or the segment's line (the three corners strictly
//    on one side);
//  - a shared edge uv: a and b on the same side of the line uv.
// Exact orientations: CGAL's static filter (plane_filter.hpp) first, then the determinant as an
// exact expansion (Knuth's two-sum, Dekker's two-product, Shewchuk's expansion growth), exact
// for coordinates that are 0 or within [2^-400, 2^500] in magnitude (every difference, product
// and partial sum is then a representable multiple of 2^-904 below 2^1010). Other coordinates
// are left to the rule.
#pragma once

#include "core/types.hpp"
#include "oracle/details/plane_filter.hpp"
#include "oracle/details/shared_vertices.hpp"

#include <cmath>
#include <optional>

namespace fixdec::oracle {

namespace exact2d {

inline void two_sum(double a, double b, double& s, double& e)
{
    s = a + b;
    const double bv = s - a, av = s - bv;
    e = (a - av) + (b - bv);
}

inline void split(double a, double& hi, double& lo)
{
    const double c = 134217729.0 * a;  // 2^27 + 1
    const double big = c - a;
    hi = c - big;
    lo = a - hi;
}

inline void two_product(double a, double b, double& p, double& e)
{
    p = a * b;
    double ah, al, bh, bl;
    split(a, ah, al);
    split(b, bh, bl);
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

// 0 or within [2^-400, 2^500] in magnitude.
inline bool in_range(double x)
{
    const double m = std::fabs(x);
    return x == 0.0 || (m >= 0x1p-400 && m <= 0x1p500);
}

// The exact sign of (qx - px)(ry - py) - (rx - px)(qy - py) for coordinates in_range.
inline int orientation_sign(double px, double py, double qx, double qy, double rx, double ry)
{
    if (const int s = filtered_orientation_2(px, py, qx, qy, rx, ry); s != 0) return s;
    double a[2], b[2], c[2], d[2];  // a = qx - px, b = ry - py, c = rx - px, d = qy - py (hi, lo)
    two_sum(qx, -px, a[0], a[1]);
    two_sum(ry, -py, b[0], b[1]);
    two_sum(rx, -px, c[0], c[1]);
    two_sum(qy, -py, d[0], d[1]);
    // The 16 terms of a b - c d, grown into a nonoverlapping expansion (zeros dropped).
    double h[40];
    int n = 0;
    const auto grow = [&](double t) {
        if (t == 0.0) return;
        int m = 0;
        for (int i = 0; i < n; ++i) {
            double s, e;
            two_sum(t, h[i], s, e);
            t = s;
            if (e != 0.0) h[m++] = e;
        }
        if (t != 0.0) h[m++] = t;
        n = m;
    };
    // (Differences of grid coordinates are often exact: their low parts, and the products with
    // them, are 0 and skipped.)
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            double p, e;
            if (a[i] != 0.0 && b[j] != 0.0) {
                two_product(a[i], b[j], p, e);
                grow(p);
                grow(e);
            }
            if (c[i] != 0.0 && d[j] != 0.0) {
                two_product(c[i], d[j], p, e);
                grow(-p);
                grow(-e);
            }
        }
    // The largest component (the last nonzero one) carries the sign.
    return n == 0 ? 0 : (h[n - 1] > 0.0 ? 1 : -1);
}

}  // namespace exact2d

// The rule's verdict for triangles a and b (non-degenerate, at most two shared vertices) when
// every vertex of both has the same coordinate along one axis and all their other coordinates
// are in exact2d's range; nullopt otherwise (the caller asks the rule).
inline std::optional<bool> planar_triangles_intersect(const Positions& V, const Triangle& a, const Triangle& b)
{
    int axis = -1;
    for (int k = 0; k < 3 && axis < 0; ++k) {
        const double c = V(k, a[0]);
        if (V(k, a[1]) == c && V(k, a[2]) == c && V(k, b[0]) == c && V(k, b[1]) == c && V(k, b[2]) == c) axis = k;
    }
    if (axis < 0) return std::nullopt;
    const int u = axis == 0 ? 1 : 0, w = axis == 2 ? 1 : 2;
    for (const Triangle* t : {&a, &b})
        for (const std::uint32_t i : *t)
            if (!exact2d::in_range(V(u, i)) || !exact2d::in_range(V(w, i))) return std::nullopt;
    const auto orient = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
        return exact2d::orientation_sign(V(u, p), V(w, p), V(u, q), V(w, q), V(u, r), V(w, r));
    };
    // Some edge of t has all of `others` strictly outside (opposite its third corner).
    const auto edge_separates = [&](const Triangle& t, const std::uint32_t* others, int count) {
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t p = t[e], q = t[(e + 1) % 3];
            const int inside = orient(p, q, t[(e + 2) % 3]);
            bool all_out = true;
            for (int m = 0; m < count && all_out; ++m) all_out = orient(p, q, others[m]) == -inside;
            if (all_out) return true;
        }
        return false;
    };
    // The closed segment [p, q] meets the closed triangle t.
    const auto segment_meets = [&](std::uint32_t p, std::uint32_t q, const Triangle& t) {
        const std::uint32_t ends[2] = {p, q};
        if (edge_separates(t, ends, 2)) return false;
        const int o = orient(p, q, t[0]);
        return !(o != 0 && orient(p, q, t[1]) == o && orient(p, q, t[2]) == o);
    };
    const SharedVertices sv = shared_vertices(a, b);
    const int ia = sv.ia, ib = sv.ib;
    if (sv.count == 0) {
        const std::uint32_t bs[3] = {b[0], b[1], b[2]}, as[3] = {a[0], a[1], a[2]};
        return !edge_separates(a, bs, 3) && !edge_separates(b, as, 3);
    }
    if (sv.count == 1) {
        const std::uint32_t s = a[ia], a1 = a[(ia + 1) % 3], a2 = a[(ia + 2) % 3];
        const std::uint32_t b1 = b[(ib + 1) % 3], b2 = b[(ib + 2) % 3];
        return segment_meets(a1, a2, Triangle{s, b1, b2}) || segment_meets(b1, b2, Triangle{s, a1, a2});
    }
    if (sv.count == 2) {
        const std::uint32_t p = a[(ia + 1) % 3], q = a[(ia + 2) % 3];
        return orient(p, q, a[ia]) == orient(p, q, b[ib]);
    }
    return std::nullopt;  // the same face twice: the rule's
}

}  // namespace fixdec::oracle
