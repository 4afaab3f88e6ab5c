// The report's figures, built from the measurements: the accuracy/time frontier per cloth size,
// the share of frame time per stage, each case's motion per rung (ladder_plots.hpp), and pair-count
// reduction and broad-phase time against cloth size per backend.
#pragma once

#include "app/report/measurement.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fixdec::app::report {

struct PlotFile {
    std::string file;  // relative to the report folder
    std::string title;
    std::string caption;  // markdown under the image
    std::string svg;
};

// Points no other point beats on both axes (fewer or equal errors and less time), by errors.
std::vector<std::pair<double, double>> pareto_front(std::vector<std::pair<double, double>> pts);

// The cases of the backends group, in first-seen order.
std::vector<std::string> size_cases_in(const std::vector<Measurement>& all);

// 1 - pair_reduction against particles, per backend of the size group's case.
PlotFile pair_reduction_plot(const std::vector<Measurement>& all, const std::string& case_name);

// The fitted exponent b of time = a * particles^b for one backend of the size group.
std::optional<double> size_exponent(const std::vector<Measurement>& all, const std::string& case_name,
                                    const std::string& backend, bool broadphase_only);

// The exponent with two decimals, or "n/a".
std::string exponent_text(std::optional<double> e);

// Broad-phase time against particles, per backend of the size group's case, with fitted exponents.
PlotFile time_vs_size_plot(const std::vector<Measurement>& all, const std::string& case_name);

// Every figure of the report, in the order it shows them.
std::vector<PlotFile> report_plots(const std::vector<Measurement>& all);

}  // namespace fixdec::app::report
