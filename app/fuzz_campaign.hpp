#pragma once
// Fuzzed crumpling campaigns: random scenes from (seed, case index), each run under the oracles;
// a failing case is shrunk (frames, grid, effects) while its failure persists and written as a
// replayable scene. The same seed gives the same cases on any machine: the generator uses its
// own integer RNG (splitmix64), not the standard library's implementation-defined distributions.
#include "app/run_job.hpp"
#include "core/scene/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fixdec::app {

Scene generate_fuzz_scene(std::uint64_t seed, std::uint64_t index);

struct FuzzCaseResult {
    std::uint64_t index = 0;
    bool failed = false;
    std::string kind;         // penetration | missed_contact | non_finite | internal_error
    std::string discrepancy;  // first discrepancy (JSON)
    std::string error;        // internal error message
    std::uint64_t bound_violations = 0;
    double seconds = 0.0;
    Scene minimised;  // valid when failed
    int shrink_trials = 0;
};

// The minimiser's next smaller grid along one axis (0: nx, 1: ny): two thirds of the nodes, at
// least 4 (none when already 4), resized by report::resize_scene (pins, thickness, fold gap).
std::optional<Scene> smaller_grid(const Scene& s, int axis);

// Runs one case and, when it fails, minimises it.
FuzzCaseResult run_fuzz_case(std::uint64_t seed, std::uint64_t index, int max_shrink_trials);

struct FuzzOptions {
    std::uint64_t seed = 1;
    std::uint64_t cases = 100;
    int jobs = 1;
    double time_budget_s = 0.0;  // 0: none
    std::uint64_t shard = 0, shards = 1;
    int max_shrink_trials = 24;
    bool progress = false;
    std::filesystem::path out_dir;
    std::filesystem::path junit;  // empty: none
};

struct FuzzSummary {
    std::uint64_t cases_run = 0;
    std::uint64_t failures = 0;
    std::map<std::string, std::uint64_t> failures_by_kind;
    double wall_s = 0.0;
};

// Writes DIR/fuzz.json and DIR/failures/case-N/{scene.toml, discrepancy.json, replay.sh}.
FuzzSummary run_fuzz_campaign(const FuzzOptions& options);

// Joins the fuzz.json of several shard directories into out_dir/fuzz.json.
FuzzSummary merge_fuzz_results(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir);

}  // namespace fixdec::app
