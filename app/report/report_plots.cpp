#include "app/report/report_plots.hpp"

#include "app/report/ladder_plots.hpp"
#include "app/report/measurement_lookup.hpp"
#include "app/report/number_format.hpp"
#include "app/report/response_rungs.hpp"
#include "app/report/scatter_plot.hpp"
#include "app/report/stacked_bar_chart.hpp"
#include "app/report/statistics.hpp"

#include <algorithm>
#include <functional>

namespace fixdec::app::report {

std::vector<std::pair<double, double>> pareto_front(std::vector<std::pair<double, double>> pts)
{
    std::sort(pts.begin(), pts.end());
    std::vector<std::pair<double, double>> front;
    for (const auto& p : pts)
        if (front.empty() || p.second < front.back().second) front.push_back(p);
    return front;
}

std::vector<std::string> size_cases_in(const std::vector<Measurement>& all)
{
    std::vector<std::string> out;
    for (const auto& m : all)
        if (m.config.group == "backends" && std::find(out.begin(), out.end(), m.config.case_name) == out.end())
            out.push_back(m.config.case_name);
    return out;
}

namespace {
// What differs between the plots of the size group: one series per backend of the case, cloth
// size (particles) on a log x axis against `y` on a log y axis.
struct SizeGroupPlot {
    std::string file_stem;  // the file is FILE_STEM_CASE.svg
    std::string title;      // followed by ": CASE"
    std::string y_label;
    std::string caption;
    std::vector<std::string> notes;
    std::function<double(const Measurement&)> y;
    std::function<std::string(const std::string& backend)> legend;  // empty: the backend's name
};

PlotFile size_group_plot(const std::vector<Measurement>& all, const std::string& case_name, const SizeGroupPlot& spec)
{
    ScatterPlot p;
    p.title = spec.title + ": " + case_name;
    p.x_label = "cloth size (particles, log scale)";
    p.y_label = spec.y_label;
    p.x_scale = Scale::Log;
    p.y_scale = Scale::Log;
    const auto ms = select(all, {"backends", case_name, "", ""});
    for (const auto& b : backends_in(ms)) {
        PlotSeries s;
        s.name = b;
        if (spec.legend) s.legend = spec.legend(b);
        s.connect = true;
        for (const auto* m : select(all, {"backends", case_name, b, ""}))
            s.points.push_back({static_cast<double>(m->particles), spec.y(*m), m->config.id()});
        p.series.push_back(std::move(s));
    }
    p.notes = spec.notes;
    return {spec.file_stem + "_" + case_name + ".svg", p.title, spec.caption, render_scatter_svg(p)};
}
}  // namespace

PlotFile pair_reduction_plot(const std::vector<Measurement>& all, const std::string& case_name)
{
    SizeGroupPlot spec;
    spec.file_stem = "pair_reduction";
    spec.title = "Pair-count reduction against cloth size";
    spec.y_label = "1 - pair_reduction: pair tests / brute-force pairs (log)";
    spec.caption = "The fraction of brute force's pair tests each backend still performs, summed over all frames.";
    spec.notes = {
        "pair_reduction = 1 - candidate pair tests / non-neighbour pairs (what brute force tests); lower is fewer tests.",
        "Backends with identical counts draw on top of each other (the last one listed shows)."};
    spec.y = [](const Measurement& m) { return 1.0 - m.pair_reduction; };
    return size_group_plot(all, case_name, spec);
}

std::optional<double> size_exponent(const std::vector<Measurement>& all, const std::string& case_name,
                                    const std::string& backend, bool broadphase_only)
{
    std::vector<double> x, y;
    for (const auto* m : select(all, {"backends", case_name, backend, ""})) {
        x.push_back(m->particles);
        y.push_back(broadphase_only ? m->broadphase().median : m->frame().median);
    }
    return power_law_exponent(x, y);
}

std::string exponent_text(std::optional<double> e) { return e ? fixed(*e, 2) : std::string("n/a"); }

PlotFile time_vs_size_plot(const std::vector<Measurement>& all, const std::string& case_name)
{
    SizeGroupPlot spec;
    spec.file_stem = "time_vs_size";
    spec.title = "Broad-phase time against cloth size";
    spec.y_label = "broad-phase time per frame (ms, log, median)";
    spec.caption =
        "Broad-phase time per frame against particles on log-log axes; the legend gives each backend's fitted exponent.";
    spec.notes = {"Exponent: least-squares slope of log(time) on log(particles); 1 is linear, 2 is brute force's n^2.",
                  "Broad-phase time: detection in every substep plus the end-of-frame detection the oracles compare."};
    spec.y = [](const Measurement& m) { return m.broadphase().median; };
    spec.legend = [&](const std::string& backend) {
        return backend + ": exponent " + exponent_text(size_exponent(all, case_name, backend, true));
    };
    return size_group_plot(all, case_name, spec);
}

std::vector<PlotFile> report_plots(const std::vector<Measurement>& all)
{
    std::vector<PlotFile> out;
    for (int grid : frontier_grids(all)) out.push_back(frontier_plot_for_grid(all, grid));
    out.push_back(ladder_stage_plot(all));
    for (const auto& c : motion_cases(all)) {
        out.push_back(motion_plot(all, c));
        out.push_back(energy_plot(all, c));
    }
    for (const auto& c : size_cases_in(all)) {
        out.push_back(pair_reduction_plot(all, c));
        out.push_back(time_vs_size_plot(all, c));
    }
    return out;
}

}  // namespace fixdec::app::report
