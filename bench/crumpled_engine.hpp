// An engine whose cloth starts in the crumpled, compressed configuration of
// core/cloth/synthetic_configurations.hpp (n x n particles, spacing h, thickness 0.5 h, SL_max of
// the synthetic bound): the dense-contact frame the broad-phase and oracle benchmarks measure,
// simulated with the effects of the crumple cases (gravity, XPBD springs, Provot strain limiting
// around IM self-collision, as in cases/crumple-twist.toml). Shared by the frame and oracle
// benchmarks so both time the same frame.
#pragma once

#include "bench/crumpled_frame.hpp"
#include "core/engine/engine.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

namespace fixdec::bench {

inline const SyntheticConfiguration& crumpled_configuration(int n) { return crumpled_frame(n).config; }

// k: FixDeC's tile half-width (0: the default, 2).
inline Scene crumpled_scene(int n, const std::string& broadphase, const std::string& response, int k = 0)
{
    const SyntheticConfiguration& c = crumpled_configuration(n);
    Scene s;
    s.name = "bench-crumpled";
    s.cloth.nx = s.cloth.ny = n;
    s.cloth.width = s.cloth.height = c.h * (n - 1);
    s.cloth.thickness = c.thickness;
    s.cloth.strain_limit = kSyntheticStrainSlack;
    s.cloth.neighbour_rings = c.neighbour_rings;
    s.time.substeps = 4;
    auto effect = [&](const std::string& type, int iterations) -> EffectSpec& {
        EffectSpec e;
        e.type = type;
        e.iterations = iterations;
        s.effects.push_back(e);
        return s.effects.back();
    };
    effect("gravity", 0);
    effect("springs", 4);
    effect("strain_limit", 1000);
    EffectSpec& sc = effect("self_collision", 4);
    sc.broadphase.backend = broadphase;
    if (k > 0) sc.broadphase.k = k;
    sc.response = response;
    effect("strain_limit", 1000);
    return s;
}

// Puts the cloth back in the crumpled configuration at rest.
inline void reset_to_crumpled(Engine& e, int n)
{
    Cloth& cloth = e.cloth_mutable();
    cloth.x = crumpled_configuration(n).x;
    cloth.x_start = cloth.x;
    cloth.v.setZero();
}

// Times one frame from the crumpled state per iteration (the reset is not timed). Counters:
// frame_ms and <stage>_ms for every effect (the engine's own stage timers, mean per frame;
// self_collision_ms is the self-collision time, split into detection_ms, all the broad-phase
// calls of the frame, and response_ms), contacts.
inline void time_crumpled_frames(benchmark::State& state, int n, const std::string& broadphase,
                                 const std::string& response, int k = 0)
{
    Engine e(crumpled_scene(n, broadphase, response, k));
    reset_to_crumpled(e, n);
    e.step_frame();  // warm-up: buffers reach their working size
    double frame_ms = 0.0, detection_ms = 0.0, response_ms = 0.0;
    std::map<std::string, double> stage_ms;
    for (auto _ : state) {
        state.PauseTiming();
        reset_to_crumpled(e, n);
        state.ResumeTiming();
        e.step_frame();
        frame_ms += e.last_frame().step_ms;
        for (const auto& t : e.timings()) stage_ms[t.name] += t.frame_ms;
        if (const SelfCollision* sc = e.self_collision()) {
            detection_ms += sc->stats().broadphase_ms + sc->stats().detect_ms;
            response_ms += sc->stats().response_ms;
        }
    }
    const double iterations = static_cast<double>(state.iterations());
    state.counters["frame_ms"] = frame_ms / iterations;
    if (e.self_collision()) {
        state.counters["detection_ms"] = detection_ms / iterations;
        state.counters["response_ms"] = response_ms / iterations;
    }
    for (const auto& [name, ms] : stage_ms) state.counters[name + "_ms"] = ms / iterations;
    state.counters["particles"] = static_cast<double>(n) * n;
    if (const SelfCollision* sc = e.self_collision())
        state.counters["contacts"] = static_cast<double>(sc->frame_contacts().size());
}

} // namespace fixdec::bench
