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

// The same double, bit for bit (NaN payloads included, and -0 told from +0).
::testing::AssertionResult same_bits(double got, double want)
{
    if (std::bit_cast<std::uint64_t>(got) == std::bit_cast<std::uint64_t>(want)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << got << " instead of " << want;
}

TEST(Ulp, NextUpAndDownAreNextafterOnEveryKindOfDouble)
{
    using L = std::numeric_limits<double>;
    const double inf = L::infinity();
    std::vector<double> xs = {0.0,
                              -0.0,
                              L::denorm_min(),
                              -L::denorm_min(),
                              L::min(),
                              -L::min(),
                              L::max(),
                              -L::max(),
                              inf,
                              -inf,
                              1.0,
                              -1.0,
                              0.5,
                              -0.5,
                              1e-310,
                              -1e-310,
                              0x1p-1022,
                              -0x1p-1022,
                              L::epsilon(),
                              3.0e300,
                              -3.0e300,
                              0.1,
                              -0.1};
    std::mt19937_64 rng(21);
    for (int k = 0; k < 20000; ++k) {
        const double x = std::bit_cast<double>(rng());
        if (!std::isnan(x)) xs.push_back(x);
    }
    for (const double x : xs) {
        EXPECT_TRUE(same_bits(next_up(x), std::nextafter(x, inf))) << "next_up(" << x << ")";
        EXPECT_TRUE(same_bits(next_down(x), std::nextafter(x, -inf))) << "next_down(" << x << ")";
    }
    EXPECT_TRUE(std::isnan(next_up(L::quiet_NaN())));
    EXPECT_TRUE(std::isnan(next_down(L::quiet_NaN())));
}

TEST(Ulp, NextUpAndDownAreNextafterOnEveryKindOfFloat)
{
    using L = std::numeric_limits<float>;
    const float inf = L::infinity();
    std::vector<float> xs = {0.0f,
                             -0.0f,
                             L::denorm_min(),
                             -L::denorm_min(),
                             L::min(),
                             -L::min(),
                             L::max(),
                             -L::max(),
                             inf,
                             -inf,
                             1.0f,
                             -1.0f,
                             0.1f,
                             -0.1f};
    std::mt19937 rng(23);
    for (int k = 0; k < 20000; ++k) {
        const float x = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
        if (!std::isnan(x)) xs.push_back(x);
    }
    for (const float x : xs) {
        EXPECT_EQ(std::bit_cast<std::uint32_t>(next_up(x)), std::bit_cast<std::uint32_t>(std::nextafter(x, inf)))
            << "next_up(" << x << ")";
        EXPECT_EQ(std::bit_cast<std::uint32_t>(next_down(x)), std::bit_cast<std::uint32_t>(std::nextafter(x, -inf)))
            << "next_down(" << x << ")";
    }
}

}  // namespace
}  // namespace fixdec::oracle
