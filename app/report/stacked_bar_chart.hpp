// Horizontal stacked bars rendered as SVG: one bar per labelled configuration, one segment
// (<path class="data" data-series="STAGE">) per stage, every segment drawn even when its value is
// 0 so each measured value is one element. With `normalise` each bar shows shares of its own
// total (0..100 %), and the annotation (the total, say) is printed after the bar.
#pragma once

#include "app/report/axis_scale.hpp"

#include <string>
#include <vector>

namespace fixdec::app::report {

struct StackedBar {
    std::string label;
    std::vector<double> values;  // one per stack, in stack order; negative or non-finite count as 0
    std::string annotation;
};

struct StackedBarChart {
    std::string title;
    std::string x_label;  // with units
    std::vector<std::string> stacks;
    std::vector<StackedBar> bars;
    bool normalise = true;
    std::vector<std::string> notes;
};

// The chart as a standalone SVG document.
std::string render_stacked_bars_svg(const StackedBarChart& c);

}  // namespace fixdec::app::report
