// The partial rebuilds of the primitive broad phase (core/collision/primitive_broadphase.hpp):
// when a few vertices leave their cached boxes, only their pairs are found again, and the output
// stays element by element the one of a fresh full search (the grid cull without a Verlet list,
// itself checked against brute force in tests/core/response/ccd_test.cpp), in the canonical
// order; over many calls in a row (the dirty primitives pile up), with vertices thrown into the
// far side of a crumple, a vertex escaping again, a common translation, and the proximity stage's
// find(x, x, margin).
#include "core/cloth/synthetic_configurations.hpp"
#include "core/collision/primitive_broadphase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

namespace fixdec {
namespace {

template <class T>
std::vector<T> sorted(std::vector<T> v)
{
    std::sort(v.begin(), v.end());
    return v;
}

Vec3 jitter(std::mt19937_64& g, double scale)
{
    std::uniform_real_distribution<double> d(-scale, scale);
    return {d(g), d(g), d(g)};
}

// Compares bp's output with a fresh full search on the same boxes; returns its pair count.
std::size_t expect_full_search(PrimitiveBroadphase& bp, const std::vector<Triangle>& tris, const Positions& x0,
                               const Positions& x1, double margin, const std::string& what)
{
    const auto n = static_cast<std::uint32_t>(x0.cols());
    bp.find(x0, x1, margin);
    PrimitiveBroadphase fresh(tris, n, PrimitiveCull::grid, false);
    fresh.find(x0, x1, margin);
    EXPECT_EQ(bp.vertex_face(), sorted(fresh.vertex_face())) << what;
    EXPECT_EQ(bp.edge_edge(), sorted(fresh.edge_edge())) << what;
    // The sources still point at the pairs in the kept list, which stays in the canonical order.
    for (std::size_t i = 0; i < bp.vertex_face().size(); ++i)
        EXPECT_EQ(bp.cached_vertex_faces()[bp.vertex_face_source()[i]], bp.vertex_face()[i]) << what;
    for (std::size_t i = 0; i < bp.edge_edge().size(); ++i)
        EXPECT_EQ(bp.cached_edge_edges()[bp.edge_edge_source()[i]], bp.edge_edge()[i]) << what;
    EXPECT_TRUE(std::is_sorted(bp.cached_vertex_faces().begin(), bp.cached_vertex_faces().end())) << what;
    EXPECT_TRUE(std::is_sorted(bp.cached_edge_edges().begin(), bp.cached_edge_edges().end())) << what;
    return fresh.vertex_face().size() + fresh.edge_edge().size();
}

// Each call throws a few vertices onto other vertices of the crumple (far beyond the skin: new
// pairs with primitives far away on the mesh) and jitters the rest a little; every third call
// throws one already thrown again.
void throw_vertices(bool proximity, bool translate)
{
    const SyntheticConfiguration c = crumpled_ball(24, 7);
    const auto tris = grid_triangles(c.grid);
    const auto n = static_cast<std::uint32_t>(c.x.cols());
    const double margin = proximity ? 0.5 * c.thickness : 0.05 * c.h;
    const std::string what = std::string(proximity ? "proximity" : "swept") + (translate ? ", translated" : "");
    PrimitiveBroadphase bp(tris, n, PrimitiveCull::tiles, true, proximity ? 0.5 : 1.0);
    std::mt19937_64 g(11);
    Positions x0 = c.x, x1 = c.x;
    expect_full_search(bp, tris, proximity ? x1 : x0, x1, margin, what + " call 0");
    ASSERT_EQ(bp.rebuilds(), 1u);
    std::vector<std::uint32_t> thrown;
    std::size_t pairs = 0;
    for (int call = 1; call <= 12; ++call) {
        x0 = x1;
        for (std::uint32_t p = 0; p < n; ++p) x1.col(p) += jitter(g, 0.002 * c.h);
        for (int k = 0; k < 2; ++k) {
            const auto p = static_cast<std::uint32_t>(g() % n), q = static_cast<std::uint32_t>(g() % n);
            x1.col(p) = x1.col(q) + jitter(g, 0.3 * c.h);
            thrown.push_back(p);
        }
        if (call % 3 == 0) {  // one thrown before, thrown again
            const std::uint32_t p = thrown[g() % thrown.size()];
            x1.col(p) = x1.col(static_cast<std::uint32_t>(g() % n)) + jitter(g, 0.3 * c.h);
        }
        // A common translation: far beyond the skin for the proximity boxes (points), within it
        // for the swept boxes (it stretches them).
        if (translate) x1.colwise() += (proximity ? 1.0 : 0.05) * Vec3(0.4 * c.h, -0.7 * c.h, 1.1 * c.h);
        pairs = expect_full_search(bp, tris, proximity ? x1 : x0, x1, margin, what + " call " + std::to_string(call));
    }
    EXPECT_GT(pairs, static_cast<std::size_t>(n));  // a real crumple
    // Every call after the first found its pairs again by a partial rebuild, none rebuilt.
    EXPECT_EQ(bp.rebuilds(), 1u) << what;
    EXPECT_EQ(bp.partial_rebuilds(), 12u) << what;
    // Many thrown at once: a rebuild.
    for (std::uint32_t p = 0; p < n; p += 4) x1.col(p) += jitter(g, 3.0 * c.h);
    expect_full_search(bp, tris, proximity ? x1 : x0, x1, margin, what + " many thrown");
    EXPECT_EQ(bp.rebuilds(), 2u) << what;
}

TEST(PrimitivePartialRebuild, ThrownVerticesGiveTheFullSearchsPairs) { throw_vertices(false, false); }
TEST(PrimitivePartialRebuild, ThrownVerticesInAFallingFrameGiveTheFullSearchsPairs) { throw_vertices(false, true); }
TEST(PrimitivePartialRebuild, ProximityBoxesGiveTheFullSearchsPairs) { throw_vertices(true, false); }
TEST(PrimitivePartialRebuild, ProximityBoxesInAFallingFrameGiveTheFullSearchsPairs) { throw_vertices(true, true); }

// The ccd stage's calls with changed flags: a flagged vertex thrown out of its cached box is
// taken in by a partial rebuild (no whole search), and the output holds every pair with a flagged
// vertex that a fresh full search finds, in the canonical order.
TEST(PrimitivePartialRebuild, ChangedVerticesThrownGiveTheFullSearchsPairs)
{
    const SyntheticConfiguration c = crumpled_ball(24, 5);
    const auto tris = grid_triangles(c.grid);
    const auto n = static_cast<std::uint32_t>(c.x.cols());
    const double margin = 0.05 * c.h;
    PrimitiveBroadphase bp(tris, n, PrimitiveCull::tiles);
    std::mt19937_64 g(21);
    Positions x0 = c.x, x1 = c.x;
    for (std::uint32_t p = 0; p < n; ++p) x1.col(p) += jitter(g, 0.05 * c.h);
    bp.find(x0, x1, margin);
    const auto& edges = bp.edges();
    for (int call = 0; call < 8; ++call) {
        std::vector<std::uint8_t> changed(n, 0);
        for (int k = 0; k < 3; ++k) {
            const auto p = static_cast<std::uint32_t>(g() % n);
            changed[p] = 1;
            x1.col(p) = x1.col(static_cast<std::uint32_t>(g() % n)) + jitter(g, 0.3 * c.h);
        }
        bp.find(x0, x1, margin, &changed);
        PrimitiveBroadphase fresh(tris, n, PrimitiveCull::grid, false);
        fresh.find(x0, x1, margin);
        const auto touches = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d, std::uint32_t e) {
            return changed[a] || changed[b] || changed[d] || changed[e];
        };
        std::vector<VertexFaceCandidate> want_vf, got_vf;
        std::vector<EdgeEdgeCandidate> want_ee, got_ee;
        for (const auto& q : sorted(fresh.vertex_face()))
            if (touches(q.v, tris[q.f][0], tris[q.f][1], tris[q.f][2])) want_vf.push_back(q);
        for (const auto& q : bp.vertex_face())
            if (touches(q.v, tris[q.f][0], tris[q.f][1], tris[q.f][2])) got_vf.push_back(q);
        for (const auto& q : sorted(fresh.edge_edge()))
            if (touches(edges[q.e0].a, edges[q.e0].b, edges[q.e1].a, edges[q.e1].b)) want_ee.push_back(q);
        for (const auto& q : bp.edge_edge())
            if (touches(edges[q.e0].a, edges[q.e0].b, edges[q.e1].a, edges[q.e1].b)) got_ee.push_back(q);
        EXPECT_EQ(got_vf, want_vf) << "call " << call;
        EXPECT_EQ(got_ee, want_ee) << "call " << call;
        EXPECT_FALSE(want_vf.empty()) << "call " << call;
        for (std::size_t i = 0; i < bp.vertex_face().size(); ++i)
            EXPECT_EQ(bp.cached_vertex_faces()[bp.vertex_face_source()[i]], bp.vertex_face()[i]);
        for (std::size_t i = 0; i < bp.edge_edge().size(); ++i)
            EXPECT_EQ(bp.cached_edge_edges()[bp.edge_edge_source()[i]], bp.edge_edge()[i]);
        // Only the pairs with a flagged vertex were filtered: far fewer than the whole output.
        EXPECT_LT(bp.vertex_face().size(), fresh.vertex_face().size()) << "call " << call;
    }
    EXPECT_EQ(bp.rebuilds(), 1u);
    EXPECT_EQ(bp.partial_rebuilds(), 8u);
}

// A vertex flung far (its boxes span more cells than a grid bins): the partial rebuild still
// gives the full search's pairs; then a NaN (the mean is NaN: rebuilds) and a NaN in x0 alone
// (a NaN box overlaps nothing).
TEST(PrimitivePartialRebuild, FlungAndNonFiniteVertices)
{
    const SyntheticConfiguration c = crumpled_ball(16, 3);
    const auto tris = grid_triangles(c.grid);
    const auto n = static_cast<std::uint32_t>(c.x.cols());
    const double margin = 0.05 * c.h;
    PrimitiveBroadphase bp(tris, n, PrimitiveCull::tiles);
    Positions x0 = c.x, x1 = c.x;
    expect_full_search(bp, tris, x0, x1, margin, "start");
    x1.col(5) += Vec3(20.0 * c.h, -12.0 * c.h, 15.0 * c.h);
    expect_full_search(bp, tris, x0, x1, margin, "flung");
    x0 = x1;
    expect_full_search(bp, tris, x0, x1, margin, "flung, still");
    EXPECT_EQ(bp.rebuilds(), 1u);
    EXPECT_EQ(bp.partial_rebuilds(), 1u);
    x0 = x1;
    x1.col(9) = Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    expect_full_search(bp, tris, x0, x1, margin, "NaN");
    x0 = x1;
    x1.col(9) = x1.col(100);
    expect_full_search(bp, tris, x0, x1, margin, "NaN in x0");  // rebuilds (the last rebuild's mean was NaN)
    // The NaN box lies in no cached box: a partial rebuild for it alone, at every call.
    const auto rebuilds = bp.rebuilds(), partial = bp.partial_rebuilds();
    x1.col(30) = x1.col(200);
    expect_full_search(bp, tris, x0, x1, margin, "NaN in x0, a vertex thrown");
    expect_full_search(bp, tris, x0, x1, margin, "NaN in x0, again");
    EXPECT_EQ(bp.rebuilds(), rebuilds);
    EXPECT_EQ(bp.partial_rebuilds(), partial + 2);
}

}  // namespace
}  // namespace fixdec
