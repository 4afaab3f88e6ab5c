// What each rung of the accuracy ladder costs, from the ladder and size groups: frame time as a
// ratio to IM's in the same run with the share of each stage, the ccd rung's counters, the
// motion beside IM's, the strain-limiting pass caps and what the substeps dial measures.
#pragma once

#include "app/report/markdown_table.hpp"
#include "app/report/measurement.hpp"

#include <optional>
#include <string>
#include <vector>

namespace fixdec::app::report {

// Below this share of the frame, a stage's time is not told apart from the noise of the others.
inline constexpr double kMeasurableShare = 0.01;

// The response takes under kMeasurableShare of the engine's frame.
bool response_negligible(const Measurement& m);

// Two configurations' frame times: "no measurable difference" when both responses are under 1%
// of their frames (what differs then is not the response), else a ratio "1.23x".
std::string time_ratio_text(const Measurement& m, const Measurement& base);

// The configuration of the same group, case, grid, backend, substeps, k and frames that runs
// `rung`; nullptr when the sweep has none.
const Measurement* same_run_with(const std::vector<Measurement>& all, const Measurement& m, const std::string& rung);

// The share of the frame of the strain-limiting stages (every stage named strain_limit*).
double strain_limit_ms(const Measurement& m);

// Per case of the ladder: each rung's frame time, its ratio to IM, the shares of its stages,
// errors per frame and the ccd counters.
MarkdownTable rung_cost_table(const std::vector<Measurement>& all, const std::string& base_rung);

// Per case and grid of the ladder and size groups: each rung's frame time divided by base_rung's.
MarkdownTable rung_ratio_table(const std::vector<Measurement>& all, const std::string& base_rung);

// The motion of `a` against `b` (same case, both with motion kept): the largest distance
// between their centres of mass over the frames both ran, relative to the cloth's size, and the
// ratio of their mean kinetic energies.
struct MotionComparison {
    double max_com_distance = 0.0;  // relative to the cloth's larger side
    int frame_of_max = 0;
    std::optional<double> ke_ratio;  // mean KE of a / mean KE of b; nullopt when b's is 0
    int frames = 0;
};
MotionComparison compare_motion(const Measurement& a, const Measurement& b);

// Per ladder case: ccd (and proximity) against IM: centre-of-mass distance, kinetic-energy ratio,
// and the largest impact zone as a share of the particles.
MarkdownTable motion_table(const std::vector<Measurement>& all, const std::string& base_rung);

// Per ladder case: its grid and frames, and the frames at which base_rung's run first touched
// itself, penetrated and crossed (why the sweep runs each case that long).
MarkdownTable case_frames_table(const std::vector<Measurement>& all, const std::string& base_rung);

// The answer in a few computed sentences: per rung, how many ladder and size runs were free of
// penetrations and crossings, each rung's frame time over base_rung's (range over the cases),
// the largest impact zone, and how many runs hit a strain-limiting pass cap.
std::vector<std::string> ladder_summary(const std::vector<Measurement>& all, const std::string& base_rung);

// Every configuration whose strain limiting ran its full pass cap in some frame.
MarkdownTable pass_cap_table(const std::vector<Measurement>& all);

// The knobs group's substeps runs with the frames at which each first touched itself,
// penetrated and crossed.
MarkdownTable substeps_table(const std::vector<Measurement>& all);

// Sentences explaining the substeps runs from their first-contact frames: whether they share a
// motion and what a penetration rate over their window compares.
std::vector<std::string> substeps_remarks(const std::vector<Measurement>& all);

}  // namespace fixdec::app::report
