// Scatter plots are well-formed SVG with one data element per point, a legend entry per series,
// axis labels and ticks, and no NaN anywhere even for points a log axis cannot show.
#include "app/report/scatter_plot.hpp"

#include "app/report/xml_check.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <map>

namespace fixdec::app::report {
namespace {

ScatterPlot two_series()
{
    ScatterPlot p;
    p.title = "t & <title>";
    p.x_label = "particles";
    p.y_label = "time (ms)";
    p.x_scale = Scale::Log;
    p.y_scale = Scale::Log;
    p.series.push_back({"a\"b", "series a", {{256, 1.0, "x"}, {1024, 4.0, ""}, {4096, 16.0, ""}}, true});
    p.series.push_back({"c", "", {{256, 0.0, ""}, {1024, 0.5, ""}}, false});
    p.overlays.push_back({"front", {{256, 1.0}, {4096, 16.0}}});
    return p;
}

TEST(ScatterPlot, WellFormedWithOneDataElementPerPoint)
{
    const std::string svg = render_scatter_svg(two_series());
    const auto doc = test::check_xml(svg);
    ASSERT_TRUE(doc.ok()) << doc.error;
    std::map<std::string, int> points, legend;
    int clamped = 0;
    for (const auto& e : doc.elements) {
        if (e.has_class("data")) {
            EXPECT_EQ(e.name, "circle");
            ++points[e.attribute("data-series")];
            if (e.has_class("clamped")) ++clamped;
        }
        if (e.has_class("legend-item")) ++legend[e.attribute("data-series")];
    }
    EXPECT_EQ(points["a&quot;b"], 3);
    EXPECT_EQ(points["c"], 2);
    EXPECT_EQ(legend.size(), 2u);
    EXPECT_EQ(clamped, 1);  // (256, 0) on a log y axis
    EXPECT_NE(svg.find("Hollow markers"), std::string::npos);
    EXPECT_NE(svg.find(">time (ms)</text>"), std::string::npos);
    EXPECT_NE(svg.find(">particles</text>"), std::string::npos);
    EXPECT_NE(svg.find(">1000</text>"), std::string::npos);  // a decade tick between 256 and 4096
    EXPECT_NE(svg.find("class=\"overlay\""), std::string::npos);
    EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(ScatterPlot, NonFiniteAndEmptyInputStillGivesValidSvg)
{
    ScatterPlot p;
    p.title = "empty";
    p.series.push_back({"s", "", {{std::numeric_limits<double>::quiet_NaN(), 1.0, ""}}, true});
    const std::string svg = render_scatter_svg(p);
    EXPECT_TRUE(test::check_xml(svg).ok());
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    EXPECT_EQ(svg.find("inf"), std::string::npos);
    ScatterPlot none;
    EXPECT_TRUE(test::check_xml(render_scatter_svg(none)).ok());
}

TEST(ScatterPlot, LargerValuesAreDrawnHigher)
{
    ScatterPlot p;
    p.series.push_back({"s", "", {{1, 1, ""}, {2, 10, ""}}, false});
    const auto doc = test::check_xml(render_scatter_svg(p));
    std::vector<double> cy;
    for (const auto& e : doc.elements)
        if (e.has_class("data")) cy.push_back(std::stod(e.attribute("cy")));
    ASSERT_EQ(cy.size(), 2u);
    EXPECT_GT(cy[0], cy[1]);  // SVG y grows downwards
}

}  // namespace
}  // namespace fixdec::app::report
