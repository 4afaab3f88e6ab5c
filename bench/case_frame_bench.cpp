// A whole simulated frame of a case, scaled to n x n, late in its run: BM_frame/<backend>/im/
// <case>-f<frame>/<n>, single thread. The crumpled-ball frame of frame_bench.cpp is the hardest
// frame we know (a compressed ball springing open, ~21k contacts at 128 x 128, particles moving
// ~3 r a substep); this one is a frame of an ordinary crumpling run: crumple-squeeze
// (cases/crumple-squeeze.toml, the sheet pushed into stacked folds) at frame 160, after the
// squeeze has closed, and drop-on-sphere at frame 100 (the sheet draped over the sphere).
//
// The state at that frame is simulated once with fixdec (every backend gives the same trajectory
// to the bit, tests/core/engine/engine_test.cpp RestoreCase), then every backend's engine is
// restored to it before each timed frame, so brute force is timed on the same frame without
// simulating the frames before it. The state restored is the one a frame earlier, and that
// frame is simulated (untimed) before the timed one, so the timed frame starts as it does in a
// run: fixdec's near list and every buffer come from the frame before, not from a cold start.
// Each backend's contacts of the timed frame are compared with fixdec's: a difference fails the
// benchmark. Counters: bench/frame_timing.hpp.
#include "bench/frame_timing.hpp"
#include "core/engine/engine.hpp"
#include "core/scene/scene.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

using fixdec::Engine;
using fixdec::EngineState;
using fixdec::Scene;

std::filesystem::path case_file(const std::string& name)
{
    return std::filesystem::path(FIXDEC_SOURCE_DIR) / "cases" / (name + ".toml");
}

Scene scaled_case(const std::string& name, int n, fixdec::BroadphaseBackend backend)
{
    Scene s = fixdec::load_scene(case_file(name).string());
    s.oracles.clear();
    s.cloth.nx = s.cloth.ny = n;
    // Neither case sets a thickness: the parser's default, 0.5 x the grid spacing, for the scaled grid.
    s.cloth.thickness = 0.5 * std::min(s.cloth.width / (n - 1), s.cloth.height / (n - 1));
    for (fixdec::EffectSpec& e : s.effects)
        if (e.type == fixdec::EffectType::self_collision) {
            e.broadphase.backend = backend;
            e.broadphase.threads = 1;
        }
    return s;
}

struct CaseFrame {
    EngineState lead_in;                         // one frame before the timed frame
    std::vector<fixdec::ParticlePair> contacts;  // fixdec's contacts at the timed frame's end
};

const CaseFrame& case_frame(const std::string& name, int n, int frame)
{
    static std::map<std::string, CaseFrame> cache;
    const std::string key = name + "/" + std::to_string(n) + "/" + std::to_string(frame);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    Engine e(scaled_case(name, n, fixdec::BroadphaseBackend::fixdec));
    for (int f = 2; f < frame; ++f) e.step_frame();
    CaseFrame c{e.state(), {}};
    e.step_frame();
    e.step_frame();
    c.contacts = e.self_collision()->frame_contacts();
    return cache.emplace(key, std::move(c)).first->second;
}

void time_case_frame(benchmark::State& state, const std::string& name, int n, int frame,
                     fixdec::BroadphaseBackend backend)
{
    if (!std::filesystem::exists(case_file(name))) {
        state.SkipWithError(("case file missing: " + case_file(name).string()).c_str());
        return;
    }
    const CaseFrame& c = case_frame(name, n, frame);
    if (c.contacts.empty()) {
        state.SkipWithError((name + ": no contacts at the timed frame").c_str());
        return;
    }
    Engine e(scaled_case(name, n, backend));
    const auto lead_in = [&c](Engine& engine) {
        engine.restore(c.lead_in);
        engine.step_frame();
    };
    lead_in(e);
    e.step_frame();  // warm-up: buffers reach their working size
    if (e.self_collision()->frame_contacts() != c.contacts) {
        state.SkipWithError(
            (std::string(name_of(backend)) + ": contacts differ from fixdec's on the same frame").c_str());
        return;
    }
    fixdec::bench::time_frames(state, e, lead_in);
}

const bool registered = [] {
    struct Case {
        const char* name;
        int frame;
    };
    for (const Case c : {Case{"crumple-squeeze", 160}, Case{"drop-on-sphere", 100}})
        for (const auto backend :
             {fixdec::BroadphaseBackend::fixdec, fixdec::BroadphaseBackend::grid, fixdec::BroadphaseBackend::brute}) {
            const int n = 128;
            const std::string bench_name = "BM_frame/" + std::string(name_of(backend)) + "/im/" + c.name + "-f" +
                                           std::to_string(c.frame) + "/" + std::to_string(n);
            benchmark::RegisterBenchmark(bench_name.c_str(), [c, n, backend](benchmark::State& s) {
                time_case_frame(s, c.name, n, c.frame, backend);
            })->Unit(benchmark::kMillisecond);
        }
    return true;
}();

}  // namespace
