// A whole simulated frame with IM self-collision, from the crumpled configuration
// (bench/crumpled_engine.hpp), per broad phase: BM_frame/<backend>/im/crumpled/<n>, single thread.
// The goal compares brute force with fixdec at 128 x 128 (brute / fixdec >= 100x); grid is
// the fastest peer; BM_frame/fixdec-k<k> is fixdec with larger tiles. Counters: frame_ms and
// self_collision_ms (engine timers), contacts.
#include "bench/crumpled_engine.hpp"

#include <string>

namespace {

const bool registered = [] {
    for (int n : {64, 128}) {
        for (const auto backend :
             {fixdec::BroadphaseBackend::fixdec, fixdec::BroadphaseBackend::grid, fixdec::BroadphaseBackend::brute})
            benchmark::RegisterBenchmark(
                ("BM_frame/" + std::string(name_of(backend)) + "/im/crumpled/" + std::to_string(n)).c_str(),
                [n, backend](benchmark::State& s) {
                    fixdec::bench::time_crumpled_frames(s, n, backend, fixdec::Response::im);
                })
                ->Unit(benchmark::kMillisecond);
        // FixDeC with larger tiles: in this frame the cloth is near its rest lengths (looser
        // than the compressed configuration BM_broadphase measures), where larger tiles pay.
        for (int k : {3, 4})
            benchmark::RegisterBenchmark(
                ("BM_frame/fixdec-k" + std::to_string(k) + "/im/crumpled/" + std::to_string(n)).c_str(),
                [n, k](benchmark::State& s) {
                    fixdec::bench::time_crumpled_frames(s, n, fixdec::BroadphaseBackend::fixdec, fixdec::Response::im,
                                                        k);
                })
                ->Unit(benchmark::kMillisecond);
    }
    return true;
}();

}  // namespace
