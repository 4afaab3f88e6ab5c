#include "oracle/proximity.hpp"

#include "oracle/mesh_io/mesh.hpp"
#include "support/data_dir.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace fixdec::oracle {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

const double below = 1.0 - std::ldexp(1.0, -40);
const double above = 1.0 + std::ldexp(1.0, -40);

// A horizontal triangle and, well above it, a second one with one vertex lowered to height d
// over the first one's interior.
ProximityResult vertex_over_face(double d, double r)
{
    Positions V(3, 6);
    V.col(0) = Vec3(0, 0, 0);
    V.col(1) = Vec3(1, 0, 0);
    V.col(2) = Vec3(0, 1, 0);
    V.col(3) = Vec3(0.25, 0.25, d);
    V.col(4) = Vec3(0.25, 5, 5);
    V.col(5) = Vec3(5, 0.25, 5);
    return find_proximity_pairs(V, {{0, 1, 2}, {3, 4, 5}}, r);
}

// Two triangles whose edges 0-1 and 3-4 cross, d apart, with everything else far.
ProximityResult edge_over_edge(double d, double r)
{
    Positions V(3, 6);
    V.col(0) = Vec3(-1, 0, 0);
    V.col(1) = Vec3(1, 0, 0);
    V.col(2) = Vec3(0, 0, -3);
    V.col(3) = Vec3(0, -1, d);
    V.col(4) = Vec3(0, 1, d);
    V.col(5) = Vec3(0, 0, 3);
    return find_proximity_pairs(V, {{0, 1, 2}, {3, 4, 5}}, r);
}

TEST(Proximity, VertexTriangleThresholdBothWays)
{
    const double r = 0.01;
    EXPECT_EQ(vertex_over_face(r * below, r).vertex_triangle, 1u);
    EXPECT_EQ(vertex_over_face(r * above, r).vertex_triangle, 0u);
    EXPECT_EQ(vertex_over_face(r, r).vertex_triangle, 0u);  // strictly closer only
    const ProximityResult hit = vertex_over_face(r * below, r);
    ASSERT_EQ(hit.first.size(), 1u);
    EXPECT_EQ(hit.first[0].vertices, (std::array<std::uint32_t, 4>{3, 0, 1, 2}));
    EXPECT_EQ(hit.first[0].triangle, 0u);
    EXPECT_NEAR(hit.first[0].distance, r, 1e-12);  // a double approximation, for the log
}

// A vertex straight above a triangle's corner: the point-pair shortcut (decided in double below
// r^2 (1 - 2^-40)) and the exact stages agree at the threshold: exactly r is not closer, one ulp
// less is (the exact stage decides), 2^-40 less is (the shortcut decides).
TEST(Proximity, VertexOverACornerThresholdBothWays)
{
    const double r = 0.01;
    auto over_corner = [&](double d) {
        Positions V(3, 6);
        V.col(0) = Vec3(0, 0, 0);
        V.col(1) = Vec3(1, 0, 0);
        V.col(2) = Vec3(0, 1, 0);
        V.col(3) = Vec3(0, 0, d);
        V.col(4) = Vec3(-3, -3, 5);
        V.col(5) = Vec3(-3, 3, 5);
        const ProximityResult res = find_proximity_pairs(V, {{0, 1, 2}, {3, 4, 5}}, r);
        int hits = 0;
        for (const ProximityRecord& rec : res.first)
            if (!rec.edge_edge && rec.vertices[0] == 3 && rec.triangle == 0) ++hits;
        return hits;
    };
    EXPECT_EQ(over_corner(r), 0);
    EXPECT_EQ(over_corner(std::nextafter(r, 0.0)), 1);
    EXPECT_EQ(over_corner(r * below), 1);
    EXPECT_EQ(over_corner(r * above), 0);
}

TEST(Proximity, EdgeEdgeThresholdBothWays)
{
    const double r = 0.01;
    const ProximityResult hit = edge_over_edge(r * below, r);
    EXPECT_EQ(hit.edge_edge, 1u);
    ASSERT_EQ(hit.first.size(), 1u);
    EXPECT_TRUE(hit.first[0].edge_edge);
    EXPECT_EQ(hit.first[0].vertices, (std::array<std::uint32_t, 4>{0, 1, 3, 4}));
    EXPECT_EQ(edge_over_edge(r * above, r).edge_edge, 0u);
    EXPECT_EQ(edge_over_edge(r * below, r).vertex_triangle, 0u);
}

TEST(Proximity, IncidentPairsAreNotProximity)
{
    // A flat 3 x 3 sheet with spacing 1 and r = 0.7: the closest non-incident vertex-triangle
    // pair is a vertex and the far side of a diagonal, 1/sqrt(2) > 0.7 away.
    Positions V(3, 9);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) V.col(3 * j + i) = Vec3(i, j, 0);
    std::vector<Triangle> F;
    for (std::uint32_t j = 0; j < 2; ++j)
        for (std::uint32_t i = 0; i < 2; ++i) {
            const std::uint32_t a = 3 * j + i;
            F.push_back({a, a + 1, a + 4});
            F.push_back({a, a + 4, a + 3});
        }
    EXPECT_EQ(find_proximity_pairs(V, F, 0.7).total(), 0u);
    EXPECT_GT(find_proximity_pairs(V, F, 0.71).vertex_triangle, 0u);
}

// Independent reference: every vertex-triangle and edge-edge pair with Epeck exact distances.
TEST(Proximity, MatchesAllPairsEpeckReference)
{
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Positions V(3, 60);
    for (int i = 0; i < 60; ++i) V.col(i) = Vec3(u(rng), u(rng), u(rng));
    std::vector<Triangle> F;
    for (std::uint32_t t = 0; t < 40; ++t) F.push_back({t, t + 10, t + 20});
    const double r = 0.12;
    auto P = [&](std::uint32_t i) { return EK::Point_3(V(0, i), V(1, i), V(2, i)); };
    const EK::FT r2 = EK::FT(r) * EK::FT(r);

    std::uint64_t vt = 0, ee = 0;
    std::set<std::uint32_t> used;
    for (const Triangle& t : F) used.insert(t.begin(), t.end());
    for (std::uint32_t v : used)
        for (const Triangle& t : F)
            if (v != t[0] && v != t[1] && v != t[2] &&
                CGAL::squared_distance(P(v), EK::Triangle_3(P(t[0]), P(t[1]), P(t[2]))) < r2)
                ++vt;
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const Triangle& t : F)
        for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
    const std::vector<std::pair<std::uint32_t, std::uint32_t>> E(edges.begin(), edges.end());
    for (std::size_t i = 0; i < E.size(); ++i)
        for (std::size_t j = i + 1; j < E.size(); ++j) {
            const auto [a, b] = E[i];
            const auto [c, d] = E[j];
            if (a == c || a == d || b == c || b == d) continue;
            if (CGAL::squared_distance(EK::Segment_3(P(a), P(b)), EK::Segment_3(P(c), P(d))) < r2) ++ee;
        }
    const ProximityResult got = find_proximity_pairs(V, F, r);
    EXPECT_EQ(got.vertex_triangle, vt);
    EXPECT_EQ(got.edge_edge, ee);
    EXPECT_GT(vt, 0u);
    EXPECT_GT(ee, 0u);
}

TEST(Proximity, OracleLogsAtMostOneHundredPerFrame)
{
    // Two parallel 12 x 12 sheets 0.05 apart (spacing 1, r = 0.1): hundreds of pairs.
    const int n = 12;
    Positions V(3, 2 * n * n);
    std::vector<Triangle> F;
    for (int s = 0; s < 2; ++s) {
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) V.col(s * n * n + j * n + i) = Vec3(i, j, 0.05 * s);
        for (int j = 0; j + 1 < n; ++j)
            for (int i = 0; i + 1 < n; ++i) {
                const auto a = static_cast<std::uint32_t>(s * n * n + j * n + i);
                F.push_back({a, a + 1, a + n + 1});
                F.push_back({a, a + n + 1, a + n});
            }
    }
    FrameInput in;
    in.frame = 3;
    in.x = &V;
    in.triangles = &F;
    in.thickness = 0.1;
    FrameVerdict v;
    make_oracle("proximity")->check(in, v);
    EXPECT_GT(v.proximity_pairs, 100u);
    ASSERT_EQ(v.discrepancies.size(), 100u);
    for (const Discrepancy& d : v.discrepancies) {
        EXPECT_EQ(d.kind, DiscrepancyKind::proximity);
        EXPECT_EQ(d.frame, 3);
        EXPECT_LT(d.distance, 0.1);
        EXPECT_EQ(d.coordinates.size(), 4u);
    }
}

TEST(Proximity, BadThickness)
{
    Positions V = Positions::Zero(3, 3);
    EXPECT_THROW(find_proximity_pairs(V, {{0, 1, 2}}, -1.0), InputError);
    EXPECT_THROW(find_proximity_pairs(V, {{0, 1, 2}}, std::nan("")), InputError);
    EXPECT_THROW(find_proximity_pairs(V, {{0, 1, 3}}, 0.1), InputError);
}

TEST(ProximityData, FlatClothsHaveNoPairsBelowHalfTheirSpacing)
{
    FIXDEC_REQUIRE_DATA();
    // square21.obj: a flat sheet; a tiny thickness finds nothing, a thickness beyond the grid
    // spacing finds pairs (so the check can fail).
    const Mesh m = read_mesh(test::data_dir() / "codim_ipc_cloth/square21.obj");
    double shortest = 1e300;
    for (const Triangle& t : m.F)
        for (int k = 0; k < 3; ++k) shortest = std::min(shortest, (m.V.col(t[k]) - m.V.col(t[(k + 1) % 3])).norm());
    EXPECT_EQ(find_proximity_pairs(m.V, m.F, 0.25 * shortest).total(), 0u);
    EXPECT_GT(find_proximity_pairs(m.V, m.F, 1.5 * shortest).total(), 0u);
}

}  // namespace
}  // namespace fixdec::oracle
