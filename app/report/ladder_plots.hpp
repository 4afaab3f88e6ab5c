// The ladder's figures: the accuracy/time frontier per cloth size (ladder and size groups),
// where each rung's frame goes (stage shares), and each case's motion per rung (centre-of-mass
// height and kinetic energy per frame).
#pragma once

#include "app/report/measurement.hpp"
#include "app/report/report_plots.hpp"

#include <string>
#include <vector>

namespace fixdec::app::report {

// The grids of the ladder and size groups, smallest first.
std::vector<int> frontier_grids(const std::vector<Measurement>& all);

// Penetrations + crossings per frame against the engine's frame time on one grid, one point per
// case and rung, with the Pareto front. nullopt-free: a configuration without both counts is
// left out and the plot says how many.
PlotFile frontier_plot_for_grid(const std::vector<Measurement>& all, int grid);

// The share of each stage in the ladder's frames, one bar per case and rung.
PlotFile ladder_stage_plot(const std::vector<Measurement>& all);

// The centre of mass's height per frame, one line per rung, for one ladder case.
PlotFile motion_plot(const std::vector<Measurement>& all, const std::string& case_name);

// The kinetic energy per frame, one line per rung, for one ladder case.
PlotFile energy_plot(const std::vector<Measurement>& all, const std::string& case_name);

// The ladder's cases that kept their motion, in sweep order.
std::vector<std::string> motion_cases(const std::vector<Measurement>& all);

}  // namespace fixdec::app::report
