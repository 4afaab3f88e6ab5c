#include "app/report/scatter_plot.hpp"

#include "app/report/svg_document.hpp"

#include <algorithm>
#include <utility>

namespace fixdec::app::report {

std::string render_scatter_svg(const ScatterPlot& p)
{
    const double width = 900, plot_left = 80, plot_top = 50, legend_width = 270;
    const double notes_height = 16.0 * (p.notes.size() + 1);
    const double height = std::max(480.0, 60.0 + 20.0 * (p.series.size() + p.overlays.size()) + 120.0) + notes_height;
    const double plot_right = width - legend_width, plot_bottom = height - 60 - notes_height;

    std::vector<double> xs, ys;
    for (const auto& s : p.series)
        for (const auto& pt : s.points) xs.push_back(pt.x), ys.push_back(pt.y);
    for (const auto& o : p.overlays)
        for (const auto& [x, y] : o.points) xs.push_back(x), ys.push_back(y);
    const AxisMap ax = fit_axis(p.x_scale, xs, p.x_include_zero);
    const AxisMap ay = fit_axis(p.y_scale, ys, p.y_include_zero);
    auto px = [&](double x) { return plot_left + ax.fraction(x) * (plot_right - plot_left); };
    auto py = [&](double y) { return plot_bottom - ay.fraction(y) * (plot_bottom - plot_top); };

    SvgDocument svg(width, height, p.title, p.x_label + " against " + p.y_label);
    svg.text(plot_left, 28, p.title, {{"class", "title"}});
    for (const auto& t : ax.ticks) {
        const double x = px(t.value);
        svg.line(x, plot_top, x, plot_bottom, {{"class", "grid"}});
        svg.line(x, plot_bottom, x, plot_bottom + 5, {{"stroke", "#444"}});
        svg.text(x, plot_bottom + 18, t.label, {{"class", "tick-label"}, {"text-anchor", "middle"}});
    }
    for (const auto& t : ay.ticks) {
        const double y = py(t.value);
        svg.line(plot_left, y, plot_right, y, {{"class", "grid"}});
        svg.line(plot_left - 5, y, plot_left, y, {{"stroke", "#444"}});
        svg.text(plot_left - 8, y + 4, t.label, {{"class", "tick-label"}, {"text-anchor", "end"}});
    }
    svg.rect(plot_left, plot_top, plot_right - plot_left, plot_bottom - plot_top, {{"class", "frame"}});
    svg.text(0.5 * (plot_left + plot_right), plot_bottom + 42, p.x_label,
             {{"class", "axis-label"}, {"text-anchor", "middle"}});
    const double ymid = 0.5 * (plot_top + plot_bottom);
    svg.text(
        18, ymid, p.y_label,
        {{"class", "axis-label"}, {"text-anchor", "middle"}, {"transform", "rotate(-90 18 " + svg_number(ymid) + ")"}});

    bool clamped_any = false;
    for (std::size_t si = 0; si < p.series.size(); ++si) {
        const auto& s = p.series[si];
        const std::string colour = series_colour(si);
        if (s.connect && s.points.size() > 1) {
            std::vector<std::pair<double, double>> line;
            std::vector<PlotPoint> sorted = s.points;
            std::sort(sorted.begin(), sorted.end(), [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x; });
            for (const auto& pt : sorted)
                if (ax.representable(pt.x) && ay.representable(pt.y)) line.emplace_back(px(pt.x), py(pt.y));
            if (line.size() > 1)
                svg.path(svg_polyline_path(line),
                         {{"class", "series-line"}, {"fill", "none"}, {"stroke", colour}, {"stroke-width", "1.5"}});
        }
        for (const auto& pt : s.points) {
            const bool clamped = !ax.representable(pt.x) || !ay.representable(pt.y);
            clamped_any = clamped_any || clamped;
            SvgAttributes a = {{"class", clamped ? "data clamped" : "data"}, {"data-series", s.name}};
            if (!pt.tooltip.empty()) a.emplace_back("data-label", pt.tooltip);
            if (clamped)
                a.insert(a.end(), {{"fill", "none"}, {"stroke", colour}, {"stroke-width", "1.5"}});
            else
                a.insert(a.end(), {{"fill", colour}, {"fill-opacity", "0.8"}});
            svg.circle(px(pt.x), py(pt.y), 4, a);
        }
    }
    for (const auto& o : p.overlays) {
        std::vector<std::pair<double, double>> line;
        for (const auto& [x, y] : o.points)
            if (ax.representable(x) && ay.representable(y)) line.emplace_back(px(x), py(y));
        if (line.size() > 1)
            svg.path(svg_polyline_path(line), {{"class", "overlay"},
                                               {"fill", "none"},
                                               {"stroke", "#444"},
                                               {"stroke-width", "1.2"},
                                               {"stroke-dasharray", "5 4"}});
    }

    double ly = plot_top + 10;
    const double lx = plot_right + 20;
    for (std::size_t si = 0; si < p.series.size(); ++si) {
        const auto& s = p.series[si];
        svg.open_group({{"class", "legend-item"}, {"data-series", s.name}});
        svg.circle(lx + 6, ly - 4, 5, {{"fill", series_colour(si)}});
        svg.text(lx + 18, ly, s.legend.empty() ? s.name : s.legend, {{"class", "legend-text"}});
        svg.close_group();
        ly += 20;
    }
    for (const auto& o : p.overlays) {
        svg.open_group({{"class", "legend-overlay"}});
        svg.line(lx, ly - 4, lx + 12, ly - 4, {{"stroke", "#444"}, {"stroke-dasharray", "5 4"}});
        svg.text(lx + 18, ly, o.legend, {{"class", "legend-text"}});
        svg.close_group();
        ly += 20;
    }
    std::vector<std::string> notes = p.notes;
    if (clamped_any) notes.push_back("Hollow markers: values a log axis cannot show (<= 0), drawn at the axis floor.");
    double ny = plot_bottom + 64;
    for (const auto& n : notes) {
        svg.text(plot_left, ny, n, {{"class", "note"}});
        ny += 16;
    }
    return svg.str();
}

}  // namespace fixdec::app::report
