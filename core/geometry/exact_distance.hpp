// The one narrow test of every particle broad phase: is |a - b| < r, decided exactly on the
// double inputs. Every backend calls it on its candidate pairs, so all backends return
// bit-identical contact sets whatever rounding their own culling does.
//
// compare_distance(a, b, r) is the exact sign of |a - b| - r:
//   1. a double filter: s = |a - b|^2 and r^2 in plain double arithmetic with a rigorous forward
//      error bound (below); it decides all but near-ties in a few nanoseconds;
//   2. an exact evaluation by error-free transformations (two-sum for the differences, fma
//      two-product for the squares, Shewchuk's grow-expansion for the sum, sign of the top
//      component), after an exact power-of-two rescaling so nothing under- or overflows;
//   3. for inputs whose exponents span more than that representation allows (subnormal
//      components beside large ones, values near DBL_MAX), an exact integer evaluation.
// Conventions, chosen so that no NaN or Inf ever leaves and no input is rejected:
//   - a point with a NaN or infinite coordinate is infinitely far from everything: +1;
//   - r NaN: +1 (never a contact); r = +inf: -1 for finite points; r < 0: +1;
//   - r = 0: 0 for equal points, +1 otherwise.
#pragma once

#include "core/types.hpp"

#include <cmath>

namespace fixdec {

namespace detail {

// Full exact evaluation (steps 2 and 3) for any input, using the conventions above.
int compare_distance_exact(const Vec3& a, const Vec3& b, double r);

// Step 2 alone: returns -1, 0 or +1 when the expansion arithmetic is provably exact for these
// finite inputs (r > 0), or 2 when it is not applicable (the caller then uses step 3).
// Exposed so the tests can check the two exact paths against each other.
int compare_distance_expansion(const Vec3& a, const Vec3& b, double r);

// Step 3 alone: exact integer arithmetic on the binary representations; any finite input, r > 0.
int compare_distance_integer(const Vec3& a, const Vec3& b, double r);

// Forward error bound of the filter. With u = 2^-53, the computed s~ = fl(dx^2 + dy^2 + dz^2)
// satisfies s (1 - u)^5 <= s~ <= s (1 + u)^5 (one rounding for the difference, squared, one for
// the square, two for the sums; all terms are non-negative, so the bound is relative), and
// fl(r^2) = r^2 (1 + d), |d| <= u. The thresholds fl(fl(r^2) (1 -+ 2^-48)) add two more roundings,
// so the filter is decisive only where the computed values differ by more than 32u - 8u > 0.
// Underflow adds at most 5 * 2^-1075 absolutely, negligible against 2^-48 r^2 once
// r^2 >= 2^-900; r <= 2^500 and coordinates <= 2^500 keep every square and threshold finite.
inline constexpr double kFilterLower = 1.0 - 0x1p-48;
inline constexpr double kFilterUpper = 1.0 + 0x1p-48;

}  // namespace detail

// The same exact sign for inputs known to lie in the filter's range: every |coordinate| <= 2^500
// and 2^-450 <= r <= 2^500 (no NaN). There no intermediate overflows, so it needs no range
// checks; the broad phases validate their input once and call this in their loops.
inline int compare_distance_in_range(const Vec3& a, const Vec3& b, double r)
{
    const double dx = a.x() - b.x();
    const double dy = a.y() - b.y();
    const double dz = a.z() - b.z();
    const double s = dx * dx + dy * dy + dz * dz;
    const double rr = r * r;
    if (s > rr * detail::kFilterUpper) return 1;
    if (s < rr * detail::kFilterLower) return -1;
    return detail::compare_distance_exact(a, b, r);
}

// Exact sign of |a - b| - r (see the conventions above), for any input. The range checks are
// quiet comparisons, so NaN and huge inputs raise no floating-point exception either (the debug
// test run traps invalid operations and overflow).
inline int compare_distance(const Vec3& a, const Vec3& b, double r)
{
    constexpr double kMaxCoordinate = 0x1p+500;
    const bool in_range =
        std::islessequal(std::fabs(a.x()), kMaxCoordinate) && std::islessequal(std::fabs(a.y()), kMaxCoordinate) &&
        std::islessequal(std::fabs(a.z()), kMaxCoordinate) && std::islessequal(std::fabs(b.x()), kMaxCoordinate) &&
        std::islessequal(std::fabs(b.y()), kMaxCoordinate) && std::islessequal(std::fabs(b.z()), kMaxCoordinate) &&
        std::isgreaterequal(r, 0x1p-450) && std::islessequal(r, kMaxCoordinate);
    return in_range ? compare_distance_in_range(a, b, r) : detail::compare_distance_exact(a, b, r);
}

// |a - b| < r, exactly.
inline bool closer_than(const Vec3& a, const Vec3& b, double r) { return compare_distance(a, b, r) < 0; }

// closer_than for inputs in the range of compare_distance_in_range.
inline bool closer_than_in_range(const Vec3& a, const Vec3& b, double r)
{
    return compare_distance_in_range(a, b, r) < 0;
}

// |a - b| rounded to double (within a few ulps; no intermediate overflow or underflow: a distance
// above DBL_MAX saturates at DBL_MAX). For reports and responses, never for contact decisions.
// Non-finite coordinates give DBL_MAX (infinitely far, but finite).
double distance(const Vec3& a, const Vec3& b);

}  // namespace fixdec
