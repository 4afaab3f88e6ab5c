// The exact check's time for a contact the certified filter proved but could not time finely
// enough: the single root of one polynomial of the query (the coplanarity cubic, or a projected
// orientation), known to be the first contact and the only root of that polynomial inside a
// dyadic subinterval [lo, hi] of [0, 1] (lo, hi multiples of 2^-6).
//
// The exact check (RealRoot::approximate, after a Sturm isolation that halves [0, 1]) returns
// the midpoint of the dyadic interval of width 2^-53 that holds the root, converted to double
// by truncation (mpq_get_d). This computes that same interval by halving [lo, hi] (the sign at
// each midpoint decides the half, so any polynomial whose only root in [lo, hi] is that simple
// root picks the same halves) and converts its midpoint the same way: the same double, bit for
// bit, except when the exact check's isolation met another root exactly at a dyadic midpoint and
// stepped aside (real_root.cpp); then both are still within 2^-52 of the root.
//
// Each midpoint's sign: the polynomial's exact rational coefficients, rounded to double-double,
// evaluated by Horner in double-double with an error bound of 1e-28 of the sum of the
// coefficients' magnitudes (the true error is below 1e-30 of it: 3 steps of at most ~4 x 2^-104
// each, plus the coefficients' rounding, 2^-104); when the value is within the bound, or the
// coefficients are tiny (below 1e-200, where underflow could spoil the bound), the exact rational
// sign.
#pragma once

#include "core/types.hpp"

#include <array>
#include <cstdint>

namespace fixdec::oracle {

// A polynomial of the query, by the indices (0-3) of its four moving points: dropped_axis -1,
// det(x[d1] - x[d0], x[d3] - x[d2], x[d5] - x[d4]); dropped_axis k, the 2D determinant of
// x[d1] - x[d0] and x[d3] - x[d2] in the projection that drops axis k (d4, d5 unused).
struct RootPolynomial {
    int dropped_axis = -1;
    std::array<std::uint8_t, 6> d{};
};

// x_t0 and x_t1: the four points at t = 0 and t = 1, in the query's order. Precondition (not
// checked): the polynomial has exactly one root in (lo, hi), a simple one, and none at lo or hi;
// lo < hi are multiples of 2^-6 in [0, 1]. Coordinates must be finite.
double exact_root_time(const std::array<Vec3, 4>& x_t0, const std::array<Vec3, 4>& x_t1, const RootPolynomial& g,
                       double lo, double hi);

}  // namespace fixdec::oracle
