// The FixDeC tile cull of the primitive broad phase (PrimitiveCull::tiles) against the grid cull
// (PrimitiveCull::grid, itself checked against brute force in tests/core/response/ccd_test.cpp):
// element by element the same pairs, the tiles' already in the canonical order, on crumpled and
// accordion frames and on degenerate inputs, over calls that rebuild and calls that reuse.
#include "core/cloth/synthetic_configurations.hpp"
#include "core/collision/details/box_lanes.hpp"
#include "core/collision/primitive_broadphase.hpp"
#include "core/collision/swept_ccd.hpp"
#include "core/response/proximity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

// Runs both culls on the same calls; returns the pairs of the last call.
std::size_t expect_same_pairs(const std::vector<Triangle>& tris, const std::vector<Positions>& x, double margin,
                              const std::string& what)
{
    const auto n = static_cast<std::uint32_t>(x.front().cols());
    PrimitiveBroadphase grid(tris, n, PrimitiveCull::grid), tiles(tris, n, PrimitiveCull::tiles);
    std::size_t last = 0;
    for (std::size_t k = 0; k + 1 < x.size(); ++k) {
        grid.find(x[k], x[k + 1], margin);
        tiles.find(x[k], x[k + 1], margin);
        // The tiles' output is compared unsorted: it must already be in the canonical order.
        EXPECT_EQ(tiles.vertex_face(), sorted(grid.vertex_face())) << what << " call " << k;
        EXPECT_EQ(tiles.edge_edge(), sorted(grid.edge_edge())) << what << " call " << k;
        last = tiles.vertex_face().size() + tiles.edge_edge().size();
    }
    EXPECT_EQ(tiles.rebuilds(), grid.rebuilds()) << what;
    return last;
}

// x, then small seeded moves of it (the later calls reuse the list), then one large move (a
// rebuild).
std::vector<Positions> motion(const Positions& x, double step, std::uint64_t seed)
{
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> d(-step, step);
    std::vector<Positions> out{x};
    for (int k = 0; k < 4; ++k) {
        Positions y = out.back();
        for (Eigen::Index p = 0; p < y.cols(); ++p)
            for (int c = 0; c < 3; ++c) y(c, p) += (k == 3 ? 20.0 : 1.0) * d(g);
        out.push_back(y);
    }
    return out;
}

TEST(PrimitiveTiles, SamePairsAsTheGridOnCrumpledBalls)
{
    for (const int n : {16, 40}) {
        const SyntheticConfiguration c = crumpled_ball(n, 1);
        const std::size_t pairs = expect_same_pairs(grid_triangles(c.grid), motion(c.x, 0.02 * c.h, 3), c.thickness,
                                                    "crumpled " + std::to_string(n));
        EXPECT_GT(pairs, static_cast<std::size_t>(n * n));  // a real crumple: pairs beyond the mesh's own
    }
}

TEST(PrimitiveTiles, SamePairsAsTheGridOnAccordionFolds)
{
    for (const int n : {16, 48}) {
        const SyntheticConfiguration c = accordion_fold(n);
        const std::size_t pairs = expect_same_pairs(grid_triangles(c.grid), motion(c.x, 0.02 * c.h, 4), c.thickness,
                                                    "accordion " + std::to_string(n));
        EXPECT_GT(pairs, static_cast<std::size_t>(n * n));
    }
}

// A margin of zero: the proximity stage's find(x1, x1, h) with the boxes of single points grown by
// the rounding allowance alone, where touching boxes decide.
TEST(PrimitiveTiles, SamePairsAsTheGridWithAZeroMargin)
{
    const SyntheticConfiguration c = accordion_fold(20, 4, 0.0001);
    expect_same_pairs(grid_triangles(c.grid), {c.x, c.x}, 0.0, "zero margin");
}

TEST(PrimitiveTiles, SamePairsAsTheGridOnDegenerateInputs)
{
    const SyntheticConfiguration base = crumpled_ball(12, 2);
    const GridTopology& g = base.grid;
    const std::vector<Triangle> tris = grid_triangles(g);
    const double m = base.thickness;
    {  // zero-length edges and zero-area triangles: a column collapsed onto its neighbour, a row
        // collapsed onto a line
        Positions x = base.x;
        for (int j = 0; j < g.ny; ++j) x.col(g.index(5, j)) = x.col(g.index(4, j));
        for (int i = 0; i < g.nx; ++i) x.col(g.index(i, 7)) = Vec3(0.001 * i, 0.0, 0.0);
        expect_same_pairs(tris, motion(x, 0.02 * base.h, 5), m, "collapsed");
    }
    {  // every particle coincident
        Positions x = Positions::Zero(3, base.x.cols());
        x.colwise() += Vec3(0.3, -0.2, 0.1);
        EXPECT_GT(expect_same_pairs(tris, {x, x}, m, "coincident"), 0u);
        EXPECT_GT(expect_same_pairs(tris, {x, x}, 0.0, "coincident, margin 0"), 0u);
    }
    {  // triangles with a repeated vertex, and vertices in no triangle at all
        std::vector<Triangle> t = tris;
        t[3] = {t[3][0], t[3][0], t[3][1]};
        t[10] = {t[10][2], t[10][2], t[10][2]};
        const auto extra = static_cast<Eigen::Index>(40);
        Positions x(3, base.x.cols() + extra);
        x.leftCols(base.x.cols()) = base.x;
        for (Eigen::Index p = 0; p < extra; ++p) x.col(base.x.cols() + p) = base.x.col(p * 3);
        expect_same_pairs(t, motion(x, 0.02 * base.h, 6), m, "repeated and loose vertices");
    }
    {  // far from the origin, a flung vertex, a huge coordinate, NaN and infinity
        Positions far = base.x;
        far.colwise() += Vec3(1e7, -3e6, 5e5);
        expect_same_pairs(tris, motion(far, 0.02 * base.h, 7), m, "far");
        Positions x = base.x;
        x.col(17) += Vec3(1e3, 0.0, 0.0);
        x.col(30) = Vec3(1e300, -1e300, 1e300);
        expect_same_pairs(tris, {base.x, x}, m, "flung");
        x.col(40) = Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
        x.col(41) = Vec3(0.0, std::numeric_limits<double>::infinity(), 0.0);
        EXPECT_GT(expect_same_pairs(tris, {base.x, x}, m, "non-finite"), 0u);
    }
    {  // no triangles, one triangle
        Positions x = base.x.leftCols(3);
        expect_same_pairs({}, {x, x}, m, "no triangles");
        expect_same_pairs({{0, 1, 2}}, {x, x}, m, "one triangle");
    }
}

// BoxLanes::overlap_bits: the SSE2 twin gives the scalar one's bits, which are the float test's,
// on random boxes with ties, NaN and infinite bounds, for runs of every length from every offset
// (the padding lanes of the last group of four masked off).
TEST(PrimitiveTiles, BoxLaneBitsAreTheFloatTest)
{
    using primitive_details::BoxLanes;
    using primitive_details::FloatBox;
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> grid(0, 6);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const auto random_box = [&] {
        FloatBox b;
        for (int k = 0; k < 3; ++k) {
            const float a = 0.5f * static_cast<float>(grid(rng)), c = 0.5f * static_cast<float>(grid(rng));
            b.lo[k] = std::min(a, c);
            b.hi[k] = std::max(a, c);
        }
        const int odd = grid(rng);
        if (odd == 0) b.lo[grid(rng) % 3] = nan;
        if (odd == 1) b.hi[grid(rng) % 3] = inf;
        return b;
    };
    BoxLanes lanes;
    lanes.reserve(150);
    for (std::uint32_t i = 0; i < 150; ++i) lanes.push(random_box(), i);
    std::uint64_t scalar[3];
    std::size_t hits = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const FloatBox q = random_box();
        for (std::size_t begin = 0; begin < 150; begin += 7)
            for (std::size_t end = begin; end <= 150; end += 13) {
                lanes.overlap_bits_scalar(q, begin, end, scalar);
                for (std::size_t k = 0; begin + k < end; ++k) {
                    const FloatBox b = lanes.box(begin + k);
                    bool o = true;
                    for (int a = 0; a < 3; ++a) o = o && b.lo[a] <= q.hi[a] && q.lo[a] <= b.hi[a];
                    ASSERT_EQ(((scalar[k / 64] >> (k % 64)) & 1) != 0, o) << begin << " " << k;
                    hits += o ? 1 : 0;
                }
                for (std::size_t k = end - begin; k < 64 * ((end - begin + 63) / 64); ++k)
                    ASSERT_EQ((scalar[k / 64] >> (k % 64)) & 1, 0u);  // nothing past the run
#if defined(__SSE2__)
                std::uint64_t simd[3] = {~std::uint64_t{0}, ~std::uint64_t{0}, ~std::uint64_t{0}};
                lanes.overlap_bits_sse2(q, begin, end, simd);
                for (std::size_t w = 0; w < (end - begin + 63) / 64; ++w)
                    ASSERT_EQ(simd[w], scalar[w]) << begin << " " << end << " word " << w;
#endif
            }
    }
    EXPECT_GT(hits, 1000u);
}

// The tile cull tests boxes in floats first and decides in doubles the pairs that pass: a vertex
// box and a triangle box 1e-12 apart in x, the same float, are no pair (the grid's doubles), and
// the same boxes touching exactly are one. Each tile reaches past the other's member (so both pass
// the other tile's box and sphere, and only the member test decides).
TEST(PrimitiveTiles, FloatBoxesThatTieAreDecidedInDoubles)
{
    for (const double gap : {1e-12, 0.0}) {
        Positions x(3, 7);
        x.col(0) = Vec3(0.1, 0.1, 0.1);  // the vertex
        x.col(1) = Vec3(0.3, 5.0, 0.1);  // (so the vertex's tile reaches past the triangle's lowest x)
        x.col(2) = Vec3(0.0, 0.2, 0.1);
        x.col(3) = Vec3(0.1 + gap, 0.0, 0.0);  // the triangle's lowest x
        x.col(4) = Vec3(0.2, 0.0, 1.0);
        x.col(5) = Vec3(0.2, 1.0, 0.0);
        x.col(6) = Vec3(0.05, 0.1, 2.0);  // its neighbour's far corner
        ASSERT_EQ(static_cast<float>(x(0, 0)), static_cast<float>(x(0, 3)));
        const std::vector<Triangle> tris = {{0, 1, 2}, {3, 4, 5}, {3, 5, 6}};
        PrimitiveBroadphase tiles(tris, 7, PrimitiveCull::tiles, false);  // the cull alone: no Verlet skin
        tiles.find(x, x, 0.0);
        const auto& vf = tiles.vertex_face();
        EXPECT_EQ(std::count(vf.begin(), vf.end(), VertexFaceCandidate{0, 1}), gap == 0.0 ? 1 : 0) << "gap " << gap;
        EXPECT_EQ(std::count(vf.begin(), vf.end(), VertexFaceCandidate{0, 2}), 1) << "gap " << gap;
        expect_same_pairs(tris, {x, x}, 0.0, "gap " + std::to_string(gap));
    }
}

// Two one-triangle tiles (disconnected triangles are tiles of their own) whose boxes are equal
// cubes meeting corner to corner on their diagonal: the spheres touch exactly (|ca - cb| =
// Ra + Rb) and the touching vertex box reaches the other tile's sphere at exactly its radius, so a
// cull with a sphere any smaller loses the pair.
TEST(PrimitiveTiles, KeepsAPairWhoseTileSpheresJustTouch)
{
    const double m = 0.125, shift = 1.0 + 2.0 * m;
    const std::vector<Triangle> tris{{0, 1, 2}, {3, 4, 5}};
    Positions x(3, 6);
    x.col(0) = Vec3(0, 0, 0);
    x.col(1) = Vec3(1, 1, 0);
    x.col(2) = Vec3(1, 0, 1);
    for (int p = 0; p < 3; ++p) x.col(3 + p) = x.col(p) + Vec3::Constant(shift);
    for (const double scale : {1.0, 1e-6, 1e6}) {
        const Positions y = scale * x;
        expect_same_pairs(tris, {y, y}, scale * m, "touching spheres");
        PrimitiveBroadphase tiles(tris, 6, PrimitiveCull::tiles, false);
        tiles.find(y, y, scale * m);
        const auto& vf = tiles.vertex_face();
        EXPECT_NE(std::find(vf.begin(), vf.end(), VertexFaceCandidate{3, 0}), vf.end()) << scale;
    }
    // The same cubes meeting at the origin with a margin of zero: no rounding allowance (it is
    // 4e-16 |x|), so the boxes touch exactly, at a single point (a vertex of each triangle there).
    Positions z(3, 6);
    z.col(0) = Vec3(-1, -1, 0);
    z.col(1) = Vec3(0, 0, 0);
    z.col(2) = Vec3(0, -1, -1);
    z.col(3) = Vec3(0, 0, 0);
    z.col(4) = Vec3(1, 1, 0);
    z.col(5) = Vec3(1, 0, 1);
    expect_same_pairs(tris, {z, z}, 0.0, "touching at the origin");
    PrimitiveBroadphase tiles(tris, 6, PrimitiveCull::tiles, false);
    tiles.find(z, z, 0.0);
    const auto& vf = tiles.vertex_face();
    EXPECT_NE(std::find(vf.begin(), vf.end(), VertexFaceCandidate{3, 0}), vf.end());
    EXPECT_NE(std::find(vf.begin(), vf.end(), VertexFaceCandidate{1, 1}), vf.end());
}

// The proximity stage's boxes (margin kProximityBoxMargin x h) keep every vertex-face and
// edge-edge pair closer than the thickness h (brute force over all pairs), on a crumpled ball
// and an accordion fold.
TEST(PrimitiveTiles, ProximityMarginKeepsEveryPairCloserThanTheThickness)
{
    for (const SyntheticConfiguration& c : {crumpled_ball(14, 1), accordion_fold(14, 4)}) {
        const std::vector<Triangle> tris = grid_triangles(c.grid);
        const auto n = static_cast<std::uint32_t>(c.x.cols());
        const double h = c.thickness;
        PrimitiveBroadphase bp(tris, n, PrimitiveCull::tiles);
        bp.find(c.x, c.x, kProximityBoxMargin * h);
        const auto& vf = bp.vertex_face();
        const auto& ee = bp.edge_edge();
        const auto& edges = bp.edges();
        std::size_t close = 0, missed = 0;
        PairCorners k;
        for (std::uint32_t v = 0; v < n; ++v)
            for (std::uint32_t f = 0; f < tris.size(); ++f) {
                const Triangle& t = tris[f];
                if (t[0] == v || t[1] == v || t[2] == v) continue;
                k = {c.x.col(v), c.x.col(t[0]), c.x.col(t[1]), c.x.col(t[2])};
                if (!(closest_points(PrimitivePair::vertex_face, k).dist < h)) continue;
                ++close;
                missed += !std::binary_search(vf.begin(), vf.end(), VertexFaceCandidate{v, f});
            }
        for (std::uint32_t i = 0; i < edges.size(); ++i)
            for (std::uint32_t j = i + 1; j < edges.size(); ++j) {
                const Edge p = edges[i], q = edges[j];
                if (p.a == q.a || p.a == q.b || p.b == q.a || p.b == q.b) continue;
                k = {c.x.col(p.a), c.x.col(p.b), c.x.col(q.a), c.x.col(q.b)};
                if (!(closest_points(PrimitivePair::edge_edge, k).dist < h)) continue;
                ++close;
                missed += !std::binary_search(ee.begin(), ee.end(), EdgeEdgeCandidate{i, j});
            }
        EXPECT_GT(close, static_cast<std::size_t>(n)) << c.name;
        EXPECT_EQ(missed, 0u) << c.name << ": " << close << " pairs closer than h";
    }
}

// The cull is a cull: on the crumpled frame it compares far fewer box pairs than the vertex
// count times the triangle count, and fewer than the grid does.
TEST(PrimitiveTiles, TestsFewerBoxPairsThanTheGrid)
{
    const SyntheticConfiguration c = crumpled_ball(48, 1);
    const std::vector<Triangle> tris = grid_triangles(c.grid);
    const auto n = static_cast<std::uint32_t>(c.x.cols());
    PrimitiveBroadphase grid(tris, n, PrimitiveCull::grid), tiles(tris, n, PrimitiveCull::tiles);
    grid.find(c.x, c.x, c.thickness);
    tiles.find(c.x, c.x, c.thickness);
    ASSERT_GT(tiles.kept_pairs(), 0u);
    EXPECT_EQ(tiles.kept_pairs(), grid.kept_pairs());
    EXPECT_LT(tiles.box_tests(), 20 * tiles.kept_pairs());
    ASSERT_GT(grid.box_tests(), 0u);
    EXPECT_LT(tiles.box_tests(), grid.box_tests());
}

}  // namespace
}  // namespace fixdec
