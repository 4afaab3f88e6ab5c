// BM_primitive_broadphase/<impl>/<input>/64: the ccd rung's candidate search
// (core/collision/primitive_broadphase.hpp) against two off-the-shelf peers on the same
// primitives, CGAL's box_intersection_d and FCL's DynamicAABBTreeCollisionManager (issue 16
// item 1). Inputs, all 64 x 64: a real substep (x_start -> x_end of the last substep of frame
// kCaseFrames, taken with an Engine observer) of cases/crumple-squeeze.toml and
// cases/accordion-fold.toml run with response = "ccd", and crumpled_ball(64, 1) moved by a small
// seeded random motion (each coordinate +-0.1 h). The margin is the rung's separation,
// kCcdSeparation x thickness.
//
// The peers get the same boxes: each vertex's box of x0 and x1 grown by the margin plus the
// 4e-16 |x| rounding allowance of primitive_broadphase.cpp (the same expression, fp-contract
// off), edges' and triangles' boxes the unions of their vertices'; vertex boxes are intersected
// with triangle boxes, edge boxes with each other (closed boxes), with the rung's exclusions (a
// vertex in its own face, edges sharing a vertex). Before timing, each peer's pair set is
// compared with PrimitiveBroadphase's (sorted), and so is a second call of PrimitiveBroadphase
// that reuses its list; any difference fails the benchmark.
//
// <impl>: `fixdec` is one call on a fresh PrimitiveBroadphase (a whole rebuild: the grid of the
// skin-grown boxes, then the filter by the current boxes; construction untimed); `fixdec-reuse`
// is a call whose Verlet list is reused (the same substep a second time: only the filter, the
// engine's common case while particles stay within the skin); `cgal` is CGAL's whole search
// including building its boxes (box and pair buffers kept between calls); `fcl` sets the boxes of
// persistent FCL objects, update()s the three managers and collides them. Compare ratios from one
// run with --benchmark_enable_random_interleaving=true --benchmark_repetitions=5 (median CPU).
#include "bench/crumpled_frame.hpp"
#include "bench/primitive_peers.hpp"
#include "core/collision/primitive_broadphase.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/step_observer.hpp"
#include "core/response/ccd.hpp"
#include "core/scene/scene.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace fixdec;

constexpr int kN = 64;
constexpr int kCaseFrames = 30;

struct Substep {
    std::string error;  // non-empty: the input could not be made
    std::vector<Triangle> triangles;
    Positions x0, x1;
    double margin = 0.0;
};

// Keeps the last substep of the frames stepped.
class LastSubstep : public StepObserver {
public:
    void on_substep(const SubstepEvent& e) override
    {
        x0 = *e.x_start;
        x1 = *e.x_end;
    }
    Positions x0, x1;
};

Substep case_substep(const std::string& name)
{
    Substep s;
    const auto path = std::filesystem::path(FIXDEC_SOURCE_DIR) / "cases" / (name + ".toml");
    if (!std::filesystem::exists(path)) {
        s.error = "case file missing: " + path.string();
        return s;
    }
    Scene scene = load_scene(path.string());
    scene.oracles.clear();
    scene.cloth.nx = scene.cloth.ny = kN;
    // Neither case sets a thickness: the parser's default, 0.5 x the grid spacing, for the scaled grid.
    scene.cloth.thickness = 0.5 * std::min(scene.cloth.width / (kN - 1), scene.cloth.height / (kN - 1));
    bool ccd = false;
    for (EffectSpec& e : scene.effects)
        if (e.type == EffectType::self_collision) {
            e.response = Response::ccd;
            ccd = true;
        }
    if (!ccd) {
        s.error = name + " has no self_collision effect";
        return s;
    }
    Engine engine(scene);
    LastSubstep last;
    engine.set_observer(&last);
    for (int f = 0; f < kCaseFrames; ++f) engine.step_frame();
    engine.set_observer(nullptr);
    s.triangles = engine.cloth().triangles;
    s.x0 = last.x0;
    s.x1 = last.x1;
    s.margin = kCcdSeparation * engine.cloth().thickness;
    return s;
}

Substep crumpled_substep()
{
    const bench::CrumpledFrame& f = bench::crumpled_frame(kN);
    Substep s;
    s.triangles = f.triangles;
    s.x0 = f.config.x;
    s.x1 = f.config.x;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> d(-0.1 * f.config.h, 0.1 * f.config.h);
    for (Eigen::Index p = 0; p < s.x1.cols(); ++p)
        for (int k = 0; k < 3; ++k) s.x1(k, p) += d(rng);
    s.margin = kCcdSeparation * f.config.thickness;
    return s;
}

const Substep& input(const std::string& name)
{
    static std::map<std::string, Substep> cache;
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    Substep s = name == "crumpled" ? crumpled_substep() : case_substep(name);
    return cache.emplace(name, std::move(s)).first->second;
}

template <class T>
std::vector<T> sorted(std::vector<T> v)
{
    std::sort(v.begin(), v.end());
    return v;
}

// Empty when both find the same pairs on the input (and no pair twice); else what differs.
std::string compare(const Substep& s)
{
    const auto n = static_cast<std::uint32_t>(s.x0.cols());
    PrimitiveBroadphase ours(s.triangles, n);
    ours.find(s.x0, s.x1, s.margin);
    bench::CgalPeer cgal(s.triangles, n);
    cgal.find(s.x0, s.x1, s.margin);
    bench::FclPeer fcl(s.triangles, n);
    fcl.find(s.x0, s.x1, s.margin);
    const auto vf = sorted(ours.vertex_face());
    const auto ee = sorted(ours.edge_edge());
    std::string out;
    if (std::adjacent_find(vf.begin(), vf.end()) != vf.end() || std::adjacent_find(ee.begin(), ee.end()) != ee.end())
        out += "PrimitiveBroadphase reports a pair twice; ";
    const auto check = [&](const std::string& peer, const auto& pvf, const auto& pee) {
        if (vf != pvf)
            out += "vertex-face pairs differ (" + std::to_string(vf.size()) + " vs " + peer + " " +
                   std::to_string(pvf.size()) + "); ";
        if (ee != pee)
            out += "edge-edge pairs differ (" + std::to_string(ee.size()) + " vs " + peer + " " +
                   std::to_string(pee.size()) + "); ";
    };
    check("CGAL", sorted(cgal.vertex_face()), sorted(cgal.edge_edge()));
    check("FCL", sorted(fcl.vertex_face()), sorted(fcl.edge_edge()));
    // The path `fixdec-reuse` times: a second call reusing the list finds the same pairs.
    ours.find(s.x0, s.x1, s.margin);
    if (ours.rebuilds() != 1) out += "the second call rebuilt its list; ";
    check("PrimitiveBroadphase's reused list", sorted(ours.vertex_face()), sorted(ours.edge_edge()));
    return out;
}

const std::string& checked(const std::string& name)
{
    static std::map<std::string, std::string> cache;
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    const Substep& s = input(name);
    return cache.emplace(name, s.error.empty() ? compare(s) : s.error).first->second;
}

enum class Impl { fixdec, fixdec_reuse, cgal, fcl };

template <class Peer>
void time_peer(benchmark::State& state, const Substep& s, std::size_t& vf, std::size_t& ee)
{
    Peer peer(s.triangles, static_cast<std::uint32_t>(s.x0.cols()));
    peer.find(s.x0, s.x1, s.margin);  // warm-up: buffers sized
    for (auto _ : state) {
        peer.find(s.x0, s.x1, s.margin);
        benchmark::DoNotOptimize(peer.vertex_face().data());
    }
    vf = peer.vertex_face().size();
    ee = peer.edge_edge().size();
}

void BM_primitive_broadphase(benchmark::State& state, Impl impl, const std::string& name)
{
    if (const std::string& err = checked(name); !err.empty()) {
        state.SkipWithError(err.c_str());
        return;
    }
    const Substep& s = input(name);
    const auto n = static_cast<std::uint32_t>(s.x0.cols());
    std::size_t vf = 0, ee = 0;
    if (impl == Impl::cgal) {
        time_peer<bench::CgalPeer>(state, s, vf, ee);
    } else if (impl == Impl::fcl) {
        time_peer<bench::FclPeer>(state, s, vf, ee);
    } else if (impl == Impl::fixdec_reuse) {
        PrimitiveBroadphase ours(s.triangles, n);
        ours.find(s.x0, s.x1, s.margin);  // the rebuild whose list the timed calls reuse
        for (auto _ : state) {
            ours.find(s.x0, s.x1, s.margin);
            benchmark::DoNotOptimize(ours.vertex_face().data());
        }
        vf = ours.vertex_face().size();
        ee = ours.edge_edge().size();
        if (ours.rebuilds() != 1) {
            state.SkipWithError("the Verlet list was not reused");
            return;
        }
    } else {
        std::unique_ptr<PrimitiveBroadphase> ours;
        for (auto _ : state) {
            state.PauseTiming();
            ours = std::make_unique<PrimitiveBroadphase>(s.triangles, n);
            state.ResumeTiming();
            ours->find(s.x0, s.x1, s.margin);
            benchmark::DoNotOptimize(ours->vertex_face().data());
        }
        vf = ours ? ours->vertex_face().size() : 0;
        ee = ours ? ours->edge_edge().size() : 0;
    }
    state.counters["vertices"] = double(n);
    state.counters["triangles"] = double(s.triangles.size());
    state.counters["vf_pairs"] = double(vf);
    state.counters["ee_pairs"] = double(ee);
    state.SetLabel(name);
}

const bool kRegistered = [] {
    const std::pair<Impl, const char*> impls[] = {
        {Impl::fixdec, "fixdec"}, {Impl::fixdec_reuse, "fixdec-reuse"}, {Impl::cgal, "cgal"}, {Impl::fcl, "fcl"}};
    for (const char* name : {"crumple-squeeze", "accordion-fold", "crumpled"})
        for (const auto& [impl, label] : impls)
            benchmark::RegisterBenchmark(
                ("BM_primitive_broadphase/" + std::string(label) + "/" + name + "/" + std::to_string(kN)).c_str(),
                [impl = impl, n = std::string(name)](benchmark::State& st) { BM_primitive_broadphase(st, impl, n); })
                ->Unit(benchmark::kMicrosecond);
    return true;
}();

}  // namespace
