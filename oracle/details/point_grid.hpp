// The contact oracle's search (contact_ground_truth.hpp): every pair of points whose exact
// distance is strictly less than r, each once, in a uniform grid with one cell per point.
//
// Cells. Points are binned at a quarter of their coordinates (x / 4 is exact unless it is
// subnormal, and the difference of two quarters of finite doubles never overflows), in cells of
// side w >= r / 4 (1 + 2^-20) (and w >= 2^-1000; and at most 2^20 cells per axis, so w grows with
// the points' spread), index floor(fl(fl(x / 4 - lo / 4) * fl(1 / w))) clamped to the grid. Two
// points closer than r differ by less than r / 4 + 2^-1074 in a quarter coordinate, so by less
// than 1 / (1 + 2^-20) + 2^-74 cells before rounding; the subtraction, the inverse and the
// product each err by at most 2^-53 relative (plus 2^-1074 below the normal range) on at most
// 2^20 + 1 cells: under 2^-30 cells for both points together. So their cells differ by at most
// one on every axis (clamping keeps that), and the pair is found from the lower of the two cells
// through one of its 13 forward neighbours (or within one cell).
//
// Sweep. The cells are keyed (x * dims_y + y) * dims_z + z (one padding cell on each side, so a
// neighbour's key never wraps), the points sorted by key (LSD radix sort; within a cell by index)
// and gathered in that order (the bounds in chunks on the pool's threads; from 4,096 points on two
// threads, each half keyed and sorted on its own thread, then merged and gathered in one piece per
// thread), and each occupied cell meets its forward neighbours as five runs of
// contiguous keys: its own cell with the next in z, and four rows of three cells. A pair is kept
// when its squared distance in doubles is not certainly above r^2 (the bound of
// exact_closer_than's filter), keep(i, j) holds and the exact point_point_closer says so.
//
// Threads: the occupied cells are cut at quantiles of the points into tasks (4 per thread), each
// writing its own pairs; the pairs are then put together and sorted in the same parts
// (parallel_sort_concat), so the output is the same for every thread count. Buffers are kept from one call to the next.
#pragma once

#include "core/types.hpp"
#include "oracle/details/worker_pool.hpp"

#include <cstdint>
#include <vector>

namespace fixdec::oracle {

class PointGrid {
public:
    // keep(i, j), i < j: whether the pair may be reported (the caller's neighbour rule), called
    // only for pairs inside the distance filter's bound, concurrently from the pool's threads.
    // Writes every kept pair with exact distance < r, sorted ascending, to `out` (cleared
    // first). Requires finite coordinates and a finite r > 0 (the caller checks both).
    template <class Keep>
    void closer_pairs(const Positions& x, double r, WorkerPool& pool, Keep&& keep, std::vector<ParticlePair>& out);

private:
    struct Entry {
        std::uint64_t key;
        std::uint32_t id;
        bool operator<(const Entry& o) const { return key < o.key; }  // by key only (the merge keeps ties in order)
    };
    using Decide = bool (*)(const void* keep, std::uint32_t i, std::uint32_t j);
    void bin(const Positions& x, double r, WorkerPool& pool);
    void sweep(double r, WorkerPool& pool, Decide decide, const void* keep, std::vector<ParticlePair>& out);
    void sweep_cells(std::size_t first, std::size_t last, double r, Decide decide, const void* keep,
                     std::vector<ParticlePair>& found, std::vector<std::uint32_t>& hits) const;

    struct Bounds {
        double lo[3], hi[3];
    };
    std::uint64_t m_dims[3] = {0, 0, 0};
    std::vector<Bounds> m_chunk_bounds;  // per chunk of points: its quarter coordinates' bounds
    std::vector<Entry> m_entries, m_tmp, m_merged;
    std::vector<double> m_px, m_py, m_pz;   // in cell order
    std::vector<std::uint32_t> m_id;        // in cell order
    std::vector<std::uint64_t> m_cell_key;  // occupied cells ascending, then a sentinel
    std::vector<std::uint32_t> m_cell_begin;
    std::vector<std::vector<ParticlePair>> m_found;  // per task
    std::vector<std::vector<std::uint32_t>> m_hits;  // per task
    std::vector<ParticlePair> m_sort_tmp;
};

template <class Keep>
void PointGrid::closer_pairs(const Positions& x, double r, WorkerPool& pool, Keep&& keep,
                             std::vector<ParticlePair>& out)
{
    using K = std::remove_reference_t<Keep>;
    const Decide decide = [](const void* k, std::uint32_t i, std::uint32_t j) {
        return (*static_cast<const K*>(k))(i, j);
    };
    bin(x, r, pool);
    sweep(r, pool, decide, static_cast<const void*>(&keep), out);
}

}  // namespace fixdec::oracle
