// One `fixdec run`: scene -> engine frames -> oracle verdicts -> frames.csv, discrepancies.jsonl,
// summary.json. Reused by the commands that run many scenes (fuzz, report).
#pragma once

#include "app/discrepancy_log.hpp"
#include "app/replay.hpp"
#include "app/run_metrics.hpp"
#include "core/scene/scene.hpp"
#include "oracle/oracle.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fixdec::app {

struct RunOptions {
    std::filesystem::path out_dir;
    std::optional<int> frames;  // overrides the scene
    bool export_meshes = false;
    bool progress = false;                           // progress bar on stderr
    std::optional<ReplayCommand> replay;             // the replay line of each discrepancy (none: empty)
    bool write_outputs = true;                       // false: judge in memory only (fuzz trials)
    bool stop_at_first_violation = false;            // end the run at the first penetration, missed contact or crossing
    std::optional<bool> judge_detections;            // overrides the scene's judge_detections
    std::uint64_t max_records = kDefaultMaxRecords;  // per kind in discrepancies.jsonl (>= 1)
    // Builds the oracles by name, with the run's options (empty: oracle::make_oracle); tests plug
    // fakes in here.
    std::function<std::unique_ptr<oracle::Oracle>(const std::string&, const oracle::OracleOptions&)> make_oracle;
};

// Totals of a run. A count is meaningful only when measured: see `measured` and measured_total().
struct RunTotals {
    int frames = 0;
    // The oracles' counts over all frames (the one set of counters, oracle/oracle.hpp; no
    // discrepancies: those are in `kinds` and discrepancies.jsonl).
    oracle::FrameVerdict sum;
    std::uint64_t bound_violations = 0;
    MeasuredSet measured;                     // what the enabled oracles measure
    bool detections_measured = false;         // detections_judged counts (an oracle compares detections)
    bool judge_detections_requested = false;  // --judge-detections or the scene's judge_detections
    bool judged_every_detection = false;      // substep detections were judged (asked, and an oracle can)
    KindTable kinds{};                        // per discrepancy kind: count, frames, worst frame, omitted
    std::uint64_t pairs_candidate = 0;
    std::uint64_t pairs_brute_force = 0;
    std::uint64_t pairs_contact = 0;
    double max_strain = 0.0;
    // Frames in which an iterative effect (strain limiting) stopped at its pass cap in some call,
    // and the first of them (0: none).
    int capped_frames = 0;
    int first_capped_frame = 0;
    double wall_ms = 0.0;
    bool non_finite = false;                                      // a NaN or Inf appeared in the state
    int first_violation_frame = 0;                                // 0: none (penetration, missed contact or NaN/Inf)
    std::optional<oracle::DiscrepancyKind> first_violation_kind;  // set with first_violation_frame
    std::string first_discrepancy;                                // JSON line of the first discrepancy of that frame

    // The counts as a verdict (no discrepancies), for gates and console lines.
    const oracle::FrameVerdict& counts() const { return sum; }
    // nullopt: metric not measured.
    std::optional<std::uint64_t> measured_total(oracle::Metric m) const;
};

// Runs the scene and writes the outputs; throws InputError for bad options, std::runtime_error
// for I/O failures.
RunTotals run_scene(const Scene& scene, const RunOptions& options);

}  // namespace fixdec::app
