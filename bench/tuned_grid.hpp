// The tuned reference uniform grid of issue 17: the yardstick `grid` is measured against, kept in
// the bench (it is not a backend). What a careful engineer would write for this contact definition:
// cells of edge r (widened by 2^-20, as the project's grid, so rounding in the cell index never
// puts a contact two cells apart), 32-bit cell keys sorted by a counting or LSD radix sort, the
// particles' positions and grid coordinates gathered in cell order so that each cell is one
// contiguous run, one sweep over the sorted cells that gives each cell its 13 forward neighbours
// as five contiguous runs (its own cell with the next one in z, and four rows of three cells),
// a branch-free pair loop (each pair kept only when a non-neighbour inside the filter bound of
// the narrow test), the exact narrow test of every backend (geometry/exact_distance.hpp), the pairs sorted by
// (i, j) at the end by a counting pass over i and an insertion sort of each (short) run, and no
// allocation once its buffers have grown.
#pragma once

#include "core/cloth/grid_topology.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <vector>

namespace fixdec::bench {

class TunedGrid {
public:
    // Writes into `out` (cleared first) every pair i < j with Chebyshev grid distance above
    // `rings` strictly closer than r, sorted ascending. Requires r in [2^-400, 2^400] and
    // positions in the broad phases' supported range (|coordinate| <= 2^400), and a padded cell
    // box of fewer than 2^32 - 1 cells: throws std::invalid_argument otherwise (a reference for
    // the benchmark's inputs, not a general backend).
    void find(const Positions& x, const GridTopology& grid, int rings, double r, std::vector<ParticlePair>& out);

private:
    void bin(const Positions& x, double r);
    void sort_keys();
    void gather(const Positions& x);
    void sweep(int rings, double r);
    void sort_pairs(std::vector<ParticlePair>& out);

    GridTopology m_grid{-1, -1};
    std::vector<std::int32_t> m_col, m_row;  // per particle id: grid coordinates (topology only)
    std::uint32_t m_dims[3] = {0, 0, 0};     // cells per axis, one padding cell each side
    std::uint32_t m_max_key = 0;
    std::vector<std::uint32_t> m_key, m_key_tmp, m_id, m_id_tmp;  // per particle, then sorted
    std::vector<std::uint32_t> m_bucket;
    std::vector<std::uint32_t> m_cell_key, m_cell_begin;  // occupied cells, then a sentinel
    std::vector<double> m_px, m_py, m_pz;                 // in cell order
    std::vector<std::int32_t> m_pc, m_pr;
    std::vector<std::uint32_t> m_hits;  // per particle: its partners inside the filter bound
    std::vector<ParticlePair> m_found;  // unsorted
    std::vector<std::uint32_t> m_run;   // per particle: start of its run of pairs
};

}  // namespace fixdec::bench
