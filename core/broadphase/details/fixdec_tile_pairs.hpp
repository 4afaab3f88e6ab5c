// FixDeC's tile-pair search: the tile pairs whose members may hold a contact.
//
// Tile centres go into a sorted-key uniform grid of cell 2 R_max + r, so overlapping spheres
// (|ca - cb| < Ra + Rb + r) are found among neighbouring cells, not by an all-pairs test; a pair
// must also have overlapping member boxes (each inflated by r / 2, Tile::wlo / whi), which
// rejects most sphere overlaps of flat stacked layers. Tiles with a radius above k * SL_max
// (`big`: bound violations) are tested against every tile instead, so one stretched tile cannot
// coarsen the grid for all others. A tile is paired with itself when it may touch itself and its
// shape has non-neighbour member pairs.
#pragma once

#include "core/broadphase/details/fixdec_tile_layout.hpp"
#include "core/broadphase/sorted_cell_grid.hpp"
#include "core/types.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fixdec::broadphase_backends::fixdec_details {

class TilePairSearch {
public:
    // Room for every tile to overlap all 26 tiles around it and itself, so the pair list does not
    // grow (allocate) while a crumple tightens after warm-up.
    void reserve(std::size_t tiles);

    // The overlapping tile pairs of `layout` (measured at contact distance r): first the pairs
    // a < b (in the grid's cell order, then the big tiles'), then the self pairs ascending.
    void find(const TileLayout& layout, double r)
    {
        prepare(layout, r, 1);
        find_part(layout, r, 0);
        finish(layout, r);
    }
    // The same in `parts` pieces, which find_part may run concurrently (one call per part):
    // prepare (the grid of tile centres), find_part(p) for every p < parts (the cell pairs of
    // the p-th of `parts` ranges of about equal tile counts), then finish (the parts'
    // pairs in part order, which is the cell order of find, then the big tiles' and the self
    // pairs). The same pairs, in the same order, for any number of parts.
    void prepare(const TileLayout& layout, double r, std::size_t parts);
    void find_part(const TileLayout& layout, double r, std::size_t part);
    void finish(const TileLayout& layout, double r);

    const std::vector<ParticlePair>& pairs() const { return m_pairs; }  // tile index pairs (i <= j)
    // Per tile, whether it is in some pair with another tile (a "border" cluster in the stats).
    const std::vector<char>& border() const { return m_border; }

private:
    struct Part {
        std::vector<ParticlePair> pairs;
        std::vector<char> border;
    };
    std::vector<char> m_border;
    std::vector<std::uint32_t> m_normal, m_big;
    SortedCellGrid m_centres;
    std::vector<ParticlePair> m_pairs;
    std::vector<Part> m_parts;
    std::size_t m_part_count = 0;
};

}  // namespace fixdec::broadphase_backends::fixdec_details
