// Axis ranges and ticks for linear, log and log(1 + v) axes.
#include "app/report/axis_scale.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fixdec::app::report {
namespace {

std::vector<double> tick_values(const AxisMap& a)
{
    std::vector<double> v;
    for (const auto& t : a.ticks) v.push_back(t.value);
    return v;
}

TEST(AxisScale, LinearAxisCoversTheDataWithNiceTicks)
{
    const AxisMap a = fit_axis(Scale::Linear, {0.3, 7.2});
    EXPECT_LE(a.lo, 0.3);
    EXPECT_GE(a.hi, 7.2);
    const auto v = tick_values(a);
    ASSERT_GE(v.size(), 3u);
    const double step = v[1] - v[0];
    for (std::size_t i = 1; i < v.size(); ++i) EXPECT_NEAR(v[i] - v[i - 1], step, 1e-12);
    // The step is 1, 2 or 5 times a power of ten.
    const double m = step / std::pow(10.0, std::floor(std::log10(step)));
    EXPECT_TRUE(std::fabs(m - 1) < 1e-9 || std::fabs(m - 2) < 1e-9 || std::fabs(m - 5) < 1e-9) << step;
    EXPECT_DOUBLE_EQ(a.fraction(a.lo), 0.0);
    EXPECT_DOUBLE_EQ(a.fraction(a.hi), 1.0);
}

TEST(AxisScale, LinearAxisOfOneValueOrNothingStillHasARange)
{
    const AxisMap one = fit_axis(Scale::Linear, {5.0});
    EXPECT_LT(one.lo, 5.0);
    EXPECT_GT(one.hi, 5.0);
    const AxisMap none = fit_axis(Scale::Linear, {});
    EXPECT_LT(none.lo, none.hi);
    EXPECT_TRUE(std::isfinite(none.fraction(0.5)));
}

TEST(AxisScale, LogAxisSpansWholeDecadesAndClampsNonPositiveValues)
{
    const AxisMap a = fit_axis(Scale::Log, {0.03, 420.0, 0.0, -1.0});
    EXPECT_DOUBLE_EQ(a.lo, -2.0);
    EXPECT_DOUBLE_EQ(a.hi, 3.0);
    EXPECT_EQ(tick_values(a), (std::vector<double>{0.01, 0.1, 1, 10, 100, 1000}));
    EXPECT_FALSE(a.representable(0.0));
    EXPECT_DOUBLE_EQ(a.fraction(0.0), 0.0);  // drawn at the floor, never NaN
    EXPECT_DOUBLE_EQ(a.fraction(-5.0), 0.0);
    EXPECT_NEAR(a.fraction(1.0), 0.4, 1e-12);  // log10(1) = 0 is 2 of 5 decades up
}

TEST(AxisScale, NarrowLogAxisGetsIntermediateTicks)
{
    const AxisMap a = fit_axis(Scale::Log, {2.0, 30.0});
    EXPECT_EQ(tick_values(a), (std::vector<double>{1, 2, 5, 10, 20, 50, 100}));
}

TEST(AxisScale, Log1pAxisStartsAtZero)
{
    const AxisMap a = fit_axis(Scale::Log1p, {0.0, 0.5, 37.0});
    EXPECT_EQ(tick_values(a), (std::vector<double>{0, 1, 10, 100}));
    EXPECT_DOUBLE_EQ(a.fraction(0.0), 0.0);
    EXPECT_DOUBLE_EQ(a.fraction(100.0), 1.0);
    EXPECT_NEAR(a.fraction(9.0), 1.0 / std::log10(101.0), 1e-12);
    const AxisMap zeros = fit_axis(Scale::Log1p, {0.0, 0.0});
    EXPECT_EQ(tick_values(zeros), (std::vector<double>{0, 1}));
}

TEST(AxisScale, NonFiniteInputNeverLeavesAsNaN)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (Scale s : {Scale::Linear, Scale::Log, Scale::Log1p}) {
        const AxisMap a = fit_axis(s, {nan, 1.0, std::numeric_limits<double>::infinity()});
        EXPECT_TRUE(std::isfinite(a.lo) && std::isfinite(a.hi));
        EXPECT_DOUBLE_EQ(a.fraction(nan), 0.0);
    }
}

TEST(AxisScale, TickLabels)
{
    EXPECT_EQ(tick_label(0.0), "0");
    EXPECT_EQ(tick_label(0.3), "0.3");
    EXPECT_EQ(tick_label(1000.0), "1000");
    EXPECT_EQ(tick_label(1e6), "1e+06");
    EXPECT_EQ(tick_label(1e-4), "1e-04");
}

}  // namespace
}  // namespace fixdec::app::report
