#include "oracle/triangle_intersections.hpp"

#include "oracle/adjacency.hpp"
#include "oracle/exact_triangle_test.hpp"

#include "oracle/mesh_io/mesh.hpp"
#include "support/data_dir.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>

namespace fixdec::oracle {
namespace {

Positions cols(std::initializer_list<Vec3> pts)
{
    Positions V(3, static_cast<Eigen::Index>(pts.size()));
    Eigen::Index i = 0;
    for (const Vec3& p : pts) V.col(i++) = p;
    return V;
}

// The verdict must not depend on the order of the two triangles nor on how each lists its
// vertices (rotations and reflections).
bool intersect_all_orders(const Positions& V, const Triangle& a, const Triangle& b)
{
    const bool first = triangles_intersect(V, a, b);
    const Triangle ra{a[1], a[2], a[0]}, fa{a[0], a[2], a[1]};
    const Triangle rb{b[2], b[0], b[1]}, fb{b[1], b[0], b[2]};
    for (const Triangle& x : {a, ra, fa})
        for (const Triangle& y : {b, rb, fb}) {
            EXPECT_EQ(triangles_intersect(V, x, y), first);
            EXPECT_EQ(triangles_intersect(V, y, x), first);
        }
    return first;
}

TEST(TriangleIntersections, SharedEdgeCountsOnlyWhenCoplanarAndOverlapping)
{
    // libigl's find_self_intersections "shared-edge" test (EXTERNAL): the fourth vertex at
    // (-1,0,0) gives a flat sheet (no intersection), at (2,0,0) an overlap (one pair).
    Positions V = cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}});
    const Triangle a{0, 1, 2}, b{0, 2, 3};
    EXPECT_EQ(adjacency_of(a, b), Adjacency::shared_edge);
    EXPECT_FALSE(intersect_all_orders(V, a, b));
    V.col(3) = Vec3(2, 0, 0);
    EXPECT_TRUE(intersect_all_orders(V, a, b));
    // Folded out of the plane: meets only along the shared edge.
    V.col(3) = Vec3(0.3, 0.3, 0.5);
    EXPECT_FALSE(intersect_all_orders(V, a, b));
    // Coplanar, fourth vertex exactly on the shared edge's line: B is degenerate.
    V.col(3) = Vec3(0, 2, 0);
    EXPECT_TRUE(triangle_is_degenerate(V, b));
}

TEST(TriangleIntersections, DuplicatedFaceIntersects)
{
    const Positions V = cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    EXPECT_TRUE(intersect_all_orders(V, {0, 1, 2}, {2, 1, 0}));
    EXPECT_EQ(adjacency_of({0, 1, 2}, {2, 1, 0}), Adjacency::shared_edge);
}

TEST(TriangleIntersections, SharedVertexCountsOnlyBeyondTheVertex)
{
    // A flat fan around vertex 0: only the shared vertex is common.
    Positions V = cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}});
    EXPECT_EQ(adjacency_of({0, 1, 2}, {0, 3, 4}), Adjacency::shared_vertex);
    EXPECT_FALSE(intersect_all_orders(V, {0, 1, 2}, {0, 3, 4}));
    // The second triangle folded through the first one.
    V.col(3) = Vec3(0.3, 0.3, -1);
    V.col(4) = Vec3(0.3, 0.3, 1);
    EXPECT_TRUE(intersect_all_orders(V, {0, 1, 2}, {0, 3, 4}));
    // Its far edge just touching the first triangle's edge 1-2 at one point.
    V.col(3) = Vec3(1, 1, -1);
    V.col(4) = Vec3(0, 0, 1);
    // Edge 3-4 from (1,1,-1) to (0,0,1) passes z = 0 at (0.5,0.5,0), the midpoint of edge 1-2.
    EXPECT_TRUE(intersect_all_orders(V, {0, 1, 2}, {0, 3, 4}));
    // Coplanar, overlapping sectors at the shared vertex.
    V.col(3) = Vec3(1, 1, 0);
    V.col(4) = Vec3(2, 0.5, 0);
    EXPECT_TRUE(intersect_all_orders(V, {0, 1, 2}, {0, 3, 4}));
}

TEST(TriangleIntersections, DisjointPairsTouchingCounts)
{
    Positions V = cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 0}, {0.2, 0.2, 1}, {1, 1, 1}});
    // Vertex 3 lies on the first triangle: touching is intersecting.
    EXPECT_TRUE(intersect_all_orders(V, {0, 1, 2}, {3, 4, 5}));
    EXPECT_TRUE(triangles_touch_exact(V.col(0), V.col(1), V.col(2), V.col(3), V.col(4), V.col(5)));
    EXPECT_TRUE(triangles_touch_exact(V.col(3), V.col(4), V.col(5), V.col(0), V.col(1), V.col(2)));
    V.col(3) = Vec3(0.2, 0.2, 1e-300);
    EXPECT_FALSE(intersect_all_orders(V, {0, 1, 2}, {3, 4, 5}));
    V.col(3) = Vec3(0.2, 0.2, -1e-300);
    EXPECT_TRUE(intersect_all_orders(V, {0, 1, 2}, {3, 4, 5}));
}

// libigl's find_self_intersections "rose" test (EXTERNAL): a fan of nine triangles around the
// apex at the origin whose outer vertices go around the unit circle twice; exactly these nine
// pairs intersect, every one of them sharing the apex.
TEST(TriangleIntersections, LibiglRoseFanGivesExactlyItsNinePairs)
{
    Positions V(3, 10);
    std::vector<Triangle> F;
    for (std::uint32_t i = 0; i < 9; ++i) {
        const double theta = 4.0 * std::numbers::pi * double(i) / 9.0;
        V.col(i) = Vec3(std::cos(theta), std::sin(theta), 1.0);
        F.push_back({9, i, (i + 1) % 9});
    }
    V.col(9) = Vec3(0, 0, 0);
    const TriTriResult r = find_intersecting_triangles(V, F);
    const std::vector<std::pair<std::uint32_t, std::uint32_t>> expected{{0, 4}, {0, 5}, {1, 5}, {1, 6}, {2, 6},
                                                                        {2, 7}, {3, 7}, {3, 8}, {4, 8}};
    EXPECT_EQ(r.pairs, expected);
    EXPECT_EQ(r.by_adjacency.shared_vertex, 9u);
    EXPECT_EQ(r.degenerate_triangles, 0u);
}

// libigl's "extract", "coplanar" and "non-intersecting" tests (EXTERNAL answers).
TEST(TriangleIntersections, LibiglSmallCases)
{
    {
        const Positions V = cols({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 1}, {0, 1, 1}, {0.5, 0.5, -1}});
        const std::vector<Triangle> F{{0, 1, 2}, {0, 2, 3}, {4, 5, 6}};
        const TriTriResult r = find_intersecting_triangles(V, F);
        const std::vector<std::pair<std::uint32_t, std::uint32_t>> expected{{0, 2}, {1, 2}};
        EXPECT_EQ(r.pairs, expected);
    }
    {
        const Positions V = cols({{0.30947001278400399, 0.80785250663757346, 0.47595100104808802},
                                  {0.299046009778976, 0.79801350831985496, 0.47843150794506101},
                                  {0.32418551295995701, 0.79794725775718722, 0.48203899711370451},
                                  {0.30425801128148999, 0.80293300747871421, 0.47719125449657451},
                                  {0.31897351145744302, 0.79302775859832797, 0.48327925056219101},
                                  {0.31376150995492902, 0.78810825943946872, 0.4845195040106775}});
        EXPECT_TRUE(find_intersecting_triangles(V, {{0, 4, 2}, {1, 5, 3}}).pairs.empty());
    }
    {
        const Positions V = cols({{0.39234799146652199, 0.38443601131439198, 0.44744500517845198},
                                  {0.38924700021743752, 0.385637506842613, 0.45762349665164948},
                                  {0.38700349628925301, 0.38789276033639897, 0.45634675025939975},
                                  {0.39079749584197976, 0.38503675907850249, 0.45253425091505073},
                                  {0.38769650459289529, 0.38623825460672351, 0.46271274238824822},
                                  {0.39279749989509577, 0.37299175560474374, 0.45553924888372399}});
        EXPECT_TRUE(find_intersecting_triangles(V, {{0, 3, 2}, {1, 5, 4}}).pairs.empty());
    }
}

// The adjacency rule against an independent exact computation: CGAL's exact intersection
// construction (Epeck). A shared-vertex pair counts iff the intersection is more than that
// vertex; a shared-edge pair iff it is more than that edge.
TEST(TriangleIntersections, AdjacencyRuleMatchesExactIntersectionConstruction)
{
    using EK = CGAL::Exact_predicates_exact_constructions_kernel;
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> g(-2, 2);
    int positives = 0, checked = 0;
    for (int it = 0; it < 4000; ++it) {
        // Small integer coordinates make coplanar, collinear and touching cases frequent.
        Positions V(3, 5);
        for (int i = 0; i < 5; ++i) V.col(i) = Vec3(g(rng), g(rng), it % 3 == 0 ? 0 : g(rng));
        const Triangle a{0, 1, 2};
        const Triangle b = it % 2 ? Triangle{0, 3, 4} : Triangle{0, 1, 3};
        if (triangle_is_degenerate(V, a) || triangle_is_degenerate(V, b)) continue;
        auto P = [&](std::uint32_t i) { return EK::Point_3(V(0, i), V(1, i), V(2, i)); };
        const EK::Triangle_3 ta(P(a[0]), P(a[1]), P(a[2])), tb(P(b[0]), P(b[1]), P(b[2]));
        const auto x = CGAL::intersection(ta, tb);
        ASSERT_TRUE(x);  // they share at least a vertex
        bool beyond = true;
        if (b[1] == 1) {
            // Shared edge 0-1: no more than the edge itself?
            if (const EK::Segment_3* s = boost::get<EK::Segment_3>(&*x))
                beyond =
                    !((s->source() == P(0) && s->target() == P(1)) || (s->source() == P(1) && s->target() == P(0)));
        } else if (const EK::Point_3* p = boost::get<EK::Point_3>(&*x)) {
            // Shared vertex 0: no more than the vertex itself?
            beyond = !(*p == P(0));
        }
        const bool got = intersect_all_orders(V, a, b);
        EXPECT_EQ(got, beyond) << "iteration " << it;
        EXPECT_EQ(adjacency_of(a, b), adjacency_of(b, a));
        positives += got;
        ++checked;
    }
    EXPECT_GT(checked, 1000);
    EXPECT_GT(positives, 100);
}

TEST(TriangleIntersections, BroadPhaseLosesNoPairAgainstAllPairs)
{
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Positions V(3, 240);
    std::vector<Triangle> F;
    for (std::uint32_t t = 0; t < 80; ++t) {
        const Vec3 c(u(rng), u(rng), u(rng));
        for (int k = 0; k < 3; ++k) V.col(3 * t + k) = c + 0.15 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        F.push_back({3 * t, 3 * t + 1, 3 * t + 2});
    }
    // Some shared vertices too.
    for (std::uint32_t t = 0; t + 1 < 80; t += 7) F.push_back({3 * t, 3 * t + 4, 3 * t + 5});
    std::vector<std::pair<std::uint32_t, std::uint32_t>> brute;
    for (std::uint32_t i = 0; i < F.size(); ++i)
        for (std::uint32_t j = i + 1; j < F.size(); ++j)
            if (triangles_intersect(V, F[i], F[j])) brute.emplace_back(i, j);
    const TriTriResult r = find_intersecting_triangles(V, F);
    EXPECT_EQ(r.pairs, brute);
    EXPECT_GT(brute.size(), 10u);
    EXPECT_EQ(r.pairs.size(), r.by_adjacency.disjoint + r.by_adjacency.shared_vertex + r.by_adjacency.shared_edge);
}

TEST(TriangleIntersections, DegenerateTrianglesAreCountedAndJudged)
{
    // Across the triangle (0, 1, 2) in z = 0: a collinear triangle (3, 4, 5) and a repeated-index
    // one (3, 5, 5), both the vertical segment x = y = 0.2, z in [-1, 1], which pierces it; a
    // point-like one far away. The two segments share the edge (3, 5) and lie on one another,
    // reaching nowhere beyond it: not a pair.
    const Positions V =
        cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, -1}, {0.2, 0.2, 0}, {0.2, 0.2, 1}, {3, 3, 3}});
    const std::vector<Triangle> F{{0, 1, 2}, {3, 4, 5}, {3, 5, 5}, {6, 6, 6}};
    const TriTriResult r = find_intersecting_triangles(V, F);
    EXPECT_EQ(r.degenerate_triangles, 3u);
    EXPECT_EQ(r.degenerate, (std::vector<std::uint32_t>{1, 2, 3}));
    EXPECT_EQ(r.pairs, (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 1}, {0, 2}}));
    EXPECT_EQ(r.by_adjacency.disjoint, 2u);
}

// Positions: a 2 x 2 sheet (0, 1, 2, 3) in z = 0 split into (0, 1, 3) and (0, 3, 2), and the
// three vertices 4, 5, 6 of a collapsed triangle.
TriTriResult sheet_and_collapsed(const Vec3& p4, const Vec3& p5, const Vec3& p6)
{
    const Positions V = cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, p4, p5, p6});
    return find_intersecting_triangles(V, {{0, 1, 3}, {0, 3, 2}, {4, 5, 6}});
}

TEST(TriangleIntersections, CollinearTrianglePiercingASheetIsAPenetration)
{
    // All three on the vertical line through (0.7, 0.2), the middle one in the sheet's plane.
    const TriTriResult r = sheet_and_collapsed({0.7, 0.2, -0.5}, {0.7, 0.2, 0.1}, {0.7, 0.2, 0.5});
    EXPECT_EQ(r.degenerate, (std::vector<std::uint32_t>{2}));
    EXPECT_EQ(r.pairs, (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 2}}));
    // Through the sheet's diagonal (0, 3): both of its triangles are pierced.
    const TriTriResult diag = sheet_and_collapsed({0.5, 0.5, 1}, {0.5, 0.5, -1}, {0.5, 0.5, 0.25});
    EXPECT_EQ(diag.pairs, (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 2}, {1, 2}}));
    // Lying flat in the sheet (a collinear triangle along y = 0.2): it touches both triangles.
    EXPECT_EQ(sheet_and_collapsed({0.1, 0.2, 0}, {0.5, 0.2, 0}, {0.9, 0.2, 0}).pairs.size(), 2u);
}

TEST(TriangleIntersections, CollinearTriangleBesideASheetIsNone)
{
    // Vertical, beside the sheet (x = 1 + 2^-40), and above it (z >= 2^-40).
    EXPECT_TRUE(sheet_and_collapsed({1 + std::ldexp(1.0, -40), 0.2, -0.5}, {1 + std::ldexp(1.0, -40), 0.2, 0.1},
                                    {1 + std::ldexp(1.0, -40), 0.2, 0.5})
                    .pairs.empty());
    EXPECT_TRUE(sheet_and_collapsed({0.5, 0.5, std::ldexp(1.0, -40)}, {0.5, 0.5, 1}, {0.5, 0.5, 0.3}).pairs.empty());
    // Lying along y = 0.2 from the sheet's edge x = 1 outward: just below the sheet (z = -0.5),
    // none; in its plane, its end touches the edge, and touching counts as for closed triangles.
    EXPECT_EQ(sheet_and_collapsed({1, 0.2, -0.5}, {1.5, 0.2, -0.5}, {2, 0.2, -0.5}).pairs.size(), 0u);
    EXPECT_EQ(sheet_and_collapsed({1, 0.2, 0}, {1.5, 0.2, 0}, {2, 0.2, 0}).pairs.size(), 1u);
}

TEST(TriangleIntersections, PointTriangleInsideAnotherTriangleIsAPenetration)
{
    // All three vertices at one point inside (0, 1, 3); then just beside it, off the plane.
    const TriTriResult in = sheet_and_collapsed({0.7, 0.2, 0}, {0.7, 0.2, 0}, {0.7, 0.2, 0});
    EXPECT_EQ(in.degenerate, (std::vector<std::uint32_t>{2}));
    EXPECT_EQ(in.pairs, (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 2}}));
    EXPECT_TRUE(sheet_and_collapsed({0.7, 0.2, 1e-300}, {0.7, 0.2, 1e-300}, {0.7, 0.2, 1e-300}).pairs.empty());
}

TEST(TriangleIntersections, CollapsedTriangleSharingAVertexCountsOnlyBeyondIt)
{
    // A collapsed triangle (3, 4, 5) sharing vertex 3 with (0, 1, 3) and (0, 3, 2), pointing
    // straight up from the sheet's corner: it meets the sheet only in vertex 3.
    const auto run = [](const Vec3& p4, const Vec3& p5) {
        const Positions V = cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, p4, p5});
        return find_intersecting_triangles(V, {{0, 1, 3}, {0, 3, 2}, {3, 4, 5}});
    };
    EXPECT_TRUE(run({1, 1, 1}, {1, 1, 2}).pairs.empty());
    // Pointing out of the sheet in its plane: still only vertex 3.
    EXPECT_TRUE(run({1.5, 1.5, 0}, {2, 2, 0}).pairs.empty());
    // Pointing into the sheet along its diagonal: it lies on both triangles beyond vertex 3.
    EXPECT_EQ(run({0.5, 0.5, 0}, {0.7, 0.7, 0}).pairs.size(), 2u);
    // Through the middle of the sheet with vertex 3 in the middle of the segment: beyond too.
    EXPECT_EQ(run({0.5, 0.5, 0}, {1.5, 1.5, 0}).pairs.size(), 2u);
    // Into the interior of (0, 1, 3) only, in its plane.
    EXPECT_EQ(run({0.875, 0.5, 0}, {0.9375, 0.75, 0}).pairs,
              (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 2}}));
}

TEST(TriangleIntersections, CollapsedTrianglesSharingAnEdge)
{
    // (0, 1, 2) collapsed on the x axis, (0, 1, 3) too; u = 0 at x = 0, v = 1 at x = 1.
    const auto run = [](double a, double b) {
        const Positions V = cols({{0, 0, 0}, {1, 0, 0}, {a, 0, 0}, {b, 0, 0}});
        return find_intersecting_triangles(V, {{0, 1, 2}, {0, 1, 3}}).pairs.size();
    };
    EXPECT_EQ(run(2, 3), 1u);    // both beyond v, on one side: they overlap on [1, 2]
    EXPECT_EQ(run(-1, 2), 0u);   // beyond u and beyond v: they meet only on [u, v]
    EXPECT_EQ(run(0.5, 3), 0u);  // one within [u, v]
    // Against a non-degenerate triangle sharing the edge: never beyond it.
    const Positions V = cols({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}});
    EXPECT_TRUE(find_intersecting_triangles(V, {{0, 1, 2}, {0, 1, 3}}).pairs.empty());
}

TEST(TriangleIntersections, BadIndexIsAnInputError)
{
    const Positions V = cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    EXPECT_THROW(find_intersecting_triangles(V, {{0, 1, 3}}), InputError);
}

// --- External answers (shared/data/README.txt) ------------------------------------------------

TriTriResult on_file(const std::string& rel)
{
    const Mesh m = read_mesh(test::data_dir() / rel);
    return find_intersecting_triangles(m.V, m.F);
}

TEST(TriangleIntersectionsData, IpcToolkitTwoCubes)
{
    FIXDEC_REQUIRE_DATA();
    // EXTERNAL: has_intersections == false / true (ipc-toolkit test_ccd.py).
    EXPECT_TRUE(on_file("ipc_toolkit_tests_data/two-cubes-close.ply").pairs.empty());
    EXPECT_TRUE(on_file("ipc_toolkit_tests_data/two-cubes-close.obj").pairs.empty());
    const TriTriResult hit = on_file("ipc_toolkit_tests_data/two-cubes-intersecting.ply");
    EXPECT_GT(hit.pairs.size(), 0u);
    // DERIVED (README: our own CGAL checker): a regression baseline, not an independent answer.
    EXPECT_EQ(hit.pairs.size(), 96u);
    EXPECT_EQ(on_file("ipc_toolkit_tests_data/two-cubes-intersecting.obj").pairs.size(), 96u);
    EXPECT_TRUE(on_file("ipc_toolkit_tests_data/two-cubes-far.ply").pairs.empty());  // DERIVED
    EXPECT_TRUE(on_file("ipc_toolkit_tests_data/cube.ply").pairs.empty());           // DERIVED
}

TEST(TriangleIntersectionsData, IpcToolkitThickCloth)
{
    FIXDEC_REQUIRE_DATA();
    // DERIVED regression baselines: t0 clean, t1 (the penetrating target of the step) 46 pairs.
    EXPECT_TRUE(on_file("ipc_toolkit_tests_data/thick-cloth/t0.ply").pairs.empty());
    EXPECT_EQ(on_file("ipc_toolkit_tests_data/thick-cloth/t1.ply").pairs.size(), 46u);
}

TEST(TriangleIntersectionsData, LibiglCubeAndCubePlusMidHeightTriangle)
{
    FIXDEC_REQUIRE_DATA();
    const Mesh cube = read_mesh(test::data_dir() / "libigl_tests_data/cube.obj");
    // EXTERNAL: find_self_intersections(cube) == false.
    EXPECT_TRUE(find_intersecting_triangles(cube.V, cube.F).pairs.empty());

    // EXTERNAL (libigl find_self_intersections "cube-triangle"): one large triangle at
    // mid-height added to the cube intersects exactly 8 cube faces, 9 unique faces in all, every
    // pair with the added triangle. Built from libigl's formula.
    const Vec3 lo = cube.V.rowwise().minCoeff(), hi = cube.V.rowwise().maxCoeff();
    const Vec3 dims = (hi - lo) * 2;
    const double cz = (lo.z() + hi.z()) / 2;
    Positions V(3, cube.V.cols() + 3);
    V.leftCols(cube.V.cols()) = cube.V;
    const auto n = static_cast<std::uint32_t>(cube.V.cols());
    V.col(n) = Vec3(lo.x() - dims.x(), lo.y() - dims.y(), cz);
    V.col(n + 1) = Vec3(lo.x() - dims.x(), hi.y() + dims.y() * 3, cz);
    V.col(n + 2) = Vec3(hi.x() + dims.x() * 3, hi.y() - dims.y(), cz);
    std::vector<Triangle> F = cube.F;
    F.push_back({n, n + 1, n + 2});
    const TriTriResult r = find_intersecting_triangles(V, F);
    std::set<std::uint32_t> faces;
    for (const auto& [a, b] : r.pairs) {
        faces.insert(a);
        faces.insert(b);
        EXPECT_EQ(b, F.size() - 1);
    }
    EXPECT_EQ(faces.size(), 9u);
    EXPECT_EQ(r.pairs.size(), 8u);
}

TEST(TriangleIntersectionsData, LibiglKnightAlsoAfterUpsampling)
{
    FIXDEC_REQUIRE_DATA();
    Mesh m = read_mesh(test::data_dir() / "libigl_tests_data/decimated-knight.obj");
    // EXTERNAL: no self-intersections, also after one round of igl::upsample (each triangle
    // split into four at its edge midpoints, vertices not moved).
    EXPECT_TRUE(find_intersecting_triangles(m.V, m.F).pairs.empty());
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    std::vector<Vec3> pts;
    for (Eigen::Index i = 0; i < m.V.cols(); ++i) pts.push_back(m.V.col(i));
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        const auto key = std::minmax(a, b);
        auto [it, fresh] = mid.try_emplace({key.first, key.second}, static_cast<std::uint32_t>(pts.size()));
        if (fresh) pts.push_back(0.5 * (pts[a] + pts[b]));
        return it->second;
    };
    std::vector<Triangle> F;
    for (const Triangle& t : m.F) {
        const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
        F.push_back({t[0], ab, ca});
        F.push_back({t[1], bc, ab});
        F.push_back({t[2], ca, bc});
        F.push_back({ab, bc, ca});
    }
    Positions V(3, static_cast<Eigen::Index>(pts.size()));
    for (std::size_t i = 0; i < pts.size(); ++i) V.col(static_cast<Eigen::Index>(i)) = pts[i];
    EXPECT_EQ(F.size(), 4000u);
    EXPECT_TRUE(find_intersecting_triangles(V, F).pairs.empty());
}

TEST(TriangleIntersectionsData, LibiglDerivedBaselines)
{
    FIXDEC_REQUIRE_DATA();
    // DERIVED regression baselines.
    EXPECT_EQ(on_file("libigl_tests_data/cube_with_fold.ply").pairs.size(), 11u);
    EXPECT_EQ(on_file("libigl_tests_data/two-boxes-bad-self-union.ply").pairs.size(), 962u);
    EXPECT_TRUE(on_file("libigl_tests_data/TinyTorus.obj").pairs.empty());
}

TEST(TriangleIntersectionsData, CgalOverlappingAndDegenerate)
{
    FIXDEC_REQUIRE_DATA();
    // EXTERNAL: does_self_intersect == true; the one pair shares edge 0-2 and is coplanar.
    const TriTriResult overlap = on_file("cgal_pmp_test_data/overlapping_triangles.off");
    ASSERT_EQ(overlap.pairs.size(), 1u);
    EXPECT_EQ(overlap.by_adjacency.shared_edge, 1u);
    EXPECT_EQ(overlap.adjacency[0], Adjacency::shared_edge);
    // A single collinear triangle: reported as degenerate, not crashed on; alone, it intersects
    // no other triangle (CGAL's "self-intersecting" for it is the degeneracy, our separate count).
    const TriTriResult deg = on_file("cgal_pmp_test_data/degtri_single.off");
    EXPECT_EQ(deg.degenerate_triangles, 1u);
    EXPECT_TRUE(deg.pairs.empty());
}

TEST(TriangleIntersectionsData, CodimFlatCloths)
{
    FIXDEC_REQUIRE_DATA();
    // DERIVED: 0 pairs; every triangle of a flat sheet is coplanar with its neighbours.
    for (const char* f :
         {"codim_ipc_cloth/square21.obj", "codim_ipc_cloth/card15x7.obj", "codim_ipc_cloth/skirt16x64.obj"}) {
        const TriTriResult r = on_file(f);
        EXPECT_TRUE(r.pairs.empty()) << f;
        EXPECT_EQ(r.degenerate_triangles, 0u) << f;
        EXPECT_GT(r.candidate_pairs, 0u) << f;
    }
}

}  // namespace
}  // namespace fixdec::oracle
