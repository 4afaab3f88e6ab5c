// BM_proximity_broadphase/<impl>/<input>/<n>: the proximity rung's candidate search
// (core/response/proximity.cpp calls PrimitiveBroadphase::find(x1, x1, kProximityBoxMargin x
// thickness)) with the FixDeC
// tile cull against the grid cull it replaced and two off-the-shelf peers on the same boxes
// (bench/primitive_peers.hpp: CGAL's box_intersection_d, FCL's DynamicAABBTreeCollisionManager),
// issue 16 item 1. Inputs, n = 64 and 128: the crumpled, compressed sheet crumpled_ball(n, 1)
// and the accordion fold accordion_fold(n) of core/cloth/synthetic_configurations.hpp, two
// triangles per quad, the margin the rung's: kProximityBoxMargin x their thickness (0.5 h); the
// pairs the rung acts on are those closer than the thickness.
//
// <impl>: `tiles-cull` and `grid-cull` are a call with no Verlet list (verlet_list = false):
// the cull alone on exactly the peers' boxes (the tiles' with their sort into canonical order),
// the comparison with the peers; `tiles` and `grid` are one call on a fresh PrimitiveBroadphase
// with its Verlet list (a whole rebuild: the cull of the skin-grown boxes, for tiles the sort of
// the kept pairs, then the filter by the current boxes; construction untimed), what a rebuild
// costs in the engine; `tiles-reuse` is a call whose Verlet list is
// reused (the same positions a second time: only the filter, the engine's common case while
// particles stay within the skin; the same code for both culls); `cgal` is CGAL's whole search
// including building its boxes (buffers kept between calls); `fcl` sets the boxes of persistent
// FCL objects, update()s the three managers (FCL's refit and rebalancing) and collides them: the
// tree is kept across calls, as FCL allows. Before timing, every impl's pair set is compared with
// the tile cull's (sorted), which must already be in the canonical order; any difference fails the
// benchmark.
//
// Counters: vf_pairs and ee_pairs (the candidates), box_tests (primitive box pairs the rebuild's
// cull compared), close_pairs (candidates whose primitives are closer than the thickness: the
// pairs the rung acts on) and tests_per_close. Compare ratios from one run with
// --benchmark_enable_random_interleaving=true --benchmark_repetitions=5 (median CPU).
#include "bench/crumpled_frame.hpp"
#include "bench/primitive_peers.hpp"
#include "core/cloth/synthetic_configurations.hpp"
#include "core/collision/primitive_broadphase.hpp"
#include "core/collision/swept_ccd.hpp"
#include "core/response/proximity.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace fixdec;

struct Frame {
    std::vector<Triangle> triangles;
    Positions x;
    double thickness = 0.0;
    double margin = 0.0;  // the boxes' margin
};

const Frame& input(const std::string& name, int n)
{
    static std::map<std::pair<std::string, int>, Frame> cache;
    auto it = cache.find({name, n});
    if (it != cache.end()) return it->second;
    const bench::CrumpledFrame& crumpled = bench::crumpled_frame(n);  // its triangles fit both grids
    Frame f;
    f.triangles = crumpled.triangles;
    if (name == "crumpled") {
        f.x = crumpled.config.x;
        f.thickness = crumpled.config.thickness;
    } else {
        const SyntheticConfiguration c = accordion_fold(n);
        f.x = c.x;
        f.thickness = c.thickness;
    }
    f.margin = kProximityBoxMargin * f.thickness;
    return cache.emplace(std::pair{name, n}, std::move(f)).first->second;
}

template <class T>
std::vector<T> sorted(std::vector<T> v)
{
    std::sort(v.begin(), v.end());
    return v;
}

struct Check {
    std::string error;  // empty: every impl finds the tile cull's pairs
    std::uint64_t close = 0;
};

const Check& checked(const std::string& name, int n)
{
    static std::map<std::pair<std::string, int>, Check> cache;
    auto it = cache.find({name, n});
    if (it != cache.end()) return it->second;
    const Frame& f = input(name, n);
    const auto count = static_cast<std::uint32_t>(f.x.cols());
    Check c;
    PrimitiveBroadphase tiles(f.triangles, count, PrimitiveCull::tiles), grid(f.triangles, count, PrimitiveCull::grid);
    tiles.find(f.x, f.x, f.margin);
    grid.find(f.x, f.x, f.margin);
    const auto& vf = tiles.vertex_face();
    const auto& ee = tiles.edge_edge();
    if (vf != sorted(vf) || ee != sorted(ee)) c.error += "the tile cull's pairs are not in canonical order; ";
    if (std::adjacent_find(vf.begin(), vf.end()) != vf.end() || std::adjacent_find(ee.begin(), ee.end()) != ee.end())
        c.error += "the tile cull reports a pair twice; ";
    const auto compare = [&](const std::string& who, const auto& pvf, const auto& pee) {
        if (sorted(pvf) != vf)
            c.error += "vertex-face pairs differ (" + std::to_string(vf.size()) + " vs " + who + " " +
                       std::to_string(pvf.size()) + "); ";
        if (sorted(pee) != ee)
            c.error += "edge-edge pairs differ (" + std::to_string(ee.size()) + " vs " + who + " " +
                       std::to_string(pee.size()) + "); ";
    };
    compare("grid", grid.vertex_face(), grid.edge_edge());
    for (const PrimitiveCull cull : {PrimitiveCull::tiles, PrimitiveCull::grid}) {
        PrimitiveBroadphase alone(f.triangles, count, cull, false);
        alone.find(f.x, f.x, f.margin);
        compare(cull == PrimitiveCull::tiles ? "tiles without a list" : "grid without a list", alone.vertex_face(),
                alone.edge_edge());
    }
    bench::CgalPeer cgal(f.triangles, count);
    cgal.find(f.x, f.x, f.margin);
    compare("CGAL", cgal.vertex_face(), cgal.edge_edge());
    bench::FclPeer fcl(f.triangles, count);
    fcl.find(f.x, f.x, f.margin);
    compare("FCL", fcl.vertex_face(), fcl.edge_edge());
    tiles.find(f.x, f.x, f.margin);
    if (tiles.rebuilds() != 1) c.error += "the second call rebuilt its list; ";
    compare("the reused list", tiles.vertex_face(), tiles.edge_edge());
    // The pairs the rung acts on: closer than the thickness.
    PairCorners corners;
    for (const auto& p : vf) {
        const Triangle& t = f.triangles[p.f];
        const std::array<std::uint32_t, 4> ids{p.v, t[0], t[1], t[2]};
        for (std::size_t k = 0; k < 4; ++k) corners[k] = f.x.col(ids[k]);
        c.close += closest_points(PrimitivePair::vertex_face, corners).dist < f.thickness;
    }
    for (const auto& p : ee) {
        const Edge& a = tiles.edges()[p.e0];
        const Edge& b = tiles.edges()[p.e1];
        const std::array<std::uint32_t, 4> ids{a.a, a.b, b.a, b.b};
        for (std::size_t k = 0; k < 4; ++k) corners[k] = f.x.col(ids[k]);
        c.close += closest_points(PrimitivePair::edge_edge, corners).dist < f.thickness;
    }
    if (c.close == 0) c.error += "no pair closer than the thickness: not a contact frame; ";
    return cache.emplace(std::pair{name, n}, std::move(c)).first->second;
}

enum class Impl { tiles_cull, grid_cull, tiles, grid, tiles_reuse, cgal, fcl };

template <class Peer>
void time_peer(benchmark::State& state, const Frame& f, std::size_t& pairs)
{
    Peer peer(f.triangles, static_cast<std::uint32_t>(f.x.cols()));
    peer.find(f.x, f.x, f.margin);  // warm-up: buffers sized
    for (auto _ : state) {
        peer.find(f.x, f.x, f.margin);
        benchmark::DoNotOptimize(peer.vertex_face().data());
    }
    pairs = peer.vertex_face().size() + peer.edge_edge().size();
}

void BM_proximity_broadphase(benchmark::State& state, Impl impl, const std::string& name, int n)
{
    const Check& check = checked(name, n);
    if (!check.error.empty()) {
        state.SkipWithError(check.error.c_str());
        return;
    }
    const Frame& f = input(name, n);
    const auto count = static_cast<std::uint32_t>(f.x.cols());
    std::size_t pairs = 0;
    std::uint64_t tests = 0;
    if (impl == Impl::cgal) {
        time_peer<bench::CgalPeer>(state, f, pairs);
    } else if (impl == Impl::fcl) {
        time_peer<bench::FclPeer>(state, f, pairs);
    } else if (impl == Impl::tiles_reuse) {
        PrimitiveBroadphase ours(f.triangles, count, PrimitiveCull::tiles);
        ours.find(f.x, f.x, f.margin);  // the rebuild whose list the timed calls reuse
        for (auto _ : state) {
            ours.find(f.x, f.x, f.margin);
            benchmark::DoNotOptimize(ours.vertex_face().data());
        }
        if (ours.rebuilds() != 1) {
            state.SkipWithError("the Verlet list was not reused");
            return;
        }
        pairs = ours.vertex_face().size() + ours.edge_edge().size();
    } else if (impl == Impl::tiles_cull || impl == Impl::grid_cull) {
        PrimitiveBroadphase ours(f.triangles, count,
                                 impl == Impl::tiles_cull ? PrimitiveCull::tiles : PrimitiveCull::grid, false);
        ours.find(f.x, f.x, f.margin);  // warm-up: buffers sized
        for (auto _ : state) {
            ours.find(f.x, f.x, f.margin);
            benchmark::DoNotOptimize(ours.vertex_face().data());
        }
        if (ours.rebuilds() < 2) {
            state.SkipWithError("a call without a Verlet list did not run the cull");
            return;
        }
        pairs = ours.vertex_face().size() + ours.edge_edge().size();
        tests = ours.box_tests();
        if (ours.kept_pairs() != pairs) {
            state.SkipWithError("without a Verlet list the cull kept other pairs than the output");
            return;
        }
    } else {
        const PrimitiveCull cull = impl == Impl::tiles ? PrimitiveCull::tiles : PrimitiveCull::grid;
        std::unique_ptr<PrimitiveBroadphase> ours;
        for (auto _ : state) {
            state.PauseTiming();
            ours = std::make_unique<PrimitiveBroadphase>(f.triangles, count, cull);
            state.ResumeTiming();
            ours->find(f.x, f.x, f.margin);
            benchmark::DoNotOptimize(ours->vertex_face().data());
        }
        pairs = ours ? ours->vertex_face().size() + ours->edge_edge().size() : 0;
        tests = ours ? ours->box_tests() : 0;
        state.counters["kept"] = ours ? double(ours->kept_pairs()) : 0.0;
    }
    state.counters["pairs"] = double(pairs);
    state.counters["close_pairs"] = double(check.close);
    if (tests > 0) {
        state.counters["box_tests"] = double(tests);
        state.counters["tests_per_close"] = double(tests) / double(check.close);
    }
    state.SetLabel(name);
}

const bool kRegistered = [] {
    const std::pair<Impl, const char*> impls[] = {{Impl::tiles_cull, "tiles-cull"},
                                                  {Impl::grid_cull, "grid-cull"},
                                                  {Impl::tiles, "tiles"},
                                                  {Impl::grid, "grid"},
                                                  {Impl::tiles_reuse, "tiles-reuse"},
                                                  {Impl::cgal, "cgal"},
                                                  {Impl::fcl, "fcl"}};
    for (const int n : {64, 128})
        for (const char* name : {"crumpled", "accordion"})
            for (const auto& [impl, label] : impls)
                benchmark::RegisterBenchmark(
                    ("BM_proximity_broadphase/" + std::string(label) + "/" + name + "/" + std::to_string(n)).c_str(),
                    [impl = impl, name = std::string(name), n](benchmark::State& st) {
                        BM_proximity_broadphase(st, impl, name, n);
                    })
                    ->Unit(benchmark::kMicrosecond);
    return true;
}();

}  // namespace
