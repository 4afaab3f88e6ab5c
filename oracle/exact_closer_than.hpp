// Exact "closer than r" decisions for the contact and proximity oracles: each returns whether the
// exact Euclidean distance between the two primitives (closed sets, coordinates taken exactly as
// the given doubles) is strictly less than r. The formulations are division-free (every
// comparison is between polynomials of the coordinates and r^2), evaluated first in CGAL interval
// arithmetic and, only when an interval comparison is uncertain, again with CGAL's exact
// rationals (Gmpq). Independent of the engine's core/geometry/exact_distance.hpp.
#pragma once

#include "core/types.hpp"

namespace fixdec::oracle {

bool point_point_closer(const Vec3& p, const Vec3& q, double r);
// point_point_closer's filter bounds (their margins are derived in exact_closer_than.cpp): with s
// the squared distance computed in doubles (dx * dx + dy * dy + dz * dz) and rr = r * r, both
// below 1e300, whether the exact distance is certainly below r, or certainly not. The contacts
// oracle's point grid drops the pairs the second rejects before asking point_point_closer.
namespace details {
inline constexpr double kPointFilterRelative = 1e-15, kPointFilterAbsolute = 1e-300;
}
inline bool point_point_certainly_closer(double s, double rr)
{
    using namespace details;
    return s * (1.0 + kPointFilterRelative) + kPointFilterAbsolute <
           rr * (1.0 - kPointFilterRelative) - kPointFilterAbsolute;
}
inline bool point_point_certainly_apart(double s, double rr)
{
    using namespace details;
    return s * (1.0 - kPointFilterRelative) - kPointFilterAbsolute >
           rr * (1.0 + kPointFilterRelative) + kPointFilterAbsolute;
}
bool point_segment_closer(const Vec3& p, const Vec3& a, const Vec3& b, double r);
// A zero-area triangle is its covering segments (its three edges).
bool point_triangle_closer(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double r);
bool segment_segment_closer(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, double r);

// Double approximations of the same distances, for the records only (finite for finite input).
double approx_point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b);
double approx_point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
double approx_segment_segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

// How many decisions needed the exact fallback since the program started (for the benchmarks).
unsigned long long exact_closer_than_fallbacks();

}  // namespace fixdec::oracle
