// BM_oracle/<name>/crumpled/<n>: one frame of each oracle on the crumpled, compressed sheet of
// core/cloth/synthetic_configurations.hpp (n x n particles, two triangles per quad).
// BM_oracle_baseline/box_self_intersection_d/crumpled/<n>: the same triangle pairs found with
// CGAL's box_self_intersection_d (default settings) in front of the same exact pair test, the
// pipeline the cgal oracle's own grid replaces (design/measurements.md: 94% of its time in the
// box step).
// BM_oracle/engine_step/crumpled/<n>: in the same run, the engine's frame from the same
// configuration (bench/crumpled_engine.hpp: fixdec + IM), whose self_collision_ms counter is the
// engine's self-collision time per frame the oracles are compared with.
#include "bench/crumpled_engine.hpp"
#include "bench/crumpled_frame.hpp"
#include "oracle/exact_triangle_test.hpp"
#include "oracle/oracle.hpp"

#include <CGAL/Bbox_3.h>
#include <CGAL/box_intersection_d.h>

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace {

using namespace fixdec;

using ClothFrame = bench::CrumpledFrame;
const ClothFrame& crumpled(int n) { return bench::crumpled_frame(n); }

void bm_oracle(benchmark::State& state, const std::string& name, int n)
{
    const ClothFrame& f = crumpled(n);
    auto oracle = oracle::make_oracle(name);
    oracle::FrameInput in;
    in.x = &f.config.x;
    in.triangles = &f.triangles;
    in.thickness = f.config.thickness;
    in.grid = f.config.grid;
    in.neighbour_rings = f.config.neighbour_rings;
    oracle::FrameVerdict v;
    for (auto _ : state) {
        v.clear();
        oracle->check(in, v);
        benchmark::DoNotOptimize(v);
    }
    state.counters["triangles"] = static_cast<double>(f.triangles.size());
    state.counters["penetrations"] = static_cast<double>(v.penetrations);
    state.counters["contacts"] = static_cast<double>(v.contacts);
    state.counters["proximity"] = static_cast<double>(v.proximity_pairs);
    state.counters["disagreements"] = static_cast<double>(v.oracle_disagreements);
}

void bm_box_self_intersection_d(benchmark::State& state, int n)
{
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;
    const ClothFrame& f = crumpled(n);
    const Positions& V = f.config.x;
    std::size_t pairs = 0;
    for (auto _ : state) {
        std::vector<Box> boxes;
        boxes.reserve(f.triangles.size());
        for (std::uint32_t t = 0; t < f.triangles.size(); ++t) {
            const Triangle& tri = f.triangles[t];
            auto point_box = [&](std::uint32_t i) {
                return CGAL::Bbox_3(V(0, i), V(1, i), V(2, i), V(0, i), V(1, i), V(2, i));
            };
            const CGAL::Bbox_3 b = point_box(tri[0]) + point_box(tri[1]) + point_box(tri[2]);
            boxes.emplace_back(b, t);
        }
        pairs = 0;
        CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
            const Triangle& ta = f.triangles[a.info()];
            const Triangle& tb = f.triangles[b.info()];
            if (oracle::triangles_intersect(V, ta, tb)) ++pairs;
        });
        benchmark::DoNotOptimize(pairs);
    }
    state.counters["triangles"] = static_cast<double>(f.triangles.size());
    state.counters["penetrations"] = static_cast<double>(pairs);
}

const bool registered = [] {
    for (int n : {32, 64, 128}) {
        benchmark::RegisterBenchmark(("BM_oracle/engine_step/crumpled/" + std::to_string(n)).c_str(),
                                     [n](benchmark::State& s) {
                                         fixdec::bench::time_crumpled_frames(s, n, fixdec::BroadphaseBackend::fixdec,
                                                                             fixdec::Response::im);
                                     })
            ->Unit(benchmark::kMillisecond);
        for (const std::string& name : oracle::oracle_names())
            benchmark::RegisterBenchmark(("BM_oracle/" + name + "/crumpled/" + std::to_string(n)).c_str(),
                                         [name, n](benchmark::State& s) { bm_oracle(s, name, n); })
                ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(
            ("BM_oracle_baseline/box_self_intersection_d/crumpled/" + std::to_string(n)).c_str(),
            [n](benchmark::State& s) { bm_box_self_intersection_d(s, n); })
            ->Unit(benchmark::kMillisecond);
    }
    return true;
}();

}  // namespace
