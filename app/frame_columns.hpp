// frames.csv from one list of columns: each column is a name and how to get its cell from one
// frame, so the header and every row come from the same list and cannot drift. A cell whose
// metric was not measured is empty (app/report/frames_csv.hpp reads it as "not measured").
#pragma once

#include "app/run_metrics.hpp"
#include "core/engine/engine.hpp"
#include "oracle/oracle.hpp"

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace fixdec::app {

// Everything a row reads, for the frame just stepped.
struct FrameRow {
    const FrameStats* frame = nullptr;
    const std::vector<EffectTiming>* timings = nullptr;
    const SelfCollisionStats* self_collision = nullptr;  // nullptr: no self_collision effect
    const oracle::FrameVerdict* verdict = nullptr;
    bool judged = false;                             // the oracles ran on this frame
    const std::vector<double>* oracle_ms = nullptr;  // per enabled oracle, this frame
};

struct Cell {
    enum class Format : std::uint8_t { empty, integer, fixed6, general9 };
    Format format = Format::empty;
    double real = 0.0;
    std::uint64_t integer = 0;

    static Cell none() { return {}; }
    static Cell count(std::uint64_t v) { return {Format::integer, 0.0, v}; }
    static Cell ms(double v) { return {Format::fixed6, v, 0}; }
    static Cell real9(double v) { return {Format::general9, v, 0}; }
};

struct FrameColumn {
    std::string name;
    std::function<Cell(const FrameRow&)> cell;
};

// The columns of a run: frame, time, step_ms, integrate_ms, <effect>_ms, max_strain,
// com_x, com_y, com_z (the cloth's centre of mass at the end of the frame, mass-weighted), kinetic_energy, <effect>_passes,
// <effect>_capped (calls that stopped at the pass cap), strain_ccd_rounds and strain_limit_unmet (the ccd rung's
// strain rounds, Engine::limit_strain_after_ccd), the self-collision counters (with a self_collision effect),
// the ccd response's counters (ccd_colliding_pairs, impulse_iterations, impact_zones,
// impact_zones_frozen, impact_zone_max_particles; with response = "ccd"), every oracle count (empty when not measured) and oracle_<name>_ms per enabled oracle.
// `detections_measured`: detections_judged is measured (an oracle compares detections).
std::vector<FrameColumn> frame_columns(const Engine& engine, const std::vector<std::string>& oracle_names,
                                       const MeasuredSet& measured, bool detections_measured);

void write_header(std::FILE* out, const std::vector<FrameColumn>& columns);
// Formats into a fixed buffer: allocates nothing.
void write_row(std::FILE* out, const std::vector<FrameColumn>& columns, const FrameRow& row);

}  // namespace fixdec::app
