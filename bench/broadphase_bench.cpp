// Particle broad phases on the two measured configurations (design/measurements.md):
//   BM_broadphase/<backend>/<config>/<n>     single thread, n x n particles
//   BM_broadphase_mt/fixdec/<config>/<n>     fixdec with threads = 2
//   BM_broadphase/fixdec-k<k>/<config>/<n>   fixdec with another tile size, for tuning
// config in {crumpled, accordion}, n in {32, 64, 128, 256}; the quadratic backends (brute force
// and DBSCAN, whose groups percolate on the crumpled ball) stop at 128. Counters: candidates (pair
// tests), contacts, particles, and bound_violations for the FixDeC variants. The positions do not
// move between calls, so fixdec's near-list reuse (BroadphaseConfig::skin) is off: each call is
// a whole tile pass. BM_frame (frame_bench.cpp) times the broad phase inside a simulated frame
// (its crumpling frame moves faster than the skin allows, so there too every call is a tile pass).
#include "core/broadphase/broadphase.hpp"
#include "synthetic_inputs.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <utility>

namespace {

using namespace fixdec;

void run(benchmark::State& state, BroadphaseConfig config, const std::string& config_name, int n)
{
    const SyntheticConfiguration& c = bench::synthetic_configuration(config_name, n);
    BroadphaseInput in;
    in.x = &c.x;
    in.grid = c.grid;
    in.thickness = c.thickness;
    in.neighbour_rings = c.neighbour_rings;
    in.max_spring_length = c.max_spring_length;
    auto backend = make_broadphase(config);
    std::vector<ParticlePair> contacts;
    BroadphaseStats stats;
    backend->find_contacts(in, contacts, stats);  // warm-up: buffers reach their working size
    for (auto _ : state) {
        backend->find_contacts(in, contacts, stats);
        benchmark::DoNotOptimize(contacts.data());
        benchmark::ClobberMemory();
    }
    state.counters["candidates"] = static_cast<double>(stats.candidates);
    state.counters["contacts"] = static_cast<double>(contacts.size());
    state.counters["particles"] = static_cast<double>(c.x.cols());
    if (is_fixdec_family(config.backend))
        state.counters["bound_violations"] = static_cast<double>(stats.bound_violations);
}

void register_one(const std::string& family, const std::string& label, const BroadphaseConfig& config,
                  const std::string& config_name, int n)
{
    const std::string name = family + "/" + label + "/" + config_name + "/" + std::to_string(n);
    benchmark::RegisterBenchmark(name.c_str(), [config, config_name, n](benchmark::State& s) {
        run(s, config, config_name, n);
    })->Unit(benchmark::kMillisecond);
}

const bool registered = [] {
    for (const std::string& config_name : {std::string("crumpled"), std::string("accordion")})
        for (int n : {32, 64, 128, 256}) {
            for (const BroadphaseBackend backend : enum_values<BroadphaseBackend>()) {
                if ((backend == BroadphaseBackend::brute || backend == BroadphaseBackend::dbscan) && n > 128) continue;
                BroadphaseConfig config;
                config.backend = backend;
                config.skin = 0.0;  // every call a full pass (the positions never move here)
                register_one("BM_broadphase", std::string(name_of(backend)), config, config_name, n);
            }
            for (int k : {1, 3}) {
                BroadphaseConfig config;
                config.backend = BroadphaseBackend::fixdec;
                config.k = k;
                config.dense_k = 0;  // this k in every call
                config.skin = 0.0;
                register_one("BM_broadphase", "fixdec-k" + std::to_string(k), config, config_name, n);
            }
            BroadphaseConfig mt;
            mt.backend = BroadphaseBackend::fixdec;
            mt.threads = 2;
            mt.skin = 0.0;
            register_one("BM_broadphase_mt", "fixdec", mt, config_name, n);
        }
    return true;
}();

}  // namespace
