// Runs one sweep configuration: builds its scene from the case, runs it `repeats` times through
// run_scene (the same code path as `fixdec run`, oracles included) and reads each run's
// summary.json and frames.csv back into a Measurement.
#pragma once

#include "app/report/frames_csv.hpp"
#include "app/report/measurement.hpp"
#include "app/run_job.hpp"
#include "core/scene/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace fixdec::app::report {

// The case with the configuration applied: grid, substeps, and the self_collision effect's
// backend, response and k. Throws InputError when the case has no self_collision effect or the
// result is not a valid scene.
Scene configured_scene(const Scene& base, const SweepConfig& c);

namespace detail {
// One repeat's stage times from its frames.csv (`oracles`: the run's oracles, `effects`: its
// effects' timing names (summary.json), in order). The frame is integration plus every effect.
RepeatTiming timing_of(const FramesTable& t, const std::vector<std::string>& oracles,
                       const std::vector<std::string>& effects, double wall_ms);
// The first frame whose cell in `column` is above 0; 0 when none is; -1 when the column is
// missing or never measured.
int first_frame_over_zero(const FramesTable& t, const std::string& column);
// The strain-limiting stages of `scene` that stopped at their pass cap (iterations) in some frame
// without proving the limit (frames.csv `<stage>_capped` above 0).
std::vector<PassCapHits> pass_cap_hits(const FramesTable& t, const Scene& scene);
// com_x, com_y, com_z and kinetic_energy per frame, up to the first frame without them.
std::vector<FrameMotion> motion_of(const FramesTable& t);
// A 64-bit digest (16 hex digits) of a motion.
std::string motion_digest(const std::vector<FrameMotion>& motion);
}  // namespace detail

// The first repeat runs under the scene's oracles and gives the counts; the others run without
// oracles and time the engine alone (their counts and motion must equal the first's, else the
// measurement is not repeatable).
// `scratch` is the run folder of this configuration (created, and removed again unless `keep`).
Measurement run_configuration(const SweepConfig& c, const Scene& scene, int repeats,
                              const std::filesystem::path& scratch, bool keep);

}  // namespace fixdec::app::report
