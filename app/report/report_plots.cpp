#include "app/report/report_plots.hpp"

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

PlotFile frontier_plot(const std::vector<Measurement>& all)
{
    ScatterPlot p;
    p.title = "Accuracy against time: one point per configuration";
    p.x_label = "penetrations + missed contacts per frame (log(1 + v) scale)";
    p.y_label = "engine time per frame (ms, log scale, median of repeats)";
    p.x_scale = Scale::Log1p;
    p.y_scale = Scale::Log;
    std::vector<std::pair<double, double>> pts;
    int unmeasured = 0;  // configurations without both penetrations and missed contacts measured
    for (const auto& rung : response_rungs()) {
        PlotSeries s;
        s.name = rung.name;
        s.legend = rung.label;
        for (const auto* m : select(all, {"", "", "", rung.name})) {
            const auto errors = m->errors_per_frame();
            if (!errors) {
                ++unmeasured;
                continue;
            }
            s.points.push_back({*errors, m->frame().median, m->config.id()});
            pts.emplace_back(*errors, m->frame().median);
        }
        if (!s.points.empty()) p.series.push_back(std::move(s));
    }
    p.overlays.push_back({"Pareto front", pareto_front(pts)});
    p.notes.push_back("Pareto front: the configurations no other one beats on both time and errors.");
    p.notes.push_back("Every group of the sweep is shown: cloth sizes differ, so time also reflects size.");
    if (unmeasured > 0)
        p.notes.push_back("Not shown: " + std::to_string(unmeasured) +
                          " configurations whose oracles did not measure both penetrations and missed contacts.");
    return {"frontier.svg", p.title,
            "Each point is one configuration (case, grid, backend, response, substeps, k); errors are what the oracles "
            "found (triangle-triangle penetrations plus contacts the engine missed), time is the engine's frame "
            "without the oracles.",
            render_scatter_svg(p)};
}

std::vector<std::string> size_cases_in(const std::vector<Measurement>& all)
{
    std::vector<std::string> out;
    for (const auto& m : all)
        if (m.config.group == "size" && std::find(out.begin(), out.end(), m.config.case_name) == out.end())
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
    const auto ms = select(all, {"size", case_name, "", ""});
    for (const auto& b : backends_in(ms)) {
        PlotSeries s;
        s.name = b;
        if (spec.legend) s.legend = spec.legend(b);
        s.connect = true;
        for (const auto* m : select(all, {"size", case_name, b, ""}))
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
    for (const auto* m : select(all, {"size", case_name, backend, ""})) {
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

PlotFile stage_share_plot(const std::vector<Measurement>& all)
{
    StackedBarChart c;
    c.title = "Share of frame time per stage (the seed's scenes)";
    c.x_label = "share of the frame's time, engine and oracles (%)";
    const auto ms = select(all, {"seed", "", "", ""});
    std::vector<std::string> oracles;
    for (const auto* m : ms)
        for (const auto& o : m->oracle_names())
            if (std::find(oracles.begin(), oracles.end(), o) == oracles.end()) oracles.push_back(o);
    c.stacks = {"effects and integration", "broad phase", "response"};
    for (const auto& o : oracles) c.stacks.push_back("oracle " + o);
    for (const auto* m : ms) {
        StackedBar b;
        b.label = m->config.case_name + " " + m->config.backend + " " + m->config.response;
        b.values = {m->effects().median, m->broadphase().median, m->response().median};
        double total = m->frame().median;
        for (const auto& o : oracles) {
            b.values.push_back(m->oracle(o).median);
            total += m->oracle(o).median;
        }
        b.annotation = fixed(total) + " ms";
        c.bars.push_back(std::move(b));
    }
    c.notes.push_back(
        "Medians of the repeats, per frame; the number after each bar is the frame's total (engine + oracles).");
    c.notes.push_back(
        "Effects and integration: the engine step minus broad phase and response (springs, strain limiting, wind, ...).");
    return {"stage_shares.svg", c.title,
            "Where a frame's time goes, from frames.csv: effects, broad phase, response, and each oracle.",
            render_stacked_bars_svg(c)};
}

std::vector<PlotFile> report_plots(const std::vector<Measurement>& all)
{
    std::vector<PlotFile> out;
    out.push_back(frontier_plot(all));
    for (const auto& c : size_cases_in(all)) {
        out.push_back(pair_reduction_plot(all, c));
        out.push_back(time_vs_size_plot(all, c));
    }
    out.push_back(stage_share_plot(all));
    return out;
}

}  // namespace fixdec::app::report
