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
    std::vector<std::pair<std::string, double>> oracle_ms;  // per oracle, in the scene's order
    double wall_ms = 0.0;                                   // the whole run, oracles and output included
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
};

}  // namespace fixdec::app::report
