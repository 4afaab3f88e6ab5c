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
#include "core/collision/primitive_broadphase.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/step_observer.hpp"
#include "core/response/ccd.hpp"
#include "core/scene/scene.hpp"

#include <CGAL/box_intersection_d.h>
#include <benchmark/benchmark.h>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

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

// The peer: CGAL's box intersection on the same boxes, with the same exclusions.
class CgalPeer {
public:
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;

    CgalPeer(const std::vector<Triangle>& triangles, std::uint32_t vertices)
        : m_tris(triangles), m_edges(mesh_edges(triangles)), m_vlo(vertices), m_vhi(vertices)
    {}

    void find(const Positions& x0, const Positions& x1, double margin)
    {
        const auto n = static_cast<std::uint32_t>(m_vlo.size());
        m_vboxes.clear();
        for (std::uint32_t p = 0; p < n; ++p) {
            const Vec3 lo = x0.col(p).cwiseMin(x1.col(p)), hi = x0.col(p).cwiseMax(x1.col(p));
            m_vlo[p] = lo.array() - margin - 4e-16 * lo.array().abs();
            m_vhi[p] = hi.array() + margin + 4e-16 * hi.array().abs();
            m_vboxes.push_back(box(m_vlo[p], m_vhi[p], p));
        }
        m_tboxes.clear();
        for (std::uint32_t t = 0; t < m_tris.size(); ++t) {
            const Triangle& tri = m_tris[t];
            const Vec3 lo = m_vlo[tri[0]].cwiseMin(m_vlo[tri[1]]).cwiseMin(m_vlo[tri[2]]);
            const Vec3 hi = m_vhi[tri[0]].cwiseMax(m_vhi[tri[1]]).cwiseMax(m_vhi[tri[2]]);
            m_tboxes.push_back(box(lo, hi, t));
        }
        m_eboxes.clear();
        for (std::uint32_t e = 0; e < m_edges.size(); ++e) {
            const Edge& ed = m_edges[e];
            m_eboxes.push_back(box(m_vlo[ed.a].cwiseMin(m_vlo[ed.b]), m_vhi[ed.a].cwiseMax(m_vhi[ed.b]), e));
        }
        m_vf.clear();
        m_ee.clear();
        CGAL::box_intersection_d(m_vboxes.begin(), m_vboxes.end(), m_tboxes.begin(), m_tboxes.end(),
                                 [&](const Box& v, const Box& f) {
                                     const Triangle& t = m_tris[f.info()];
                                     const std::uint32_t id = v.info();
                                     if (t[0] != id && t[1] != id && t[2] != id) m_vf.push_back({id, f.info()});
                                 });
        CGAL::box_self_intersection_d(m_eboxes.begin(), m_eboxes.end(), [&](const Box& x, const Box& y) {
            const Edge& p = m_edges[x.info()];
            const Edge& q = m_edges[y.info()];
            if (p.a != q.a && p.a != q.b && p.b != q.a && p.b != q.b)
                m_ee.push_back({std::min(x.info(), y.info()), std::max(x.info(), y.info())});
        });
    }
    const std::vector<VertexFaceCandidate>& vertex_face() const { return m_vf; }
    const std::vector<EdgeEdgeCandidate>& edge_edge() const { return m_ee; }

private:
    static Box box(const Vec3& lo, const Vec3& hi, std::uint32_t info)
    {
        return Box(CGAL::Bbox_3(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()), info);
    }

    std::vector<Triangle> m_tris;
    std::vector<Edge> m_edges;
    std::vector<Vec3> m_vlo, m_vhi;
    std::vector<Box> m_vboxes, m_tboxes, m_eboxes;
    std::vector<VertexFaceCandidate> m_vf;
    std::vector<EdgeEdgeCandidate> m_ee;
};

// The second peer: FCL's DynamicAABBTreeCollisionManager, one manager of vertex boxes, one of
// triangle boxes (their trees collided against each other) and one of edge boxes (self-collided),
// kept from one call to the next as FCL is used in a simulation: a call sets every object's box
// and update()s the managers (refit, then FCL's rebalancing). The objects' world boxes are set to
// the exact boxes (FCL would compute a box from a shape and a transform, rounded differently).
class FclPeer {
public:
    FclPeer(const std::vector<Triangle>& triangles, std::uint32_t vertices)
        : m_tris(triangles), m_edges(mesh_edges(triangles)), m_vlo(vertices), m_vhi(vertices)
    {
        const auto shape = std::make_shared<fcl::Sphered>(1.0);
        const auto make = [&](std::vector<std::unique_ptr<Object>>& objects, std::size_t count, int kind) {
            for (std::size_t i = 0; i < count; ++i)
                objects.push_back(std::make_unique<Object>(shape, kind, static_cast<std::uint32_t>(i)));
        };
        make(m_vobj, vertices, 0);
        make(m_tobj, m_tris.size(), 1);
        make(m_eobj, m_edges.size(), 2);
        for (auto& o : m_vobj) m_vman.registerObject(o.get());
        for (auto& o : m_tobj) m_tman.registerObject(o.get());
        for (auto& o : m_eobj) m_eman.registerObject(o.get());
        m_vman.setup();
        m_tman.setup();
        m_eman.setup();
    }

    void find(const Positions& x0, const Positions& x1, double margin)
    {
        const auto n = static_cast<std::uint32_t>(m_vlo.size());
        for (std::uint32_t p = 0; p < n; ++p) {
            const Vec3 lo = x0.col(p).cwiseMin(x1.col(p)), hi = x0.col(p).cwiseMax(x1.col(p));
            m_vlo[p] = lo.array() - margin - 4e-16 * lo.array().abs();
            m_vhi[p] = hi.array() + margin + 4e-16 * hi.array().abs();
            m_vobj[p]->set(m_vlo[p], m_vhi[p]);
        }
        for (std::size_t t = 0; t < m_tris.size(); ++t) {
            const Triangle& tri = m_tris[t];
            m_tobj[t]->set(m_vlo[tri[0]].cwiseMin(m_vlo[tri[1]]).cwiseMin(m_vlo[tri[2]]),
                           m_vhi[tri[0]].cwiseMax(m_vhi[tri[1]]).cwiseMax(m_vhi[tri[2]]));
        }
        for (std::size_t e = 0; e < m_edges.size(); ++e) {
            const Edge& ed = m_edges[e];
            m_eobj[e]->set(m_vlo[ed.a].cwiseMin(m_vlo[ed.b]), m_vhi[ed.a].cwiseMax(m_vhi[ed.b]));
        }
        m_vman.update();
        m_tman.update();
        m_eman.update();
        m_vf.clear();
        m_ee.clear();
        m_vman.collide(&m_tman, this, &FclPeer::on_pair);
        m_eman.collide(this, &FclPeer::on_pair);
    }
    const std::vector<VertexFaceCandidate>& vertex_face() const { return m_vf; }
    const std::vector<EdgeEdgeCandidate>& edge_edge() const { return m_ee; }

private:
    class Object : public fcl::CollisionObjectd {
    public:
        Object(const std::shared_ptr<fcl::CollisionGeometryd>& shape, int kind, std::uint32_t id)
            : fcl::CollisionObjectd(shape), kind(kind), id(id)
        {}
        void set(const Vec3& lo, const Vec3& hi)
        {
            aabb.min_ = lo;
            aabb.max_ = hi;
        }
        int kind;  // 0 vertex, 1 triangle, 2 edge
        std::uint32_t id;
    };

    static bool on_pair(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* self)
    {
        auto& peer = *static_cast<FclPeer*>(self);
        const auto* p = static_cast<const Object*>(a);
        const auto* q = static_cast<const Object*>(b);
        if (p->kind == 2) {
            const Edge& x = peer.m_edges[p->id];
            const Edge& y = peer.m_edges[q->id];
            if (x.a != y.a && x.a != y.b && x.b != y.a && x.b != y.b)
                peer.m_ee.push_back({std::min(p->id, q->id), std::max(p->id, q->id)});
            return false;
        }
        if (p->kind == 1) std::swap(p, q);
        const Triangle& t = peer.m_tris[q->id];
        if (t[0] != p->id && t[1] != p->id && t[2] != p->id) peer.m_vf.push_back({p->id, q->id});
        return false;  // go on
    }

    std::vector<Triangle> m_tris;
    std::vector<Edge> m_edges;
    std::vector<Vec3> m_vlo, m_vhi;
    std::vector<std::unique_ptr<Object>> m_vobj, m_tobj, m_eobj;
    fcl::DynamicAABBTreeCollisionManagerd m_vman, m_tman, m_eman;
    std::vector<VertexFaceCandidate> m_vf;
    std::vector<EdgeEdgeCandidate> m_ee;
};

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
    CgalPeer cgal(s.triangles, n);
    cgal.find(s.x0, s.x1, s.margin);
    FclPeer fcl(s.triangles, n);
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
        time_peer<CgalPeer>(state, s, vf, ee);
    } else if (impl == Impl::fcl) {
        time_peer<FclPeer>(state, s, vf, ee);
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
