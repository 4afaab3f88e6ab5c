#include "oracle/reference_self_intersections.hpp"

#include "core/cloth/synthetic_configurations.hpp"
#include "oracle/triangle_intersections.hpp"

#include <gtest/gtest.h>

#include <random>

namespace fixdec::oracle {
namespace {

// The oracle (own grid, plane filter, Epick) and the reference (box_self_intersection_d, Epeck)
// must give the same pairs and the same degenerate triangles. Returns the pair count.
std::size_t expect_same(const Positions& V, const std::vector<Triangle>& F, const std::string& what)
{
    const TriTriResult got = find_intersecting_triangles(V, F);
    const ReferenceIntersections ref = reference_self_intersections(V, F);
    EXPECT_EQ(got.pairs, ref.pairs) << what;
    EXPECT_EQ(got.degenerate, ref.degenerate) << what;
    // The workspace overload, reused across calls, gives the same answer again.
    TriTriWorkspace work;
    for (int k = 0; k < 2; ++k) EXPECT_EQ(find_intersecting_triangles(V, F, work).pairs, ref.pairs) << what;
    return ref.pairs.size();
}

Positions cols(std::initializer_list<Vec3> pts)
{
    Positions V(3, static_cast<Eigen::Index>(pts.size()));
    Eigen::Index i = 0;
    for (const Vec3& p : pts) V.col(i++) = p;
    return V;
}

TEST(ReferenceSelfIntersections, CrumpledBallsGiveTheSamePairs)
{
    std::size_t total = 0;
    for (int n : {16, 24, 40})
        for (std::uint64_t seed : {1u, 2u, 7u}) {
            const SyntheticConfiguration c = crumpled_ball(n, seed);
            total += expect_same(c.x, grid_triangles(c.grid),
                                 "crumpled_ball(" + std::to_string(n) + ", " + std::to_string(seed) + ")");
        }
    EXPECT_GT(total, 100u);  // the crumpled cloth does intersect itself
}

TEST(ReferenceSelfIntersections, AccordionFoldGivesTheSamePairs)
{
    for (const double gap : {0.6, 0.05}) {
        const SyntheticConfiguration c = accordion_fold(24, 6, gap);
        expect_same(c.x, grid_triangles(c.grid), "accordion_fold gap " + std::to_string(gap));
    }
}

TEST(ReferenceSelfIntersections, HandMadeAdjacencyCases)
{
    // Shared edge: flat sheet (no pair), coplanar overlap (one), folded (none).
    for (const Vec3& d : {Vec3(-1, 0, 0), Vec3(2, 0, 0), Vec3(0.3, 0.3, 0.5)})
        expect_same(cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, d}), {{0, 1, 2}, {0, 2, 3}}, "shared edge");
    // Shared vertex: flat fan, folded through, far edge touching an edge, coplanar sectors.
    const std::vector<std::pair<Vec3, Vec3>> fans{
        {{-1, 0, 0}, {0, -1, 0}}, {{0.3, 0.3, -1}, {0.3, 0.3, 1}}, {{1, 1, -1}, {0, 0, 1}}, {{1, 1, 0}, {2, 0.5, 0}}};
    std::size_t fan_pairs = 0;
    for (const auto& [p, q] : fans)
        fan_pairs +=
            expect_same(cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, p, q}), {{0, 1, 2}, {0, 3, 4}}, "shared vertex");
    EXPECT_EQ(fan_pairs, 3u);
    // Duplicated face, a vertex touching a face, degenerate triangles across a face.
    EXPECT_EQ(expect_same(cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), {{0, 1, 2}, {2, 1, 0}}, "duplicate"), 1u);
    EXPECT_EQ(expect_same(cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 0}, {0.2, 0.2, 1}, {1, 1, 1}}),
                          {{0, 1, 2}, {3, 4, 5}}, "touching"),
              1u);
    EXPECT_EQ(
        expect_same(cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, -1}, {0.2, 0.2, 0}, {0.2, 0.2, 1}, {3, 3, 3}}),
                    {{0, 1, 2}, {3, 4, 5}, {3, 5, 5}, {6, 6, 6}}, "degenerate"),
        2u);  // both collapsed triangles pierce (0, 1, 2)
    // Just apart / just through by one tiny offset: the filter must not decide these wrongly.
    for (const double z : {1e-300, -1e-300, 1e-17, -1e-17, 0.0})
        expect_same(cols({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, z}, {0.2, 0.2, 1}, {1, 1, 1}}),
                    {{0, 1, 2}, {3, 4, 5}}, "offset " + std::to_string(z));
}

// Soups on a small integer lattice, with shared vertices: coplanar, collinear, touching and
// degenerate configurations everywhere, where a wrong filter bound would show.
TEST(ReferenceSelfIntersections, IntegerLatticeSoups)
{
    std::mt19937 rng(12);
    std::uniform_int_distribution<int> coord(0, 3), vertex(0, 29);
    std::size_t total = 0;
    for (int it = 0; it < 20; ++it) {
        Positions V(3, 30);
        for (int i = 0; i < 30; ++i) V.col(i) = Vec3(coord(rng), coord(rng), it % 4 == 0 ? 1 : coord(rng));
        // Scaled so coordinates are not small integers (rounded differences).
        if (it % 2) V *= 0.1;
        std::vector<Triangle> F;
        for (int t = 0; t < 40; ++t)
            F.push_back({std::uint32_t(vertex(rng)), std::uint32_t(vertex(rng)), std::uint32_t(vertex(rng))});
        total += expect_same(V, F, "soup " + std::to_string(it));
    }
    EXPECT_GT(total, 100u);
}

}  // namespace
}  // namespace fixdec::oracle
