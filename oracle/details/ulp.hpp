// The neighbouring doubles of x, as std::nextafter(x, +-inf) gives them, from the bits instead
// of a call into libm (the box builders call them six times a box): the same value for every
// input, NaN (returned as is), both zeros (the smallest subnormal of the direction), the
// largest finite doubles (next_up(DBL_MAX) = +inf) and the infinities (next_up(+inf) = +inf,
// next_up(-inf) = -DBL_MAX). Unlike nextafter they raise no floating-point flag.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fixdec::oracle {

inline double next_up(double x)
{
    if (std::isnan(x) || x == std::numeric_limits<double>::infinity()) return x;
    if (x == 0.0) return std::numeric_limits<double>::denorm_min();
    const auto bits = std::bit_cast<std::uint64_t>(x);
    // Away from zero for positive x, towards it for negative x (their bits order magnitudes).
    return std::bit_cast<double>(x > 0.0 ? bits + 1 : bits - 1);
}

inline double next_down(double x) { return -next_up(-x); }

}  // namespace fixdec::oracle
