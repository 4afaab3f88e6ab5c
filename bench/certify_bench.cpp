// BM_certify/crumpled/<n>: the triangle check `fixdec certify` runs per frame (oracle/certify.cpp
// frame_entry: find_intersecting_triangles, which gives the intersecting pairs, their adjacency
// counts and the zero-area triangles) on the crumpled, compressed sheet of
// core/cloth/synthetic_configurations.hpp, crumpled_ball(n, 1), two triangles per quad.
// BM_certify_baseline/epeck_box_self_intersection_d/crumpled/<n>: the obvious exact pipeline on
// the same frame (oracle/reference_self_intersections.hpp: Epeck triangles, CGAL's
// box_self_intersection_d with default settings, the same adjacency rule), timed from the
// positions to the sorted pairs. Both report `pairs`, which must agree.
// BM_certify_proximity/crumpled/<n>: the proximity step certify also runs on every frame
// (find_proximity_pairs at the given thickness, here the configuration's), timed on its own; it is
// not part of the comparison above.
#include "bench/crumpled_frame.hpp"
#include "oracle/proximity.hpp"
#include "oracle/reference_self_intersections.hpp"
#include "oracle/triangle_intersections.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace {

using namespace fixdec;

using Frame = bench::CrumpledFrame;
const Frame& crumpled(int n) { return bench::crumpled_frame(n); }

void bm_certify(benchmark::State& state, int n)
{
    const Frame& f = crumpled(n);
    oracle::TriTriResult r;
    for (auto _ : state) {
        r = oracle::find_intersecting_triangles(f.config.x, f.triangles);
        benchmark::DoNotOptimize(r);
    }
    state.counters["triangles"] = static_cast<double>(f.triangles.size());
    state.counters["pairs"] = static_cast<double>(r.pairs.size());
    state.counters["disjoint"] = static_cast<double>(r.by_adjacency.disjoint);
    state.counters["shared_vertex"] = static_cast<double>(r.by_adjacency.shared_vertex);
    state.counters["degenerate"] = static_cast<double>(r.degenerate_triangles);
}

void bm_baseline(benchmark::State& state, int n)
{
    const Frame& f = crumpled(n);
    oracle::ReferenceIntersections r;
    for (auto _ : state) {
        r = oracle::reference_self_intersections(f.config.x, f.triangles);
        benchmark::DoNotOptimize(r);
    }
    state.counters["triangles"] = static_cast<double>(f.triangles.size());
    state.counters["pairs"] = static_cast<double>(r.pairs.size());
    state.counters["degenerate"] = static_cast<double>(r.degenerate.size());
}

void bm_proximity(benchmark::State& state, int n)
{
    const Frame& f = crumpled(n);
    oracle::ProximityResult r;
    for (auto _ : state) {
        r = oracle::find_proximity_pairs(f.config.x, f.triangles, f.config.thickness, 0);
        benchmark::DoNotOptimize(r);
    }
    state.counters["proximity"] = static_cast<double>(r.total());
}

const bool registered = [] {
    for (int n : {128, 213}) {
        const std::string tail = "/crumpled/" + std::to_string(n);
        benchmark::RegisterBenchmark(("BM_certify" + tail).c_str(), [n](benchmark::State& s) { bm_certify(s, n); })
            ->Unit(benchmark::kMillisecond)
            ->Iterations(n > 128 ? 5 : 10);
        benchmark::RegisterBenchmark(("BM_certify_baseline/epeck_box_self_intersection_d" + tail).c_str(),
                                     [n](benchmark::State& s) { bm_baseline(s, n); })
            ->Unit(benchmark::kMillisecond)
            ->Iterations(3);
        benchmark::RegisterBenchmark(("BM_certify_proximity" + tail).c_str(),
                                     [n](benchmark::State& s) { bm_proximity(s, n); })
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1);
    }
    return true;
}();

}  // namespace
