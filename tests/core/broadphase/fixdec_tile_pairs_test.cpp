// FixDeC's tile-pair search alone (core/broadphase/details/fixdec_tile_pairs.hpp) against an
// all-pairs reference of sphere and box overlaps, and the guarantee the pair kernels rest on:
// the tiles of every contact are paired.
#include "broadphase_test_support.hpp"

#include "core/broadphase/details/fixdec_tile_layout.hpp"
#include "core/broadphase/details/fixdec_tile_pairs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace fixdec {
namespace {

using namespace broadphase_backends::fixdec_details;

// Every tile pair a < b whose world boxes overlap and whose spheres overlap within r, then the
// tiles that may touch themselves and have non-neighbour member pairs.
std::vector<ParticlePair> all_pairs_reference(const TileLayout& layout, double r)
{
    std::vector<ParticlePair> want;
    const auto& tiles = layout.tiles();
    for (std::uint32_t a = 0; a < tiles.size(); ++a)
        for (std::uint32_t b = a + 1; b < tiles.size(); ++b) {
            const Tile& ta = tiles[a];
            const Tile& tb = tiles[b];
            bool boxes = true;
            for (int k = 0; k < 3; ++k) boxes = boxes && ta.wlo[k] <= tb.whi[k] && tb.wlo[k] <= ta.whi[k];
            const double reach = (ta.radius + tb.radius + r) * (1.0 + 0x1p-30);
            if (boxes && (ta.c - tb.c).squaredNorm() < reach * reach) want.push_back({a, b});
        }
    for (std::uint32_t t = 0; t < tiles.size(); ++t)
        if (tiles[t].self_test && layout.shape(tiles[t]).has_pairs) want.push_back({t, t});
    return want;
}

struct Case {
    SyntheticConfiguration c;
    int k;
    bool tight;
};

std::vector<Case> cases()
{
    SyntheticConfiguration stretched = crumpled_ball(40, 9);
    stretched.x.col(3 * 40 + 4) = stretched.x.col(35 * 40 + 30) + Vec3(0.1 * stretched.thickness, 0.0, 0.0);
    stretched.name = "stretched";
    return {{crumpled_ball(48, 2), 2, true},
            {crumpled_ball(40, 5), 1, false},
            {accordion_fold(48), 3, true},
            {accordion_fold(37, 5, 0.6), 4, false},
            {flat_sheet(30), 2, true},
            {stretched, 2, false},
            {stretched, 2, true}};
}

TEST(FixdecTilePairs, SearchFindsExactlyTheOverlapsOfAllPairs)
{
    for (const Case& k : cases()) {
        const SyntheticConfiguration& c = k.c;
        const std::string what = c.name + " k=" + std::to_string(k.k) + (k.tight ? " tight" : " fixed");
        TileLayout layout(k.k);
        layout.build(c.grid, c.neighbour_rings);
        const TileScale scale{c.thickness, 1.0 / c.thickness, k.k * c.max_spring_length, k.tight};
        for (std::size_t t = 0; t < layout.size(); ++t) layout.measure(t, c.x, scale);
        TilePairSearch search;
        search.reserve(layout.size());
        search.find(layout, c.thickness);
        std::vector<ParticlePair> got = search.pairs();
        const std::set<ParticlePair> unique(got.begin(), got.end());
        EXPECT_EQ(unique.size(), got.size()) << what << ": a tile pair found twice";
        std::sort(got.begin(), got.end());
        std::vector<ParticlePair> want = all_pairs_reference(layout, c.thickness);
        std::sort(want.begin(), want.end());
        EXPECT_EQ(got, want) << what << ": " << got.size() << " tile pairs found, " << want.size() << " overlap";
        // Border tiles: those paired with another tile.
        std::vector<char> border(layout.size(), 0);
        for (const ParticlePair& p : want)
            if (p.i != p.j) border[p.i] = border[p.j] = 1;
        EXPECT_EQ(search.border(), border) << what;
        if (c.name == "stretched") {
            EXPECT_GT(layout.bound_violations(), 0u) << what;
        }
    }
}

TEST(FixdecTilePairs, TheTilesOfEveryContactArePaired)
{
    std::size_t checked = 0;
    for (const Case& k : cases()) {
        const SyntheticConfiguration& c = k.c;
        const std::string what = c.name + " k=" + std::to_string(k.k);
        TileLayout layout(k.k);
        layout.build(c.grid, c.neighbour_rings);
        const TileScale scale{c.thickness, 1.0 / c.thickness, k.k * c.max_spring_length, k.tight};
        for (std::size_t t = 0; t < layout.size(); ++t) layout.measure(t, c.x, scale);
        TilePairSearch search;
        search.find(layout, c.thickness);
        const std::set<ParticlePair> pairs(search.pairs().begin(), search.pairs().end());
        std::vector<std::uint32_t> tile_of(c.grid.size());
        for (std::uint32_t t = 0; t < layout.size(); ++t)
            for (std::uint32_t u = 0; u < layout.tile(t).count; ++u)
                tile_of[layout.particle(layout.tile(t).slot + u)] = t;
        const auto contacts = test::run_backend(BroadphaseBackend::brute, test::input_of(c)).contacts;
        checked += contacts.size();
        for (const ParticlePair& p : contacts) {
            const ParticlePair tiles = make_pair_canonical(tile_of[p.i], tile_of[p.j]);
            EXPECT_TRUE(pairs.count(tiles))
                << what << ": contact (" << p.i << ", " << p.j << ") in unpaired tiles " << tiles.i << ", " << tiles.j;
        }
    }
    EXPECT_GT(checked, 1000u);
}

// The search in parts (one per thread in the backend) gives find's pairs in find's order and its
// border flags, whatever the number of parts, the parts run in any order.
TEST(FixdecTilePairs, SearchInPartsIsTheWholeSearch)
{
    std::size_t compared = 0;
    for (const Case& k : cases()) {
        const SyntheticConfiguration& c = k.c;
        TileLayout layout(k.k);
        layout.build(c.grid, c.neighbour_rings);
        const TileScale scale{c.thickness, 1.0 / c.thickness, k.k * c.max_spring_length, k.tight};
        for (std::size_t t = 0; t < layout.size(); ++t) layout.measure(t, c.x, scale);
        TilePairSearch whole;
        whole.find(layout, c.thickness);
        compared += whole.pairs().size();
        TilePairSearch split;
        for (std::size_t parts : {1u, 2u, 3u, 7u}) {
            const std::string what = c.name + " k=" + std::to_string(k.k) + ", " + std::to_string(parts) + " parts";
            split.prepare(layout, c.thickness, parts);
            for (std::size_t p = parts; p-- > 0;) split.find_part(layout, c.thickness, p);
            split.finish(layout, c.thickness);
            EXPECT_EQ(split.pairs(), whole.pairs()) << what;
            EXPECT_EQ(split.border(), whole.border()) << what;
        }
    }
    EXPECT_GT(compared, 1000u);
}

}  // namespace
}  // namespace fixdec
