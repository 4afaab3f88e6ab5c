// Times whole engine frames from one starting state: `reset(e)` brings the engine to that state
// before each timed frame (a restore, perhaps followed by simulated lead-in frames; not timed).
// Counters: frame_ms and <stage>_ms for every effect (the engine's own stage timers, mean per
// frame), detection_ms (all the broad-phase calls of the frame) and response_ms when the scene
// has self-collision, particles and contacts.
// Shared by BM_frame over the crumpled configuration and over late frames of cases.
#pragma once

#include "core/engine/engine.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace fixdec::bench {

template <class Reset>
void time_frames(benchmark::State& state, Engine& e, Reset reset)
{
    double frame_ms = 0.0, detection_ms = 0.0, response_ms = 0.0;
    std::map<std::string, double> stage_ms;
    for (auto _ : state) {
        state.PauseTiming();
        reset(e);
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
    state.counters["particles"] = static_cast<double>(e.cloth().size());
    if (const SelfCollision* sc = e.self_collision())
        state.counters["contacts"] = static_cast<double>(sc->frame_contacts().size());
}

}  // namespace fixdec::bench
