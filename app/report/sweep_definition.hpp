// What `fixdec report` measures: a list of configurations, each one case run with one broad
// phase, one response rung, one substep count and one FixDeC k, under the scene's oracles.
// Three groups, each answering one question:
//   seed   the seed's scenes (hanging-1/2/3) x every rung x {brute, the FixDeC backends}:
//          Tables I and II and the verdicts on the seed's claims;
//   size   the hanging and crumple cases at several n x n grids x every backend (brute only on
//          small grids): pair-count reduction and time against cloth size;
//   knobs  substeps x every rung, and k x the FixDeC backends: what the ladder's other dials cost.
#pragma once

#include "app/report/response_rungs.hpp"
#include "core/broadphase/broadphase.hpp"
#include "core/types.hpp"

#include <string>
#include <vector>

namespace fixdec::app::report {

struct SweepConfig {
    std::string group;      // seed | size | knobs
    std::string case_name;  // file stem under --cases
    int grid = 0;           // n of the n x n grid (resolved: never 0)
    std::string backend;
    std::string response;
    int substeps = 0;
    int k = 0;
    int frames = 0;

    int particles() const { return grid * grid; }
    // Unique within a sweep: names the run in tables and in sweep.json.
    std::string id() const;
    friend bool operator==(const SweepConfig&, const SweepConfig&) = default;
};

// A case's own settings, read from its file: what a configuration keeps when it does not vary it.
struct CaseDefaults {
    std::string name;
    int grid = 0;  // the scene's nx (the cases are square)
    int substeps = 0;
    int k = 0;
    int frames = 0;
};

struct SweepPlan {
    std::vector<std::string> seed_cases = {"hanging-1", "hanging-2", "hanging-3"};
    std::vector<std::string> size_cases = {"hanging-1", "crumple-twist", "crumple-squeeze"};
    std::vector<std::string> knob_cases = {"hanging-1", "crumple-squeeze"};
    int seed_grid = 0;      // 0: the case's own grid
    int seed_frames = 500;  // the seed averages over 500 frames
    // Up to 48 x 48: the engine's frame (strain limiting above all) grows faster than n, and a
    // 64 x 64 grid alone would take the full sweep past half an hour on two cores.
    std::vector<int> sizes = {16, 24, 32, 48};
    int size_frames = 100;
    int knob_grid = 0;  // 0: the case's own grid
    int knob_frames = 100;
    std::vector<std::string> backends = broadphase_names();
    std::vector<std::string> responses = response_rung_names();
    std::string brute_backend = "brute";
    int brute_max_particles = 33 * 33;  // brute force is O(n^2): only on the seed's grid or smaller
    std::string size_response = "im";   // the cases' own rung
    std::vector<int> substeps = {1, 2, 4, 8};
    std::vector<int> ks = {1, 2, 3, 4};
    int repeats = 3;
    bool quick = false;
};

// The backends that implement the seed's FixDeC cull (and take k): is_fixdec_family
// (core/broadphase/broadphase.hpp). An unknown name is none of them.
inline bool is_fixdec_backend(const std::string& backend)
{
    const auto b = enum_from_name<BroadphaseBackend>(backend);
    return b && is_fixdec_family(*b);
}

inline SweepPlan full_plan() { return SweepPlan{}; }

// Small enough to finish in well under a minute: few frames, 16x16..24x24 grids, a subset of the
// backends (brute force, the project's FixDeC and the uniform grid) and every rung.
SweepPlan quick_plan();

// Every frame count of the plan set to `frames` (the --frames option).
void set_all_frames(SweepPlan& p, int frames);

// Expands the plan. `defaults` must hold every case the plan names (the caller read them from
// the case files). Configurations are unique: a duplicate within a group is dropped. InputError
// for a case the plan names that `defaults` lacks.
std::vector<SweepConfig> build_sweep(const SweepPlan& p, const std::vector<CaseDefaults>& defaults);

}  // namespace fixdec::app::report
