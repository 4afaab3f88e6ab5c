// The tuned reference grid of issue 17 (tuned_grid.hpp) on the inputs of BM_broadphase:
//   BM_tuned_grid/<config>/<n>   config in {crumpled, accordion}, n in {32, 64, 128, 256}
// with the counters of BM_broadphase (contacts, particles). Before timing, each input's result is
// compared pair for pair with an all-pairs loop over the same exact narrow test (its own loop,
// so the check depends on no backend); a difference fails the benchmark (SkipWithError names the
// first differing pair; the console shows ERROR OCCURRED and no time). Compare it with BM_broadphase/grid/<config>/<n>
// in one process, interleaved: --benchmark_enable_random_interleaving=true.
#include "synthetic_inputs.hpp"
#include "tuned_grid.hpp"

#include "core/cloth/synthetic_configurations.hpp"
#include "core/geometry/exact_distance.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace {

using namespace fixdec;

// Every non-neighbour pair tested, in (i, j) order: brute force's pair vector.
std::vector<ParticlePair> all_pairs(const SyntheticConfiguration& c)
{
    std::vector<ParticlePair> pairs;
    const auto n = static_cast<std::uint32_t>(c.x.cols());
    std::vector<int> col(n), row(n);
    for (std::uint32_t p = 0; p < n; ++p) {
        col[p] = c.grid.col(p);
        row[p] = c.grid.row(p);
    }
    const int rings = c.neighbour_rings;
    for (std::uint32_t i = 0; i < n; ++i) {
        const Vec3 xi = c.x.col(i);
        for (std::uint32_t j = i + 1; j < n; ++j) {
            if (std::abs(col[i] - col[j]) <= rings && std::abs(row[i] - row[j]) <= rings) continue;
            if (closer_than(xi, c.x.col(j), c.thickness)) pairs.push_back({i, j});
        }
    }
    return pairs;
}

// Empty when the reference agrees with brute force on this input, else the first difference.
const std::string& check_against_brute_force(const std::string& name, int n)
{
    static std::map<std::pair<std::string, int>, std::string> verdicts;
    const auto key = std::make_pair(name, n);
    if (auto it = verdicts.find(key); it != verdicts.end()) return it->second;
    const SyntheticConfiguration& c = bench::synthetic_configuration(name, n);
    const std::vector<ParticlePair> want = all_pairs(c);
    std::vector<ParticlePair> got;
    bench::TunedGrid grid;
    grid.find(c.x, c.grid, c.neighbour_rings, c.thickness, got);
    std::string verdict;
    if (got != want) {
        const auto [g, w] = std::mismatch(got.begin(), got.end(), want.begin(), want.end());
        verdict = "tuned grid differs from brute force on " + name + "/" + std::to_string(n) + ": " +
                  std::to_string(got.size()) + " pairs, brute force " + std::to_string(want.size());
        if (g != got.end())
            verdict += "; first extra or misplaced (" + std::to_string(g->i) + ", " + std::to_string(g->j) + ")";
        if (w != want.end()) verdict += "; first missed (" + std::to_string(w->i) + ", " + std::to_string(w->j) + ")";
    }
    return verdicts.emplace(key, verdict).first->second;
}

void run(benchmark::State& state, const std::string& config_name, int n)
{
    if (const std::string& verdict = check_against_brute_force(config_name, n); !verdict.empty()) {
        std::cerr << verdict << "\n";
        state.SkipWithError(verdict.c_str());
        return;
    }
    const SyntheticConfiguration& c = bench::synthetic_configuration(config_name, n);
    bench::TunedGrid grid;
    std::vector<ParticlePair> contacts;
    grid.find(c.x, c.grid, c.neighbour_rings, c.thickness, contacts);  // warm-up: buffers grow
    for (auto _ : state) {
        grid.find(c.x, c.grid, c.neighbour_rings, c.thickness, contacts);
        benchmark::DoNotOptimize(contacts.data());
        benchmark::ClobberMemory();
    }
    state.counters["contacts"] = static_cast<double>(contacts.size());
    state.counters["particles"] = static_cast<double>(c.x.cols());
}

const bool registered = [] {
    for (const std::string& config_name : {std::string("crumpled"), std::string("accordion")})
        for (int n : {32, 64, 128, 256}) {
            const std::string name = "BM_tuned_grid/" + config_name + "/" + std::to_string(n);
            benchmark::RegisterBenchmark(name.c_str(), [config_name, n](benchmark::State& s) {
                run(s, config_name, n);
            })->Unit(benchmark::kMillisecond);
        }
    return true;
}();

}  // namespace
