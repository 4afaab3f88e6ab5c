#include "app/report/stacked_bar_chart.hpp"

#include "app/report/svg_document.hpp"

#include <algorithm>
#include <cmath>

namespace fixdec::app::report {

std::string render_stacked_bars_svg(const StackedBarChart& c)
{
    const double label_width = 250, plot_left = label_width + 10, plot_top = 50, bar_height = 18, bar_gap = 8;
    const double annotation_width = 90, legend_height = 24;
    const double width = 980, plot_right = width - annotation_width;
    const double plot_bottom = plot_top + c.bars.size() * (bar_height + bar_gap) + bar_gap;
    const double height = plot_bottom + 50 + legend_height * ((c.stacks.size() + 3) / 4) + 16.0 * c.notes.size() + 10;

    auto clean = [](double v) { return std::isfinite(v) && v > 0.0 ? v : 0.0; };
    std::vector<double> totals;
    for (const auto& b : c.bars) {
        double t = 0.0;
        for (double v : b.values) t += clean(v);
        totals.push_back(t);
    }
    const AxisMap ax = c.normalise ? fit_axis(Scale::Linear, {0.0, 100.0}) : fit_axis(Scale::Linear, totals, true);
    auto px = [&](double v) { return plot_left + ax.fraction(v) * (plot_right - plot_left); };

    SvgDocument svg(width, height, c.title, c.x_label);
    svg.text(10, 28, c.title, {{"class", "title"}});
    for (const auto& t : ax.ticks) {
        const double x = px(t.value);
        svg.line(x, plot_top, x, plot_bottom, {{"class", "grid"}});
        svg.line(x, plot_bottom, x, plot_bottom + 5, {{"stroke", "#444"}});
        svg.text(x, plot_bottom + 18, t.label, {{"class", "tick-label"}, {"text-anchor", "middle"}});
    }
    svg.text(0.5 * (plot_left + plot_right), plot_bottom + 38, c.x_label,
             {{"class", "axis-label"}, {"text-anchor", "middle"}});

    for (std::size_t bi = 0; bi < c.bars.size(); ++bi) {
        const auto& b = c.bars[bi];
        const double y = plot_top + bar_gap + bi * (bar_height + bar_gap);
        svg.text(plot_left - 8, y + bar_height - 5, b.label, {{"class", "tick-label"}, {"text-anchor", "end"}});
        double acc = 0.0;
        const double scale = c.normalise ? (totals[bi] > 0.0 ? 100.0 / totals[bi] : 0.0) : 1.0;
        for (std::size_t si = 0; si < c.stacks.size(); ++si) {
            const double v = si < b.values.size() ? clean(b.values[si]) * scale : 0.0;
            const double x0 = px(acc), x1 = px(acc + v);
            const std::string d = "M " + svg_number(x0) + " " + svg_number(y) + " H " + svg_number(x1) + " V " +
                                  svg_number(y + bar_height) + " H " + svg_number(x0) + " Z";
            svg.path(d, {{"class", "data"},
                         {"data-series", c.stacks[si]},
                         {"data-label", b.label},
                         {"fill", series_colour(si)}});
            acc += v;
        }
        if (!b.annotation.empty())
            svg.text(plot_right + 6, y + bar_height - 5, b.annotation, {{"class", "tick-label"}});
    }
    svg.rect(plot_left, plot_top, plot_right - plot_left, plot_bottom - plot_top, {{"class", "frame"}});

    double ly = plot_bottom + 62;
    for (std::size_t si = 0; si < c.stacks.size(); ++si) {
        const double lx = plot_left + (si % 4) * 170.0;
        if (si > 0 && si % 4 == 0) ly += legend_height;
        svg.open_group({{"class", "legend-item"}, {"data-series", c.stacks[si]}});
        svg.rect(lx, ly - 10, 12, 12, {{"fill", series_colour(si)}});
        svg.text(lx + 18, ly, c.stacks[si], {{"class", "legend-text"}});
        svg.close_group();
    }
    double ny = ly + 22;
    for (const auto& n : c.notes) {
        svg.text(10, ny, n, {{"class", "note"}});
        ny += 16;
    }
    return svg.str();
}

}  // namespace fixdec::app::report
