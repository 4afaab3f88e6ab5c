// An engine whose cloth starts in the crumpled, compressed configuration of
// core/cloth/synthetic_configurations.hpp (n x n particles, spacing h, thickness 0.5 h, SL_max of
// the synthetic bound): the dense-contact frame the broad-phase and oracle benchmarks measure,
// simulated with the effects of the crumple cases (gravity, XPBD springs, Provot strain limiting
// around IM self-collision, as in cases/crumple-twist.toml). Shared by the frame and oracle
// benchmarks so both time the same frame.
#pragma once

#include "bench/crumpled_frame.hpp"
#include "bench/frame_timing.hpp"
#include "core/engine/engine.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

namespace fixdec::bench {

inline const SyntheticConfiguration& crumpled_configuration(int n) { return crumpled_frame(n).config; }

// k: FixDeC's tile half-width (0: the default, 2).
inline Scene crumpled_scene(int n, BroadphaseBackend broadphase, Response response, int k = 0)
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
    auto effect = [&](EffectType type, int iterations) -> EffectSpec& {
        EffectSpec e;
        e.type = type;
        e.iterations = iterations;
        s.effects.push_back(e);
        return s.effects.back();
    };
    effect(EffectType::gravity, 0);
    effect(EffectType::springs, 4);
    effect(EffectType::strain_limit, 1000);
    EffectSpec& sc = effect(EffectType::self_collision, 4);
    sc.broadphase.backend = broadphase;
    if (k > 0) {
        sc.broadphase.k = k;
        sc.broadphase.dense_k = 0;  // this k in every call
    }
    sc.response = response;
    effect(EffectType::strain_limit, 1000);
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

// Times one frame from the crumpled state per iteration (bench/frame_timing.hpp for the counters).
inline void time_crumpled_frames(benchmark::State& state, int n, BroadphaseBackend broadphase, Response response,
                                 int k = 0)
{
    Engine e(crumpled_scene(n, broadphase, response, k));
    reset_to_crumpled(e, n);
    e.step_frame();  // warm-up: buffers reach their working size
    time_frames(state, e, [n](Engine& engine) { reset_to_crumpled(engine, n); });
}

}  // namespace fixdec::bench
