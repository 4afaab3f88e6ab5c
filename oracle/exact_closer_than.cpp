#include "oracle/exact_closer_than.hpp"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace fixdec::oracle {

namespace {

std::atomic<unsigned long long> g_fallbacks{0};

template <class NT>
struct P3 {
    NT x, y, z;
};

template <class NT>
P3<NT> lift(const Vec3& v)
{
    return {NT(v[0]), NT(v[1]), NT(v[2])};
}
template <class NT>
P3<NT> operator-(const P3<NT>& a, const P3<NT>& b)
{
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class NT>
NT dot(const P3<NT>& a, const P3<NT>& b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class NT>
P3<NT> cross(const P3<NT>& a, const P3<NT>& b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// For Interval_nt a comparison is an Uncertain<bool>; converting it to bool throws
// Uncertain_conversion_exception when the intervals overlap, which sends the caller to the exact
// evaluation. For Gmpq it is a plain bool.
template <class T>
bool certain(const T& b)
{
    return static_cast<bool>(b);
}

template <class NT>
bool ps_closer(const P3<NT>& p, const P3<NT>& a, const P3<NT>& b, const NT& r2)
{
    const P3<NT> d = b - a;
    const P3<NT> w = p - a;
    const NT t = dot(w, d);
    if (certain(t <= NT(0))) return certain(dot(w, w) < r2);  // also the zero-length segment
    const NT len2 = dot(d, d);
    if (certain(t >= len2)) {
        const P3<NT> wb = p - b;
        return certain(dot(wb, wb) < r2);
    }
    // 0 < t < len2: the foot of the perpendicular is inside; dist^2 = |w|^2 - t^2 / len2.
    return certain(dot(w, w) * len2 - t * t < r2 * len2);
}

template <class NT>
bool pt_closer(const P3<NT>& p, const P3<NT>& a, const P3<NT>& b, const P3<NT>& c, const NT& r2)
{
    const P3<NT> n = cross(b - a, c - a);
    const NT nn = dot(n, n);
    const NT h = dot(n, p - a);
    // Early out: the distance to the plane bounds the distance to the triangle from below.
    if (CGAL::certainly(nn > NT(0)) && CGAL::certainly(h * h >= r2 * nn)) return false;
    if (certain(nn > NT(0))) {
        // The projection of p lies in the closed triangle: the plane distance is the distance.
        if (certain(dot(cross(b - a, p - a), n) >= NT(0)) && certain(dot(cross(c - b, p - b), n) >= NT(0)) &&
            certain(dot(cross(a - c, p - c), n) >= NT(0)))
            return certain(h * h < r2 * nn);
    }
    // Otherwise the nearest point is on the boundary.
    return ps_closer(p, a, b, r2) || ps_closer(p, b, c, r2) || ps_closer(p, c, a, r2);
}

template <class NT>
bool ss_closer(const P3<NT>& p0, const P3<NT>& p1, const P3<NT>& q0, const P3<NT>& q1, const NT& r2)
{
    const P3<NT> d1 = p1 - p0;
    const P3<NT> d2 = q1 - q0;
    const P3<NT> w = p0 - q0;
    const NT a = dot(d1, d1), b = dot(d1, d2), c = dot(d2, d2), d = dot(d1, w), e = dot(d2, w);
    const NT den = a * c - b * b;  // = |d1 x d2|^2 (Lagrange's identity)
    const NT h = dot(cross(d1, d2), w);
    // Early out: the distance between the two lines bounds the segments' distance from below.
    if (CGAL::certainly(den > NT(0)) && CGAL::certainly(h * h >= r2 * den)) return false;
    // The minimum over the parameter square is on its boundary (an endpoint against the other
    // segment) unless it is the interior critical point of two non-parallel lines.
    if (ps_closer(p0, q0, q1, r2) || ps_closer(p1, q0, q1, r2) || ps_closer(q0, p0, p1, r2) ||
        ps_closer(q1, p0, p1, r2))
        return true;
    if (certain(den <= NT(0))) return false;
    // Closest points of the lines at s = s_num / den on the first and t = t_num / den on the second.
    const NT s_num = b * e - c * d;
    const NT t_num = a * e - b * d;
    if (certain(s_num <= NT(0)) || certain(s_num >= den) || certain(t_num <= NT(0)) || certain(t_num >= den))
        return false;
    return certain(h * h < r2 * den);
}

// Interval filter first (round-to-+inf mode only inside the protector's scope), exact rationals
// when it cannot decide.
template <class F>
bool decide(F&& f)
{
    using I = CGAL::Interval_nt<false>;
    try {
        CGAL::Protect_FPU_rounding<true> guard;
        return f(I());
    } catch (const CGAL::Uncertain_conversion_exception&) {}
    ++g_fallbacks;
    return f(CGAL::Gmpq());
}

template <class NT>
NT squared(double r)
{
    return NT(r) * NT(r);
}

// A plain double filter for |p - q|^2 < r^2, before any interval arithmetic. Rounding model
// (IEEE double, round to nearest, no fast-math or contraction; u = 2^-53): a difference of two
// doubles has relative error <= u (a subnormal difference is exact); a square or product adds
// <= u relative plus <= 2^-1075 absolute (underflow); each addition of non-negative terms <= u
// relative. So the computed s = dx^2 + dy^2 + dz^2 and R = r * r satisfy
// |s - |p - q|^2| <= 5.01 u s + 2^-1072 and |R - r^2| <= 1.01 u R + 2^-1075. The margins below,
// 1e-15 > 9 u relative (which also covers the rounding of the bound expressions themselves) and
// 1e-300 absolute, dominate both. Returns 1 (certainly closer), 0 (certainly not) or -1
// (undecided: near the boundary, or values too large for the bound to hold).
int point_point_filter(const Vec3& p, const Vec3& q, double r)
{
    const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
    const double s = dx * dx + dy * dy + dz * dz;
    const double rr = r * r;
    if (!(s < 1e300 && rr < 1e300)) return -1;  // also NaN
    if (point_point_certainly_closer(s, rr)) return 1;
    if (point_point_certainly_apart(s, rr)) return 0;
    return -1;
}

}  // namespace

bool point_point_closer(const Vec3& p, const Vec3& q, double r)
{
    const int filtered = point_point_filter(p, q, r);
    if (filtered >= 0) return filtered == 1;
    return decide([&](auto tag) {
        using NT = decltype(tag);
        const P3<NT> d = lift<NT>(p) - lift<NT>(q);
        return certain(dot(d, d) < squared<NT>(r));
    });
}

bool point_segment_closer(const Vec3& p, const Vec3& a, const Vec3& b, double r)
{
    return decide([&](auto tag) {
        using NT = decltype(tag);
        return ps_closer(lift<NT>(p), lift<NT>(a), lift<NT>(b), squared<NT>(r));
    });
}

bool point_triangle_closer(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double r)
{
    return decide([&](auto tag) {
        using NT = decltype(tag);
        return pt_closer(lift<NT>(p), lift<NT>(a), lift<NT>(b), lift<NT>(c), squared<NT>(r));
    });
}

bool segment_segment_closer(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, double r)
{
    return decide([&](auto tag) {
        using NT = decltype(tag);
        return ss_closer(lift<NT>(p0), lift<NT>(p1), lift<NT>(q0), lift<NT>(q1), squared<NT>(r));
    });
}

double approx_point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 d = b - a;
    const double len2 = d.squaredNorm();
    double t = len2 > 0.0 ? (p - a).dot(d) / len2 : 0.0;
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    return (p - (a + t * d)).norm();
}

double approx_point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 n = (b - a).cross(c - a);
    const double nn = n.squaredNorm();
    if (nn > 0.0 && (b - a).cross(p - a).dot(n) >= 0.0 && (c - b).cross(p - b).dot(n) >= 0.0 &&
        (a - c).cross(p - c).dot(n) >= 0.0)
        return std::abs(n.dot(p - a)) / std::sqrt(nn);
    return std::min({approx_point_segment_distance(p, a, b), approx_point_segment_distance(p, b, c),
                     approx_point_segment_distance(p, c, a)});
}

double approx_segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    double best = std::min({approx_point_segment_distance(p0, q0, q1), approx_point_segment_distance(p1, q0, q1),
                            approx_point_segment_distance(q0, p0, p1), approx_point_segment_distance(q1, p0, p1)});
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, w = p0 - q0;
    const double a = d1.dot(d1), b = d1.dot(d2), c = d2.dot(d2), d = d1.dot(w), e = d2.dot(w);
    const double den = a * c - b * b;
    if (den > 0.0) {
        const double s = (b * e - c * d) / den, t = (a * e - b * d) / den;
        if (s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0) best = std::min(best, ((p0 + s * d1) - (q0 + t * d2)).norm());
    }
    return best;
}

unsigned long long exact_closer_than_fallbacks() { return g_fallbacks.load(); }

}  // namespace fixdec::oracle
