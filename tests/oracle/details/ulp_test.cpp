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

}  // namespace
}  // namespace fixdec::oracle
