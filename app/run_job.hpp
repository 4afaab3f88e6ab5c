// One `fixdec run`: scene -> engine frames -> oracle verdicts -> frames.csv, discrepancies.jsonl,
// summary.json. Reused by the commands that run many scenes (fuzz, report).
#pragma once

#include "app/replay.hpp"
#include "core/scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fixdec::app {

struct RunOptions {
    std::filesystem::path out_dir;
    std::optional<int> frames;              // overrides the scene
    bool export_meshes = false;
    bool progress = false;                  // progress bar on stderr
    std::optional<ReplayCommand> replay;    // the replay line of each discrepancy (none: empty)
    bool write_outputs = true;              // false: judge in memory only (fuzz trials)
    bool stop_at_first_violation = false;   // end the run at the first penetration or missed contact
};

struct RunTotals {
    int frames = 0;
    std::uint64_t penetrations = 0;
    std::uint64_t missed_contacts = 0;
    std::uint64_t bound_violations = 0;
    std::uint64_t oracle_disagreements = 0;
    std::uint64_t proximity_pairs = 0;
    std::uint64_t pairs_candidate = 0;
    std::uint64_t pairs_brute_force = 0;
    std::uint64_t pairs_contact = 0;
    double max_strain = 0.0;
    double wall_ms = 0.0;
    bool non_finite = false;                // a NaN or Inf appeared in the state
    int first_violation_frame = 0;          // 0: none (penetration, missed contact or NaN/Inf)
    std::string first_violation_kind;
    std::string first_discrepancy;          // JSON line of the first discrepancy of that frame
};

// Runs the scene and writes the outputs; throws InputError for bad options, std::runtime_error
// for I/O failures.
RunTotals run_scene(const Scene& scene, const RunOptions& options);

} // namespace fixdec::app
