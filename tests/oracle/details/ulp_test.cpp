#include "oracle/details/float_lanes.hpp"
#include "oracle/details/ulp.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace fixdec::oracle {
namespace {

// next_up / next_down against std::nextafter, bit for bit (-0 told from +0), on the special
// values of T, the given ones and 20,000 random bit patterns (NaN left out; NaN checked apart).
template <class T, class Bits>
void check_against_nextafter(std::vector<T> xs, std::uint64_t seed)
{
    using L = std::numeric_limits<T>;
    const T inf = L::infinity();
    for (const T x : {T(0), L::denorm_min(), L::min(), L::max(), inf, T(1), T(0.5), T(0.1), L::epsilon()}) {
        xs.push_back(x);
        xs.push_back(-x);
    }
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 20000; ++k) {
        const T x = std::bit_cast<T>(static_cast<Bits>(rng()));
        if (!std::isnan(x)) xs.push_back(x);
    }
    for (const T x : xs) {
        EXPECT_EQ(std::bit_cast<Bits>(next_up(x)), std::bit_cast<Bits>(std::nextafter(x, inf)))
            << "next_up(" << x << ")";
        EXPECT_EQ(std::bit_cast<Bits>(next_down(x)), std::bit_cast<Bits>(std::nextafter(x, -inf)))
            << "next_down(" << x << ")";
    }
    EXPECT_TRUE(std::isnan(next_up(L::quiet_NaN())));
    EXPECT_TRUE(std::isnan(next_down(L::quiet_NaN())));
}

TEST(Ulp, NextUpAndDownAreNextafterOnEveryKindOfDouble)
{
    check_against_nextafter<double, std::uint64_t>({1e-310, -1e-310, 3.0e300, -3.0e300}, 21);
}

TEST(Ulp, NextUpAndDownAreNextafterOnEveryKindOfFloat)
{
    check_against_nextafter<float, std::uint32_t>({1e-40f, -1e-40f, 3.0e38f, -3.0e38f}, 23);
}

// The reference: the float nearest x (round to nearest), stepped once with std::nextafter when
// it landed on the wrong side; beyond the float range the infinity or the largest float.
float reference_at_or_below(double x)
{
    const double max = std::numeric_limits<float>::max();
    if (x < -max) return -std::numeric_limits<float>::infinity();
    if (x > max) return std::numeric_limits<float>::max();
    const auto f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

float reference_at_or_above(double x) { return -reference_at_or_below(-x); }

// Doubles around float boundaries: given ones and their negatives, random floats (exactly
// representable: no rounding either way), their neighbourhoods a double ulp or a float half-ulp
// away, and random doubles of every size.
std::vector<double> float_boundary_doubles()
{
    using F = std::numeric_limits<float>;
    std::vector<double> xs{0.0,
                           1.0,
                           0.1,
                           1e-46,
                           1e-300,
                           1e150,
                           3.4028234663852886e38,
                           3.4028235677973366e38,
                           3.5e38,
                           F::denorm_min(),
                           F::min(),
                           F::max(),
                           F::epsilon(),
                           1.0 + 1e-12};
    const std::size_t given = xs.size();
    for (std::size_t k = 0; k < given; ++k) xs.push_back(-xs[k]);
    std::mt19937_64 rng(29);
    for (int k = 0; k < 20000; ++k) {
        const auto f = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
        if (std::isfinite(f)) {
            const double d = f;
            xs.insert(xs.end(), {d, std::nextafter(d, 1e300), std::nextafter(d, -1e300),
                                 d + static_cast<double>(std::nextafter(f, F::infinity()) - f) / 2});
        }
        const auto x = std::bit_cast<double>(rng());
        if (std::isfinite(x)) xs.push_back(x);
    }
    return xs;
}

// The two-lane float bounds (float_lanes.hpp) give each lane the nearest float on its side, as
// the reference does, whatever the other lane holds; and never cut into the double.
TEST(Ulp, FloatLanesAreTheNearestFloatsOnEachSideLaneByLane)
{
    const std::vector<double> xs = float_boundary_doubles();
    for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
        const lanes::Doubles x{xs[k], xs[k + 1]};
        const lanes::Floats lo = lanes::floats_at_or_below(x), hi = lanes::floats_at_or_above(x);
        for (int i = 0; i < 2; ++i) {
            EXPECT_EQ(std::bit_cast<std::uint32_t>(lo[i]), std::bit_cast<std::uint32_t>(reference_at_or_below(x[i])))
                << "below " << x[i];
            EXPECT_EQ(std::bit_cast<std::uint32_t>(hi[i]), std::bit_cast<std::uint32_t>(reference_at_or_above(x[i])))
                << "above " << x[i];
            EXPECT_LE(static_cast<double>(lo[i]), x[i]);
            EXPECT_GE(static_cast<double>(hi[i]), x[i]);
        }
    }
}

}  // namespace
}  // namespace fixdec::oracle
