// Engine step cost per particle per frame: gravity + strain limiting on an n x n cloth hanging
// from its two top corners, single thread (issue: linear cost gives ~4x for 4x the particles).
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
    g.type = "gravity";
    s.effects.push_back(g);
    if (springs) {
        fixdec::EffectSpec sp;
        sp.type = "springs";
        sp.iterations = 4;
        s.effects.push_back(sp);
    }
    fixdec::EffectSpec sl;
    sl.type = "strain_limit";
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
    state.counters["ns_per_particle"] =
        benchmark::Counter(particles * double(state.iterations()) * 1e-9,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const bool registered = [] {
    for (bool springs : {false, true})
        for (int n : {64, 128})
            benchmark::RegisterBenchmark(
                (std::string("BM_engine_step/gravity+") + (springs ? "springs+" : "") + "strain_limit/" +
                 std::to_string(n))
                    .c_str(),
                [n, springs](benchmark::State& s) { engine_step(s, n, springs); })
                ->Unit(benchmark::kMillisecond);
    return true;
}();

} // namespace
