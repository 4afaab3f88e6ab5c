// The neighbouring floats and doubles of x, as std::nextafter(x, +-inf) gives them, from the
// bits instead of a call into libm (the box builders call them six times a box, the continuous
// oracle's float boxes and travel bounds in every substep): the same value for every input, NaN
// (returned as is), both zeros (the smallest subnormal of the direction), the largest finite
// values (next_up(max) = +inf) and the infinities (next_up(+inf) = +inf, next_up(-inf) = -max).
// Unlike nextafter they raise no floating-point flag.
#pragma once

#include <algorithm>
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

// The nearest float at or below (above) a finite double x: the float box bounds that never cut
// into a double box. Beyond the float range x maps to -inf (+inf) or to the largest float of its
// sign. The same value as converting and stepping with next_down (next_up) when the conversion
// rounded the wrong way, but with selects instead of branches: half the conversions round each
// way, so a branch on it mispredicts on every other coordinate.
inline float float_at_or_below(double x)
{
    constexpr double kMax = std::numeric_limits<float>::max();
    const float f = static_cast<float>(std::min(std::max(x, -kMax), kMax));
    const auto u = std::bit_cast<std::uint32_t>(f);
    // f's next float down (f finite), needed only when f > x: towards zero from a positive, away
    // from it from a negative (-max goes to -inf; -0 to the smallest negative subnormal). f is +0
    // only for x >= 0 (rounding keeps the sign), which never steps.
    const std::uint32_t d = static_cast<std::int32_t>(u) > 0 ? u - 1 : u + 1;
    return static_cast<double>(f) > x ? std::bit_cast<float>(d) : f;
}

inline float float_at_or_above(double x)
{
    constexpr double kMax = std::numeric_limits<float>::max();
    const float f = static_cast<float>(std::min(std::max(x, -kMax), kMax));
    const auto u = std::bit_cast<std::uint32_t>(f);
    // f's next float up (f finite), needed only when f < x: away from zero from a positive or +0
    // (max goes to +inf; +0 to the smallest subnormal), towards it from a negative. f is -0 only
    // for x <= 0, which never steps.
    const std::uint32_t d = static_cast<std::int32_t>(u) >= 0 ? u + 1 : u - 1;
    return static_cast<double>(f) < x ? std::bit_cast<float>(d) : f;
}

}  // namespace fixdec::oracle
