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

// The generator's ranges: standard (grid 6..18 a side, 10..40 frames) or deep (grid 16..64 a
// side, 40..300 frames).
enum class FuzzProfile : std::uint8_t { standard, deep };

constexpr std::string_view name_of(FuzzProfile p)
{
    switch (p) {
    case FuzzProfile::standard: return "standard";
    case FuzzProfile::deep: return "deep";
    }
    return {};
}

// What a campaign's scenes are drawn from (one struct for the command, the campaign and the tests).
struct FuzzGenerator {
    FuzzProfile profile = FuzzProfile::standard;
    // The responses a case picks from, uniformly; empty: every registered response (Response's
    // name_of). A case whose response is intersection_free() is judged by the continuous oracle
    // too, so its penetrations and crossings are failures.
    std::vector<Response> responses;
};

// Parses a comma-separated list of response names (exact names of the Response registry);
// throws InputError naming the option and the valid names.
std::vector<Response> parse_fuzz_responses(const std::string& list);

Scene generate_fuzz_scene(std::uint64_t seed, std::uint64_t index, const FuzzGenerator& generator = {});

struct FuzzCaseResult {
    std::uint64_t index = 0;
    bool failed = false;
    std::string kind;                    // penetration | missed_contact | crossing | non_finite | internal_error
    Response response = Response::none;  // the case's self-collision response
    std::string discrepancy;             // first discrepancy (JSON)
    std::string error;                   // internal error message
    std::uint64_t bound_violations = 0;
    double seconds = 0.0;
    Scene minimised;  // valid when failed
    int shrink_trials = 0;
};

// The minimiser's next smaller grid along one axis (0: nx, 1: ny): two thirds of the nodes, at
// least 4 (none when already 4), resized by report::resize_scene (pins, thickness, fold gap).
std::optional<Scene> smaller_grid(const Scene& s, int axis);

// Runs one case and, when it fails, minimises it.
FuzzCaseResult run_fuzz_case(std::uint64_t seed, std::uint64_t index, int max_shrink_trials,
                             const FuzzGenerator& generator = {});

struct FuzzOptions {
    std::uint64_t seed = 1;
    std::uint64_t cases = 100;
    int jobs = 1;
    double time_budget_s = 0.0;  // 0: none
    std::uint64_t shard = 0, shards = 1;
    int max_shrink_trials = 24;
    FuzzGenerator generator;
    bool progress = false;
    std::filesystem::path out_dir;
    std::filesystem::path junit;  // empty: none
};

struct FuzzSummary {
    std::uint64_t cases_run = 0;
    std::uint64_t failures = 0;
    std::map<std::string, std::uint64_t> failures_by_kind;
    std::map<std::string, std::uint64_t> cases_by_response, failures_by_response;
    double wall_s = 0.0;
};

// Writes DIR/fuzz.json and DIR/failures/case-N/{scene.toml, discrepancy.json, replay.sh}.
FuzzSummary run_fuzz_campaign(const FuzzOptions& options);

// Joins the fuzz.json of several shard directories into out_dir/fuzz.json.
FuzzSummary merge_fuzz_results(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir);

}  // namespace fixdec::app
