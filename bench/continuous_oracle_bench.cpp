// BM_continuous_oracle/crumple-squeeze/<n>: the continuous oracle's cost against the engine's
// self-collision step in the same run. cases/crumple-squeeze.toml resized to n x n (thickness
// kept at its ratio to the grid spacing, as app/report/scene_resize.hpp does) runs `frames`
// frames (240, the whole case; 120 at 128 x 128) with an observer (Engine::set_observer) that calls the continuous oracle on every
// substep, as `fixdec run` does. Per frame: the oracle's wall time (all substeps) and the
// engine's self_collision frame_ms (EffectTiming). Counters: ratio = oracle / self-collision over
// the whole run, both per frame in ms, the crossings counted, and how often the oracle rebuilt its
// candidate list (in full, or for a few vertices). One iteration is the whole run; the manual time is the oracle's.
#include "core/engine/engine.hpp"
#include "core/engine/step_observer.hpp"
#include "core/scene/scene.hpp"
#include "oracle/continuous_oracle.hpp"
#include "oracle/oracle.hpp"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <ctime>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

namespace {

using namespace fixdec;

std::filesystem::path crumple_squeeze()
{
    return std::filesystem::path(FIXDEC_SOURCE_DIR) / "cases" / "crumple-squeeze.toml";
}

Scene resized(int n)
{
    Scene s = load_scene(crumple_squeeze().string());
    const double old_h = std::min(s.cloth.width / (s.cloth.nx - 1), s.cloth.height / (s.cloth.ny - 1));
    const double new_h = std::min(s.cloth.width / (n - 1), s.cloth.height / (n - 1));
    s.cloth.nx = s.cloth.ny = n;
    s.cloth.thickness *= new_h / old_h;
    s.oracles.clear();
    return s;
}

class TimedContinuous final : public StepObserver {
public:
    TimedContinuous(const std::vector<Triangle>& triangles, double thickness)
        : m_oracle(oracle::make_oracle("continuous")), m_triangles(triangles), m_thickness(thickness)
    {}
    void on_substep(const SubstepEvent& e) override
    {
        const auto t0 = std::chrono::steady_clock::now();
        const double cpu0 = thread_cpu_ms();
        oracle::SubstepInput in;
        in.frame = e.frame;
        in.substep = e.substep;
        in.x_start = e.x_start;
        in.x_end = e.x_end;
        in.triangles = &m_triangles;
        in.thickness = m_thickness;
        m_verdict.discrepancies.clear();
        m_oracle->check_substep(in, m_verdict);
        m_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        m_cpu_ms += thread_cpu_ms() - cpu0;
    }
    // The calling thread's CPU time: the oracle's whole cost when it runs on one thread.
    static double thread_cpu_ms()
    {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
    }
    double cpu_ms() const { return m_cpu_ms; }
    double ms() const { return m_ms; }
    std::uint64_t crossings() const { return m_verdict.crossings; }
    const oracle::CrossingFinderStats& finder_stats() const { return *oracle::continuous_oracle_stats(*m_oracle); }

private:
    std::unique_ptr<oracle::Oracle> m_oracle;
    const std::vector<Triangle>& m_triangles;
    double m_thickness;
    oracle::FrameVerdict m_verdict;
    double m_ms = 0.0;
    double m_cpu_ms = 0.0;
};

// threads 0: TBB's default (both cores); 1: the oracle on the calling thread alone, as the
// engine's self-collision step runs (its broad phase's threads = 1 by default).
void bm_continuous(benchmark::State& state, int n, int frames, int threads)
{
    std::unique_ptr<tbb::global_control> limit;
    if (threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
    if (!std::filesystem::exists(crumple_squeeze())) {
        state.SkipWithError(("case file missing: " + crumple_squeeze().string()).c_str());
        return;
    }
    for (auto _ : state) {
        Engine e(resized(n));
        TimedContinuous observer(e.cloth().triangles, e.scene().cloth.thickness);
        e.set_observer(&observer);
        double self_collision_ms = 0.0;
        for (int f = 0; f < frames; ++f) {
            e.step_frame();
            for (const EffectTiming& t : e.timings())
                if (t.name == "self_collision") self_collision_ms += t.frame_ms;
        }
        state.SetIterationTime(observer.ms() / 1000.0);
        state.counters["frames"] = frames;
        state.counters["oracle_ms_per_frame"] = observer.ms() / frames;
        state.counters["oracle_thread_cpu_ms_per_frame"] = observer.cpu_ms() / frames;
        state.counters["self_collision_ms_per_frame"] = self_collision_ms / frames;
        state.counters["ratio"] = observer.ms() / self_collision_ms;
        state.counters["crossings"] = static_cast<double>(observer.crossings());
        state.counters["substeps"] = static_cast<double>(observer.finder_stats().calls);
        state.counters["rebuilds"] = static_cast<double>(observer.finder_stats().rebuilds);
        state.counters["partial_rebuilds"] = static_cast<double>(observer.finder_stats().partial_rebuilds);
        const oracle::CrossingFinderStats& st = observer.finder_stats();
        const double substeps = static_cast<double>(st.calls);
        // Per substep: candidates scanned, pairs whose swept boxes overlap, and the step that
        // decided each of those (oracle/continuous/pair_contact.hpp); ms per frame per stage.
        state.counters["scanned_per_substep"] = static_cast<double>(st.scanned) / substeps;
        state.counters["box_overlaps_per_substep"] = static_cast<double>(st.box_overlaps) / substeps;
        state.counters["never_coplanar_per_substep"] = static_cast<double>(st.never_coplanar) / substeps;
        state.counters["separating_axis_per_substep"] = static_cast<double>(st.separating_axis) / substeps;
        state.counters["touching_at_start_per_substep"] = static_cast<double>(st.touching_at_start) / substeps;
        state.counters["filter_apart_per_substep"] = static_cast<double>(st.filter_apart) / substeps;
        state.counters["certified_crossing_per_substep"] = static_cast<double>(st.certified_crossings) / substeps;
        state.counters["exact_time_crossing_per_substep"] = static_cast<double>(st.exact_time_crossings) / substeps;
        state.counters["contact_at_end_per_substep"] = static_cast<double>(st.contact_at_end) / substeps;
        state.counters["exact_per_substep"] = static_cast<double>(st.exact_checks) / substeps;
        state.counters["still_apart_per_substep"] = static_cast<double>(st.still_apart) / substeps;
        state.counters["still_apart_shape_per_substep"] = static_cast<double>(st.still_apart_shape) / substeps;
        state.counters["carried_over_per_rebuild"] =
            static_cast<double>(st.carried_over) / std::max(1.0, static_cast<double>(st.rebuilds));
        state.counters["rebuild_ms_per_frame"] = st.rebuild_ms / frames;
        state.counters["scan_ms_per_frame"] = (st.scan_ms - st.rebuild_ms) / frames;
        state.counters["decide_ms_per_frame"] = st.decide_ms / frames;
    }
}

const bool registered = [] {
    for (int threads : {0, 1})
        for (int n : {32, 64, 128}) {
            const std::string name = "BM_continuous_oracle/crumple-squeeze/" + std::to_string(n) +
                                     (threads > 0 ? "/threads:" + std::to_string(threads) : "");
            benchmark::RegisterBenchmark(
                name.c_str(), [n, threads](benchmark::State& s) { bm_continuous(s, n, n <= 64 ? 240 : 120, threads); })
                ->Unit(benchmark::kMillisecond)
                ->UseManualTime()
                ->Iterations(1);
        }
    return true;
}();

}  // namespace
