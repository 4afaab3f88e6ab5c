// Stacked bars: one data path per bar and stage, shares that add up to the full width, and
// zero or non-finite values drawn as empty segments rather than NaN.
#include "app/report/stacked_bar_chart.hpp"

#include "app/report/xml_check.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <map>

namespace fixdec::app::report {
namespace {

// The x extent of a segment path "M x0 y H x1 V y1 H x0 Z".
std::pair<double, double> extent(const std::string& d)
{
    double x0 = 0, y = 0, x1 = 0;
    EXPECT_EQ(std::sscanf(d.c_str(), "M %lf %lf H %lf", &x0, &y, &x1), 3) << d;
    return {x0, x1};
}

TEST(StackedBarChart, SegmentsPerBarAndStageFillTheBar)
{
    StackedBarChart c;
    c.title = "shares";
    c.x_label = "share (%)";
    c.stacks = {"a", "b", "c"};
    c.bars.push_back({"one", {1.0, 3.0, 0.0}, "4 ms"});
    c.bars.push_back({"two", {2.0, std::numeric_limits<double>::quiet_NaN(), 2.0}, ""});
    const std::string svg = render_stacked_bars_svg(c);
    const auto doc = test::check_xml(svg);
    ASSERT_TRUE(doc.ok()) << doc.error;
    std::map<std::string, int> per_stage;
    std::map<std::string, double> width_per_bar;
    std::map<std::string, std::vector<double>> widths;
    for (const auto& e : doc.elements)
        if (e.has_class("data")) {
            EXPECT_EQ(e.name, "path");
            ++per_stage[e.attribute("data-series")];
            const auto [x0, x1] = extent(e.attribute("d"));
            EXPECT_GE(x1, x0);
            width_per_bar[e.attribute("data-label")] += x1 - x0;
            widths[e.attribute("data-label")].push_back(x1 - x0);
        }
    EXPECT_EQ(per_stage, (std::map<std::string, int>{{"a", 2}, {"b", 2}, {"c", 2}}));
    // Normalised: both bars span the same full width; bar one is 25% / 75% / 0%.
    EXPECT_NEAR(width_per_bar["one"], width_per_bar["two"], 0.02);
    EXPECT_NEAR(widths["one"][1], 3.0 * widths["one"][0], 0.05);
    EXPECT_NEAR(widths["one"][2], 0.0, 1e-9);
    EXPECT_NEAR(widths["two"][1], 0.0, 1e-9);  // NaN counts as 0
    EXPECT_NE(svg.find(">4 ms</text>"), std::string::npos);
    EXPECT_NE(svg.find(">100</text>"), std::string::npos);
    EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(StackedBarChart, AllZeroBarHasEmptySegments)
{
    StackedBarChart c;
    c.stacks = {"a"};
    c.bars.push_back({"zero", {0.0}, ""});
    const auto doc = test::check_xml(render_stacked_bars_svg(c));
    ASSERT_TRUE(doc.ok()) << doc.error;
    int n = 0;
    for (const auto& e : doc.elements)
        if (e.has_class("data")) {
            ++n;
            const auto [x0, x1] = extent(e.attribute("d"));
            EXPECT_DOUBLE_EQ(x0, x1);
        }
    EXPECT_EQ(n, 1);
}

}  // namespace
}  // namespace fixdec::app::report
