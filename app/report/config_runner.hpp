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
// One repeat's stage times from its frames.csv (`oracles`: the run's oracles, in order).
RepeatTiming timing_of(const FramesTable& t, const std::vector<std::string>& oracles, double wall_ms);
}  // namespace detail

// `scratch` is the run folder of this configuration (created, and removed again unless `keep`).
Measurement run_configuration(const SweepConfig& c, const Scene& scene, int repeats,
                              const std::filesystem::path& scratch, bool keep);

}  // namespace fixdec::app::report
