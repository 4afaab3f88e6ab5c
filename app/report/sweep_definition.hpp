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

#include <algorithm>
#include <string>
#include <vector>

namespace fixdec::app::report {

struct SweepConfig {
    std::string group;       // seed | size | knobs
    std::string case_name;   // file stem under --cases
    int grid = 0;            // n of the n x n grid (resolved: never 0)
    std::string backend;
    std::string response;
    int substeps = 0;
    int k = 0;
    int frames = 0;

    int particles() const { return grid * grid; }
    // Unique within a sweep: names the run in tables and in sweep.json.
    std::string id() const
    {
        return group + "/" + case_name + "/" + std::to_string(grid) + "x" + std::to_string(grid) + "/" + backend + "/" +
               response + "/s" + std::to_string(substeps) + "/k" + std::to_string(k) + "/f" + std::to_string(frames);
    }
    friend bool operator==(const SweepConfig&, const SweepConfig&) = default;
};

// A case's own settings, read from its file: what a configuration keeps when it does not vary it.
struct CaseDefaults {
    std::string name;
    int grid = 0;            // the scene's nx (the cases are square)
    int substeps = 0;
    int k = 0;
    int frames = 0;
};

struct SweepPlan {
    std::vector<std::string> seed_cases = {"hanging-1", "hanging-2", "hanging-3"};
    std::vector<std::string> size_cases = {"hanging-1", "crumple-twist", "crumple-squeeze"};
    std::vector<std::string> knob_cases = {"hanging-1", "crumple-squeeze"};
    int seed_grid = 0;       // 0: the case's own grid
    int seed_frames = 500;   // the seed averages over 500 frames
    // Up to 48 x 48: the engine's frame (strain limiting above all) grows faster than n, and a
    // 64 x 64 grid alone would take the full sweep past half an hour on two cores.
    std::vector<int> sizes = {16, 24, 32, 48};
    int size_frames = 100;
    int knob_grid = 0;       // 0: the case's own grid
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

// The backends that implement the seed's FixDeC cull (and take k): every registered backend whose
// name starts with "fixdec".
inline bool is_fixdec_backend(const std::string& backend) { return backend.rfind("fixdec", 0) == 0; }

inline SweepPlan full_plan() { return SweepPlan{}; }

// Small enough to finish in well under a minute: few frames, 16x16..24x24 grids, a subset of the
// backends (brute force, the project's FixDeC and the uniform grid) and every rung.
inline SweepPlan quick_plan()
{
    SweepPlan p;
    p.quick = true;
    p.seed_grid = 24;
    p.seed_frames = 20;
    p.sizes = {16, 24};
    p.size_frames = 20;
    p.knob_grid = 24;
    p.knob_frames = 20;
    p.knob_cases = {"hanging-1"};
    std::vector<std::string> subset;
    for (const auto& b : broadphase_names())
        if (b == "brute" || b == "fixdec" || b == "grid") subset.push_back(b);
    p.backends = subset;
    p.brute_max_particles = 24 * 24;
    p.substeps = {2, 4};
    p.ks = {1, 2};
    p.repeats = 2;
    return p;
}

// Every frame count of the plan set to `frames` (the --frames option).
inline void set_all_frames(SweepPlan& p, int frames)
{
    p.seed_frames = frames;
    p.size_frames = frames;
    p.knob_frames = frames;
}

// Expands the plan. `defaults` must hold every case the plan names (the caller read them from
// the case files). Configurations are unique: a duplicate within a group is dropped.
inline std::vector<SweepConfig> build_sweep(const SweepPlan& p, const std::vector<CaseDefaults>& defaults)
{
    auto find = [&](const std::string& name) -> const CaseDefaults& {
        for (const auto& d : defaults)
            if (d.name == name) return d;
        throw InputError("sweep: no case named '" + name + "'");
    };
    std::vector<SweepConfig> out;
    auto add = [&](SweepConfig c) {
        if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(std::move(c));
    };
    auto has_backend = [&](const std::string& b) { return std::find(p.backends.begin(), p.backends.end(), b) != p.backends.end(); };
    auto brute_allowed = [&](int grid) { return grid * grid <= p.brute_max_particles; };

    for (const auto& name : p.seed_cases) {
        const auto& d = find(name);
        const int grid = p.seed_grid > 0 ? p.seed_grid : d.grid;
        for (const auto& response : p.responses)
            for (const auto& backend : p.backends) {
                const bool brute = backend == p.brute_backend;
                if (!brute && !is_fixdec_backend(backend)) continue;
                if (brute && !brute_allowed(grid)) continue;
                add({"seed", name, grid, backend, response, d.substeps, d.k, p.seed_frames});
            }
    }
    for (const auto& name : p.size_cases) {
        const auto& d = find(name);
        for (int grid : p.sizes)
            for (const auto& backend : p.backends) {
                if (backend == p.brute_backend && !brute_allowed(grid)) continue;
                add({"size", name, grid, backend, p.size_response, d.substeps, d.k, p.size_frames});
            }
    }
    for (const auto& name : p.knob_cases) {
        const auto& d = find(name);
        const int grid = p.knob_grid > 0 ? p.knob_grid : d.grid;
        const std::string main_fixdec = has_backend("fixdec") ? "fixdec" : "";
        if (!main_fixdec.empty())
            for (int s : p.substeps)
                for (const auto& response : p.responses)
                    add({"knobs", name, grid, main_fixdec, response, s, d.k, p.knob_frames});
        for (int k : p.ks)
            for (const auto& backend : p.backends)
                if (is_fixdec_backend(backend)) add({"knobs", name, grid, backend, p.size_response, d.substeps, k, p.knob_frames});
    }
    return out;
}

} // namespace fixdec::app::report
