// A scatter plot (optionally with lines through each series) rendered as SVG: a frame, grid
// lines at the ticks, tick labels, axis labels with units, a legend, and one <circle
// class="data"> per data point. A point a log axis cannot show (v <= 0) is drawn hollow at the
// axis floor and the plot says so in a note, so no measurement silently disappears.
#pragma once

#include "app/report/axis_scale.hpp"

#include <string>
#include <utility>
#include <vector>

namespace fixdec::app::report {

struct PlotPoint {
    double x = 0.0, y = 0.0;
    std::string tooltip;  // shown by browsers on hover (<title> is not used to keep one element per point)
};

struct PlotSeries {
    std::string name;    // identifies the series (data-series attribute)
    std::string legend;  // legend text; empty: the name
    std::vector<PlotPoint> points;
    bool connect = false;  // draw a line through the points in x order
};

// A line that is not data (a fitted frontier, a reference): drawn dashed, listed in the legend.
struct PlotOverlay {
    std::string legend;
    std::vector<std::pair<double, double>> points;
};

struct ScatterPlot {
    std::string title;
    std::string x_label, y_label;  // with units, e.g. "time per frame (ms)"
    Scale x_scale = Scale::Linear, y_scale = Scale::Linear;
    bool x_include_zero = false, y_include_zero = false;
    std::vector<PlotSeries> series;
    std::vector<PlotOverlay> overlays;
    std::vector<std::string> notes;
};

// The plot as a standalone SVG document.
std::string render_scatter_svg(const ScatterPlot& p);

}  // namespace fixdec::app::report
