// What `fixdec report` measures: a list of configurations, each one case run with one broad
// phase, one response rung, one substep count and one FixDeC k, under the oracles. Five groups,
// each answering one question:
//   ladder    every shipped case x the rungs PCM, IM, proximity and ccd, at the case's own grid
//             and over the frames in which it crumples: what accuracy costs in time, each rung's
//             stages, and each rung's motion (centre of mass, kinetic energy) beside IM's;
//   size      the ladder on smaller grids of two cases: the frontier per cloth size;
//   seed      the seed's scenes (hanging-1/2/3) x PCM and IM x {brute, the FixDeC backends}:
//             Tables I and II and the verdicts on the seed's claims;
//   backends  one crumpling case at several n x n grids x every backend (brute only on small
//             grids): pair-count reduction and broad-phase time against cloth size;
//   knobs     substeps with IM, and k x the FixDeC backends: what the other dials cost.
// A configuration's trajectory does not depend on its backend or k (the harness checks it), so
// the oracles that judge the trajectory (penetrations, crossings) run on the ladder, size and
// substeps runs; the seed, backends and k runs judge only what the backend decides (the
// `contacts` oracle: missed contacts).
#pragma once

#include "app/report/response_rungs.hpp"
#include "core/broadphase/broadphase.hpp"
#include "core/types.hpp"

#include <map>
#include <string>
#include <vector>

namespace fixdec::app::report {

struct SweepConfig {
    std::string group;      // ladder | size | seed | backends | knobs
    std::string case_name;  // file stem under --cases
    int grid = 0;           // n of the n x n grid (resolved: never 0)
    std::string backend;
    std::string response;
    int substeps = 0;
    int k = 0;
    int frames = 0;
    // The oracles of the judged run (the first repeat); empty: the case's own. The other repeats
    // run without oracles: they time the engine alone.
    std::vector<std::string> oracles;
    int repeats = 1;
    bool motion = false;  // keep the per-frame centre of mass and kinetic energy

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
    std::vector<std::string> ladder_cases = {"crumple-squeeze", "crumple-twist", "drop-on-sphere", "accordion-fold",
                                             "hanging-1",       "hanging-2",     "hanging-3"};
    // Frames per case, chosen from measurement (README of reports/): each case up to where it has
    // crumpled. crumple-squeeze first touches itself at frame 83, IM lets it penetrate at 131 and
    // the squeeze stops at frame 128: 200 frames hold 70 folded frames. crumple-twist first touches
    // itself at frame 162 (the twist ends at 120, the cloth coils after): its full 240.
    // drop-on-sphere touches at 23 and is pushed from frame 90 to 198: its full 200. accordion-fold
    // starts in contact and lands by frame 12 (its kinetic energy is down to a tenth by frame 40):
    // 40 frames, as the continuous oracle takes up to 3 s a frame on IM's crossings there.
    // hanging-1 first touches itself at frame 38: 100 frames for the hanging scenes.
    std::map<std::string, int> case_frames = {{"crumple-squeeze", 200}, {"crumple-twist", 240}, {"drop-on-sphere", 200},
                                              {"accordion-fold", 40},   {"hanging-1", 100},     {"hanging-2", 100},
                                              {"hanging-3", 100}};
    int all_frames = 0;  // > 0: every run has this many frames (--frames)
    std::vector<std::string> ladder_rungs = {"pcm", "im", "proximity", "ccd"};
    std::vector<std::string> costly_rungs = {"proximity", "ccd"};  // timed by the judged run alone
    std::string ladder_backend = "fixdec";
    std::vector<std::string> size_cases = {"crumple-squeeze", "drop-on-sphere"};
    std::vector<int> sizes = {16, 24};  // and the ladder's own grid
    // One larger grid on one case: what the costly rungs cost at 64 x 64 (its four runs take about
    // a quarter of the sweep).
    std::vector<std::string> large_size_cases = {"crumple-squeeze"};
    std::vector<int> large_sizes = {64};
    std::vector<std::string> seed_cases = {"hanging-1", "hanging-2", "hanging-3"};
    std::vector<std::string> seed_rungs = {"pcm", "im"};
    std::vector<std::string> backend_cases = {"crumple-squeeze"};
    std::vector<int> backend_sizes = {16, 24, 32, 48};
    int backend_repeats = 2;
    // hanging-1 at 1 substep runs strain limiting into its pass cap: the knobs show it.
    std::vector<std::string> knob_cases = {"crumple-squeeze", "hanging-1"};
    std::vector<int> substeps = {1, 2, 4, 8};
    std::string substeps_rung = "im";
    std::vector<int> ks = {1, 2, 3, 4};
    int grid = 0;  // > 0: the ladder, seed and knobs groups on this grid instead of the case's
    std::vector<std::string> backends = broadphase_names();
    std::string brute_backend = "brute";
    int brute_max_particles = 33 * 33;  // brute force is O(n^2): only on the seed's grid or smaller
    std::string base_rung = "im";       // the rung every ratio is taken against
    std::vector<std::string> backend_oracles = {"contacts"};  // what a backend decides
    int repeats = 3;
    bool quick = false;

    // The frames of a case's runs: all_frames, else case_frames, else the case's own.
    int frames_of(const CaseDefaults& d) const;
    int repeats_of(const std::string& rung) const;
};

// The backends that implement the seed's FixDeC cull (and take k): is_fixdec_family
// (core/broadphase/broadphase.hpp). An unknown name is none of them.
inline bool is_fixdec_backend(const std::string& backend)
{
    const auto b = enum_from_name<BroadphaseBackend>(backend);
    return b && is_fixdec_family(*b);
}

inline SweepPlan full_plan() { return SweepPlan{}; }

// Small enough to finish in well under a minute: 12 frames, 8x8..16x16 grids, every case on the
// ladder (the seed's tables read their penetrations from it), a subset of the backends (brute force, the project's FixDeC and the uniform grid), every rung.
SweepPlan quick_plan();

// Every frame count of the plan set to `frames` (the --frames option).
void set_all_frames(SweepPlan& p, int frames);

// Expands the plan. `defaults` must hold every case the plan names (the caller read them from
// the case files). Configurations are unique: a duplicate within a group is dropped. InputError
// for a case the plan names that `defaults` lacks.
std::vector<SweepConfig> build_sweep(const SweepPlan& p, const std::vector<CaseDefaults>& defaults);

// Every case the plan names, once.
std::vector<std::string> plan_cases(const SweepPlan& p);

}  // namespace fixdec::app::report
