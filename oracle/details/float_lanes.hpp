// The continuous oracle's SIMD, in one place: GCC/Clang vector extensions, no instruction set
// named (SSE2 on x86-64 without -march), so every build compiles the same lanes.
//  - Lanes: four floats, a FloatBox's lo or hi loaded whole (lane 3 is 0 in every box, which
//    compares equal and stays 0 under min and max), so a box test or a union is a few vector
//    operations.
//  - Doubles: two doubles, and their float bounds as two floats (floats_at_or_below /
//    floats_at_or_above: lane by lane the nearest float at or below / above, the float box
//    bounds that never cut into a double box). Selects, not branches: the conversion rounds
//    either way about half the time, and written as scalar code with -frounding-math (the
//    oracle's flag) GCC branches on each.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

namespace fixdec::oracle::lanes {

using Lanes = float __attribute__((vector_size(16)));
using LaneMask = std::int32_t __attribute__((vector_size(16)));
using Doubles = double __attribute__((vector_size(16)));
using Floats = float __attribute__((vector_size(8)));
using FloatBits = std::int32_t __attribute__((vector_size(8)));

inline Lanes load(const float* p)
{
    Lanes v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

inline void store(float* p, Lanes v) { std::memcpy(p, &v, sizeof v); }
inline void store(float* p, Floats v) { std::memcpy(p, &v, sizeof v); }

inline Doubles min(Doubles a, Doubles b) { return a < b ? a : b; }
inline Doubles max(Doubles a, Doubles b) { return a > b ? a : b; }

namespace details {

// x within the float range (beyond it: the largest float of its sign, exactly, which the
// comparison with x itself then steps to the infinity where it must).
inline Doubles clamp_to_floats(Doubles x)
{
    constexpr double kMax = std::numeric_limits<float>::max();
    const Doubles lim = {kMax, kMax};
    x = x > lim ? lim : x;
    return x < -lim ? -lim : x;
}

}  // namespace details

// Finite x. The float nearest each lane, stepped one float down where it rounded up: towards
// zero from a positive, away from it from a negative (-max to -inf; -0 to the smallest negative
// subnormal; +0 arises only from x >= 0, which never steps).
inline Floats floats_at_or_below(Doubles x)
{
    const Floats f = __builtin_convertvector(details::clamp_to_floats(x), Floats);
    const FloatBits u = std::bit_cast<FloatBits>(f);
    const FloatBits down = u > 0 ? u - 1 : u + 1;
    const FloatBits step = __builtin_convertvector(__builtin_convertvector(f, Doubles) > x, FloatBits);
    return std::bit_cast<Floats>(step ? down : u);
}

// Finite x. The float nearest each lane, stepped one float up where it rounded down (max to
// +inf; +0 to the smallest subnormal; -0 arises only from x <= 0, which never steps).
inline Floats floats_at_or_above(Doubles x)
{
    const Floats f = __builtin_convertvector(details::clamp_to_floats(x), Floats);
    const FloatBits u = std::bit_cast<FloatBits>(f);
    const FloatBits up = u >= 0 ? u + 1 : u - 1;
    const FloatBits step = __builtin_convertvector(__builtin_convertvector(f, Doubles) < x, FloatBits);
    return std::bit_cast<Floats>(step ? up : u);
}

}  // namespace fixdec::oracle::lanes
