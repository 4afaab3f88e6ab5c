// Spreads of repeats and least-squares slopes, against values worked out by hand.
#include "app/report/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fixdec::app::report {
namespace {

TEST(Statistics, SpreadOfOddAndEvenSamples)
{
    const Spread odd = spread_of({5.0, 1.0, 3.0});
    EXPECT_EQ(odd.count, 3);
    EXPECT_DOUBLE_EQ(odd.min, 1.0);
    EXPECT_DOUBLE_EQ(odd.median, 3.0);
    EXPECT_DOUBLE_EQ(odd.max, 5.0);
    EXPECT_DOUBLE_EQ(odd.mean, 3.0);
    const Spread even = spread_of({4.0, 1.0, 2.0, 10.0});
    EXPECT_DOUBLE_EQ(even.median, 3.0);  // (2 + 4) / 2
    EXPECT_DOUBLE_EQ(even.mean, 4.25);
}

TEST(Statistics, NonFiniteSamplesAreDroppedAndEmptyGivesZero)
{
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const Spread s = spread_of({nan, 2.0, inf, 4.0});
    EXPECT_EQ(s.count, 2);
    EXPECT_DOUBLE_EQ(s.median, 3.0);
    const Spread e = spread_of({nan});
    EXPECT_EQ(e.count, 0);
    EXPECT_EQ(e.median, 0.0);
    EXPECT_EQ(spread_of({}).max, 0.0);
}

TEST(Statistics, LeastSquaresSlopeOfALineAndOfNoisyPoints)
{
    EXPECT_DOUBLE_EQ(*least_squares_slope({0, 1, 2, 3}, {1, 3, 5, 7}), 2.0);
    // x = 0,1,2, y = 0,2,1: mean x 1, mean y 1, sxy = (-1)(-1) + 0 + (1)(0) = 1, sxx = 2.
    EXPECT_DOUBLE_EQ(*least_squares_slope({0, 1, 2}, {0, 2, 1}), 0.5);
    EXPECT_FALSE(least_squares_slope({1.0}, {2.0}));
    EXPECT_FALSE(least_squares_slope({2, 2, 2}, {1, 2, 3}));  // vertical: undefined, not infinite
}

TEST(Statistics, PowerLawExponentRecoversTheExponent)
{
    // y = 3 x^1.5 exactly; a point with y = 0 cannot sit on a log-log plot and is ignored.
    std::vector<double> x = {16, 64, 256, 1024, 50}, y;
    for (double v : x) y.push_back(3.0 * std::pow(v, 1.5));
    y.back() = 0.0;
    EXPECT_NEAR(*power_law_exponent(x, y), 1.5, 1e-12);
    EXPECT_FALSE(power_law_exponent({10, 20}, {0, 0}));
}

}  // namespace
}  // namespace fixdec::app::report
