// The neighbouring floats and doubles of x, as std::nextafter(x, +-inf) gives them, from the
// bits instead of a call into libm (the box builders call them six times a box, the continuous
// oracle's float boxes and travel bounds in every substep): the same value for every input, NaN
// (returned as is), both zeros (the smallest subnormal of the direction), the largest finite
// values (next_up(max) = +inf) and the infinities (next_up(+inf) = +inf, next_up(-inf) = -max).
// Unlike nextafter they raise no floating-point flag.
#pragma once

#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>

namespace fixdec::oracle {

template <std::floating_point T>
requires(sizeof(T) == 4 || sizeof(T) == 8) T next_up(T x)
{
    using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    if (std::isnan(x) || x == std::numeric_limits<T>::infinity()) return x;
    if (x == T(0)) return std::numeric_limits<T>::denorm_min();
    const auto bits = std::bit_cast<Bits>(x);
    // Away from zero for positive x, towards it for negative x (their bits order magnitudes).
    return std::bit_cast<T>(static_cast<Bits>(x > T(0) ? bits + 1 : bits - 1));
}

template <std::floating_point T>
T next_down(T x)
{
    return -next_up(-x);
}

}  // namespace fixdec::oracle
