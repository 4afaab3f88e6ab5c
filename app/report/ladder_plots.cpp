#include "app/report/ladder_plots.hpp"

#include "app/report/measurement_lookup.hpp"
#include "app/report/number_format.hpp"
#include "app/report/response_rungs.hpp"
#include "app/report/rung_costs.hpp"
#include "app/report/scatter_plot.hpp"
#include "app/report/stacked_bar_chart.hpp"

#include <algorithm>

namespace fixdec::app::report {

namespace {
bool on_ladder(const Measurement& m) { return m.config.group == "ladder" || m.config.group == "size"; }
}  // namespace

std::vector<int> frontier_grids(const std::vector<Measurement>& all)
{
    std::vector<int> out;
    for (const auto& m : all)
        if (on_ladder(m) && std::find(out.begin(), out.end(), m.config.grid) == out.end()) out.push_back(m.config.grid);
    std::sort(out.begin(), out.end());
    return out;
}

PlotFile frontier_plot_for_grid(const std::vector<Measurement>& all, int grid)
{
    const std::string g = std::to_string(grid) + "x" + std::to_string(grid);
    ScatterPlot p;
    p.title = "Accuracy against time on " + g + " cloth: one point per case and rung";
    p.x_label = "penetrations + crossings per frame (log(1 + v) scale)";
    p.y_label = "engine time per frame (ms, log scale, median of repeats)";
    p.x_scale = Scale::Log1p;
    p.y_scale = Scale::Log;
    std::vector<std::pair<double, double>> pts;
    int unmeasured = 0;
    for (const auto& rung : response_rungs()) {
        PlotSeries s;
        s.name = rung.name;
        s.legend = rung.label;
        for (const auto& m : all) {
            if (!on_ladder(m) || m.config.grid != grid || m.config.response != rung.name) continue;
            const auto pen = m.penetrations_per_frame(), cross = m.crossings_per_frame();
            if (!pen || !cross) {
                ++unmeasured;
                continue;
            }
            s.points.push_back({*pen + *cross, m.frame().median, m.config.id()});
            pts.emplace_back(*pen + *cross, m.frame().median);
        }
        if (!s.points.empty()) p.series.push_back(std::move(s));
    }
    p.overlays.push_back({"Pareto front", pareto_front(pts)});
    p.notes.push_back("Pareto front: the points no other one beats on both time and errors.");
    p.notes.push_back("Each case is one point per rung; cases differ in how much they crumple.");
    if (unmeasured > 0)
        p.notes.push_back("Not shown: " + std::to_string(unmeasured) +
                          " configurations without both penetrations and crossings measured.");
    return {"frontier_" + g + ".svg", "Frontier on " + g + " cloth",
            "Errors are what the exact oracles found in each frame: intersecting triangle pairs (CGAL) plus "
            "vertex-face and edge-edge crossings within the frame's substeps (the continuous oracle); time is the "
            "engine's frame (integration and every effect, without the oracles).",
            render_scatter_svg(p)};
}

PlotFile ladder_stage_plot(const std::vector<Measurement>& all)
{
    StackedBarChart c;
    c.title = "Where each rung's frame goes (the ladder)";
    c.x_label = "share of the engine's frame (%)";
    c.stacks = {"response", "broad phase + detection", "strain limiting", "rest (integration, springs, ...)"};
    for (const auto* m : select(all, {"ladder", "", "", ""})) {
        StackedBar b;
        b.label = m->config.case_name + " " + m->config.response;
        const double frame = m->frame().median, resp = m->response().median, bp = m->broadphase().median,
                     sl = strain_limit_ms(*m);
        b.values = {resp, bp, sl, std::max(0.0, frame - resp - bp - sl)};
        b.annotation = fixed(frame) + " ms";
        c.bars.push_back(std::move(b));
    }
    c.notes.push_back("Medians of the repeats, per frame; the number after each bar is the engine's frame.");
    c.notes.push_back("For proximity and ccd the response holds their own triangle/edge broad phase.");
    return {"stage_shares.svg", c.title,
            "Shares of the engine's frame per stage, from frames.csv (response_ms, broadphase_ms + detect_ms, the "
            "strain_limit stages, and the rest).",
            render_stacked_bars_svg(c)};
}

std::vector<std::string> motion_cases(const std::vector<Measurement>& all)
{
    std::vector<std::string> out;
    for (const auto& m : all)
        if (m.config.group == "ladder" && !m.motion.empty() &&
            std::find(out.begin(), out.end(), m.config.case_name) == out.end())
            out.push_back(m.config.case_name);
    return out;
}

namespace {
PlotFile per_frame_plot(const std::vector<Measurement>& all, const std::string& case_name, bool energy)
{
    ScatterPlot p;
    p.title = case_name + (energy ? ": kinetic energy per frame" : ": centre-of-mass height per frame");
    p.x_label = "frame";
    p.y_label = energy ? "kinetic energy (J, log scale)" : "centre-of-mass height y (m)";
    p.y_scale = energy ? Scale::Log : Scale::Linear;
    for (const auto* m : select(all, {"ladder", case_name, "", ""})) {
        if (m->motion.empty()) continue;
        PlotSeries s;
        s.name = m->config.response;
        s.legend = response_label(m->config.response);
        s.connect = true;
        for (std::size_t f = 0; f < m->motion.size(); ++f) {
            const auto& fm = m->motion[f];
            s.points.push_back({static_cast<double>(f + 1), energy ? fm.kinetic_energy : fm.com[1],
                                m->config.response + " frame " + std::to_string(f + 1)});
        }
        p.series.push_back(std::move(s));
    }
    const std::string file = (energy ? "energy_" : "motion_") + case_name + ".svg";
    return {file, p.title,
            energy ? "The cloth's kinetic energy at the end of each frame (frames.csv kinetic_energy), per rung."
                   : "The height of the cloth's centre of mass at the end of each frame (frames.csv com_y), per "
                     "rung; the motion table gives the full 3-D distance between rungs.",
            render_scatter_svg(p)};
}
}  // namespace

PlotFile motion_plot(const std::vector<Measurement>& all, const std::string& case_name)
{
    return per_frame_plot(all, case_name, false);
}

PlotFile energy_plot(const std::vector<Measurement>& all, const std::string& case_name)
{
    return per_frame_plot(all, case_name, true);
}

}  // namespace fixdec::app::report
