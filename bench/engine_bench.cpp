// Engine step cost per particle per frame: gravity + strain limiting on an n x n cloth hanging
// from its two top corners, single thread (issue: linear cost gives ~4x for 4x the particles).
#include "bench/crumpled_engine.hpp"
#include "core/effects/springs.hpp"
#include "core/effects/strain_limit.hpp"
#include "core/engine/engine.hpp"

#include <benchmark/benchmark.h>

#include <string>

namespace {

fixdec::Scene hanging(int n, bool springs)
{
    fixdec::Scene s;
    s.name = "bench-hanging";
    s.cloth.nx = s.cloth.ny = n;
    s.cloth.thickness = 0.5 / (n - 1);
    s.time.substeps = 4;
    for (int i : {0, n - 1}) {
        fixdec::PinSpec p;
        p.i = i;
        p.j = 0;
        s.pins.push_back(p);
    }
    fixdec::EffectSpec g;
    g.type = fixdec::EffectType::gravity;
    s.effects.push_back(g);
    if (springs) {
        fixdec::EffectSpec sp;
        sp.type = fixdec::EffectType::springs;
        sp.iterations = 4;
        s.effects.push_back(sp);
    }
    fixdec::EffectSpec sl;
    sl.type = fixdec::EffectType::strain_limit;
    sl.iterations = 1000;
    s.effects.push_back(sl);
    return s;
}

void engine_step(benchmark::State& state, int n, bool springs)
{
    fixdec::Engine e(hanging(n, springs));
    for (int f = 0; f < 30; ++f) e.step_frame();  // past the first transient
    for (auto _ : state) e.step_frame();
    const double particles = double(n) * n;
    state.counters["particles"] = particles;
    state.counters["ns_per_particle"] = benchmark::Counter(particles * double(state.iterations()) * 1e-9,
                                                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const bool registered = [] {
    for (bool springs : {false, true})
        for (int n : {64, 128})
            benchmark::RegisterBenchmark((std::string("BM_engine_step/gravity+") + (springs ? "springs+" : "") +
                                          "strain_limit/" + std::to_string(n))
                                             .c_str(),
                                         [n, springs](benchmark::State& s) { engine_step(s, n, springs); })
                ->Unit(benchmark::kMillisecond);
    return true;
}();

}  // namespace

// One effect's positions() on the crumpled frame of bench/crumpled_engine.hpp at n x n, alone:
// BM_effect/springs/<n> (XPBD stretch springs, 4 iterations, one call per iteration; the
// positions keep relaxing across iterations, the cost of a sweep does not depend on them) and
// BM_effect/strain_limit/<n> (from the crumpled state each time, the reset not timed).

namespace {

void effect_springs(benchmark::State& state, int n)
{
    using namespace fixdec;
    Engine e(bench::crumpled_scene(n, fixdec::BroadphaseBackend::fixdec, fixdec::Response::im));
    bench::reset_to_crumpled(e, n);
    Cloth& c = e.cloth_mutable();
    XpbdSprings springs("springs", c.stretch, std::vector<double>(c.stretch.size(), 1e4), 4);
    Positions accel = Positions::Zero(3, c.size());
    StepContext ctx{c, accel, 0.0, 1.0 / 240.0, 0, 0};
    for (auto _ : state) {
        springs.positions(ctx);
        benchmark::ClobberMemory();
    }
    state.counters["projections"] = 4.0 * static_cast<double>(c.stretch.size());
}

void effect_strain_limit(benchmark::State& state, int n)
{
    using namespace fixdec;
    Engine e(bench::crumpled_scene(n, fixdec::BroadphaseBackend::fixdec, fixdec::Response::im));
    Cloth& c = e.cloth_mutable();
    EffectSpec spec;
    spec.type = EffectType::strain_limit;
    spec.iterations = 1000;
    StrainLimit limit(spec, c);
    Positions accel = Positions::Zero(3, c.size());
    StepContext ctx{c, accel, 0.0, 1.0 / 240.0, 0, 0};
    // The crumpled state stretched by 3% about its centroid, which leaves springs over the limit
    // for the passes to correct (the `passes` counter: 4 at 64 and at 128 in our runs).
    const Positions stretched =
        ((bench::crumpled_configuration(n).x.colwise() - bench::crumpled_configuration(n).x.rowwise().mean()) * 1.03)
            .colwise() +
        bench::crumpled_configuration(n).x.rowwise().mean();
    for (auto _ : state) {
        state.PauseTiming();
        c.x = stretched;
        state.ResumeTiming();
        limit.positions(ctx);
        benchmark::ClobberMemory();
    }
    state.counters["passes"] = limit.last_passes();
}

const bool registered_effects = [] {
    for (int n : {64, 128}) {
        benchmark::RegisterBenchmark(("BM_effect/springs/" + std::to_string(n)).c_str(), [n](benchmark::State& s) {
            effect_springs(s, n);
        })->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("BM_effect/strain_limit/" + std::to_string(n)).c_str(), [n](benchmark::State& s) {
            effect_strain_limit(s, n);
        })->Unit(benchmark::kMillisecond);
    }
    return true;
}();

}  // namespace
