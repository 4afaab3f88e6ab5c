// The two exact oracles that judge every frame, on one thread and on two (OracleOptions::threads,
// the run's --threads), on the inputs of issue 17: the positions of crumpled_ball(n, 1)
// ("crumpled") and accordion_fold(n) ("accordion") with two triangles per grid quad.
//   BM_judge/<cgal|contacts>/<config>/<n>      one thread
//   BM_judge_mt/<cgal|contacts>/<config>/<n>   two threads
// The contacts oracle compares a detection (the ground truth itself, as a correct broad phase
// returns it), as in a judged run. Each benchmark checks once before timing (buffers grow to
// their working size). Counters: triangles, penetrations, contacts, missed (0: the detection is
// the truth).
#include "bench/crumpled_frame.hpp"
#include "bench/synthetic_inputs.hpp"
#include "oracle/contact_ground_truth.hpp"
#include "oracle/oracle.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace fixdec;

struct JudgedFrame {
    const SyntheticConfiguration* config = nullptr;
    std::vector<Triangle> triangles;
    std::vector<ParticlePair> detection;  // the ground-truth contacts
};

const JudgedFrame& judged_frame(const std::string& name, int n)
{
    static std::map<std::pair<std::string, int>, JudgedFrame> cache;
    auto it = cache.find({name, n});
    if (it != cache.end()) return it->second;
    JudgedFrame f;
    f.config = &bench::synthetic_configuration(name, n);
    f.triangles = bench::grid_triangles(f.config->grid);
    oracle::FrameInput in;
    in.x = &f.config->x;
    in.grid = f.config->grid;
    in.thickness = f.config->thickness;
    in.neighbour_rings = f.config->neighbour_rings;
    f.detection = oracle::ground_truth_contacts(in);
    return cache.emplace(std::pair{name, n}, std::move(f)).first->second;
}

void run(benchmark::State& state, const std::string& oracle_name, int threads, const std::string& config, int n)
{
    const JudgedFrame& f = judged_frame(config, n);
    auto oracle = oracle::make_oracle(oracle_name, oracle::OracleOptions{threads});
    oracle::FrameInput in;
    in.x = &f.config->x;
    in.triangles = &f.triangles;
    in.thickness = f.config->thickness;
    in.grid = f.config->grid;
    in.neighbour_rings = f.config->neighbour_rings;
    in.engine_contacts = &f.detection;
    oracle::FrameVerdict v;
    oracle->check(in, v);  // warm-up
    for (auto _ : state) {
        v.clear();
        oracle->check(in, v);
        benchmark::DoNotOptimize(v);
    }
    state.counters["triangles"] = static_cast<double>(f.triangles.size());
    state.counters["penetrations"] = static_cast<double>(v.penetrations);
    state.counters["contacts"] = static_cast<double>(v.contacts);
    state.counters["missed"] = static_cast<double>(v.missed_contacts);
}

const bool registered = [] {
    for (const std::string& oracle_name : {std::string("cgal"), std::string("contacts")})
        for (const std::string& config : {std::string("crumpled"), std::string("accordion")})
            for (int n : {64, 128})
                for (const auto& [family, threads] : {std::pair{"BM_judge", 1}, std::pair{"BM_judge_mt", 2}}) {
                    const std::string name =
                        std::string(family) + "/" + oracle_name + "/" + config + "/" + std::to_string(n);
                    benchmark::RegisterBenchmark(name.c_str(), [oracle_name, threads = threads, config,
                                                                n](benchmark::State& s) {
                        run(s, oracle_name, threads, config, n);
                    })->Unit(benchmark::kMillisecond);
                }
    return true;
}();

}  // namespace
