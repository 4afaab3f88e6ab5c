// What one sweep configuration measured: the time of every repeat broken into stages, and the
// run's counts (app/run_metrics.hpp) (the same in every repeat: the simulation is deterministic, and the runner
// checks it).
#pragma once

#include "app/report/statistics.hpp"
#include "app/report/sweep_definition.hpp"
#include "app/run_metrics.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fixdec::app::report {

// Means per frame of one run (ms).
struct RepeatTiming {
    double frame_ms = 0.0;       // engine step: every effect, integration, end-of-frame detection
    double collision_ms = 0.0;   // the self_collision effect: broad phase + response + detection
    double broadphase_ms = 0.0;  // broad phase inside the substeps + the end-of-frame detection
    double response_ms = 0.0;    // PCM or IM
    double effects_ms = 0.0;     // the rest of the step: integration and every other effect
    // integrate, then each effect in the scene's order (<effect>), then the self_collision
    // effect's own stages (self_collision.broadphase, .response, .detect).
    std::vector<std::pair<std::string, double>> stage_ms;
    std::vector<std::pair<std::string, double>> oracle_ms;  // per oracle, in the scene's order
    double wall_ms = 0.0;                                   // the whole run, oracles and output included
};

// The cloth at the end of one frame: where its centre of mass is and how fast it moves.
struct FrameMotion {
    double com[3] = {0.0, 0.0, 0.0};
    double kinetic_energy = 0.0;
    friend bool operator==(const FrameMotion&, const FrameMotion&) = default;
};

// A strain-limiting stage that ran into its pass cap (`iterations`): in how many frames, from which.
struct PassCapHits {
    std::string stage;  // the effect's column name, e.g. strain_limit_2
    int cap = 0;
    int frames = 0;
    int first_frame = 0;
    friend bool operator==(const PassCapHits&, const PassCapHits&) = default;
};

struct Measurement {
    SweepConfig config;
    int particles = 0;
    int frames_run = 0;  // < config.frames only when the state went non-finite
    double thickness = 0.0;
    double max_strain = 0.0;
    double strain_limit = 0.0;
    double pair_reduction = 0.0;
    RunCounts counts;        // the oracles' metrics (some may be unmeasured) and the engine's counts
    bool repeatable = true;  // every repeat gave exactly the same counts
    std::vector<RepeatTiming> repeats;
    double cloth_extent = 0.0;  // the cloth's larger side (m): what a centre-of-mass distance is relative to
    // The engine's per-frame counters of the judged run, as means per frame (impulse_iterations,
    // impact_zones, impact_zones_frozen, ccd_colliding_pairs, proximity_pairs_repelled, as far as
    // the rung has them), and the largest impact zone of any frame (particles).
    std::vector<std::pair<std::string, double>> counters;
    std::uint64_t impact_zone_max_particles = 0;
    // The first frame with an engine contact, a penetration, a crossing; 0: none; -1: not measured.
    int first_contact_frame = 0;
    int first_penetration_frame = -1;
    int first_crossing_frame = -1;
    std::vector<PassCapHits> pass_caps;  // only the stages that hit their cap
    std::vector<FrameMotion> motion;     // per frame, when config.motion
    // A digest of the per-frame centre of mass and kinetic energy: equal digests, equal motion
    // (every repeat and every backend of one trajectory must agree).
    std::string trajectory;

    template <class F>
    Spread spread(F&& field) const
    {
        std::vector<double> v;
        for (const auto& r : repeats) v.push_back(field(r));
        return spread_of(v);
    }
    Spread frame() const
    {
        return spread([](const RepeatTiming& r) { return r.frame_ms; });
    }
    Spread collision() const
    {
        return spread([](const RepeatTiming& r) { return r.collision_ms; });
    }
    Spread broadphase() const
    {
        return spread([](const RepeatTiming& r) { return r.broadphase_ms; });
    }
    Spread response() const
    {
        return spread([](const RepeatTiming& r) { return r.response_ms; });
    }
    Spread effects() const
    {
        return spread([](const RepeatTiming& r) { return r.effects_ms; });
    }
    std::vector<std::string> oracle_names() const;  // in the scene's order
    Spread oracle(const std::string& name) const;   // 0 in a repeat without that oracle
    // A count per frame of the run; nullopt when the count was not measured.
    std::optional<double> per_frame(std::optional<std::uint64_t> count) const;
    std::optional<double> penetrations_per_frame() const { return per_frame(counts[oracle::Metric::penetrations]); }
    std::optional<double> missed_per_frame() const { return per_frame(counts[oracle::Metric::missed_contacts]); }
    // The accuracy axis of the frontier: what the oracles found wrong, per frame; nullopt unless
    // both penetrations and missed contacts were measured.
    std::optional<double> errors_per_frame() const;
    std::optional<double> crossings_per_frame() const { return per_frame(counts[oracle::Metric::crossings]); }
    // A counter's mean per frame (0 when the rung does not have it).
    double counter(const std::string& name) const;
    // Median of the repeats of one stage (0 when the run has no such stage).
    Spread stage(const std::string& name) const;
};

}  // namespace fixdec::app::report
