// A uniform grid stored as sorted cell keys (no hash table, no dense array): points are binned
// into cubic cells, sorted by cell key (counting sort when the keys are dense, LSD radix sort
// otherwise), and neighbouring cells are found by sweeping the sorted keys once per forward
// offset. Used by the uniform-grid and DBSCAN backends for particles and by FixDeC for tile
// centres.
#pragma once

#include "core/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace fixdec {

class SortedCellGrid {
public:
    // Cells per axis are clamped to this many; points beyond the last cell share it. Clamping is
    // monotone, so points closer than one cell edge still land in the same or adjacent cells.
    static constexpr std::int64_t kMaxCellsPerAxis = (std::int64_t{1} << 21) - 2;

    // Bins points 0..count-1 (point(k) returns a Vec3) into cells of edge `cell` anchored at
    // `origin` (every point >= origin componentwise) and sorts them by cell. Two points whose
    // coordinates differ by less than cell * (1 - 2^-21) on an axis are at most one cell apart on
    // it: the cell index is computed with relative error below 2^-50 of at most 2^21 cells.
    template <class PointFn>
    void build(std::uint32_t count, const Vec3& origin, double cell, PointFn point);
    // The same with the points' upper corner known (every point <= upper componentwise), which
    // saves the pass that finds it.
    template <class PointFn>
    void build(std::uint32_t count, const Vec3& origin, const Vec3& upper, double cell, PointFn point);

    std::uint32_t cell_count() const { return static_cast<std::uint32_t>(m_cell_key.size()) - 1; }
    // Point ids of cell c: order()[begin(c) .. begin(c + 1)).
    std::uint32_t begin(std::uint32_t c) const { return m_cell_begin[c]; }
    std::uint32_t end(std::uint32_t c) const { return m_cell_begin[c + 1]; }
    const std::vector<std::uint32_t>& order() const { return m_order; }

    // Calls f(a, b) for every cell a and every occupied cell b among a itself (b == a first) and
    // its 13 forward neighbours (the half of the 26 neighbours that follow a in key order), so
    // each unordered pair of neighbouring cells is visited exactly once.
    template <class F>
    void for_each_forward_cell_pair(F&& f) const
    {
        for_each_forward_cell_pair(0, cell_count(), f);
    }
    // The same for the cells a in [first, last) only (the calls of the whole sweep whose a lies
    // there, in the same order); ranges may be swept concurrently.
    template <class F>
    void for_each_forward_cell_pair(std::uint32_t first, std::uint32_t last, F&& f) const;
    // The first cell c whose points start at or after slot s (begin(c) >= s; cell_count() if none):
    // cuts of the cells into ranges of about equal point counts.
    std::uint32_t first_cell_from(std::uint32_t s) const
    {
        const auto it = std::lower_bound(m_cell_begin.begin(), m_cell_begin.end() - 1, s);
        return static_cast<std::uint32_t>(it - m_cell_begin.begin());
    }

    // The same neighbourhoods as runs of contiguous slots (indices into order()): for each cell a,
    // f(a, runs) with run 0 = cell a followed by its +z neighbour, runs 1-4 = the rows of three
    // cells (z - 1 .. z + 1) at (dx, dy) = (0, 1), (1, -1), (1, 0), (1, 1). A slot s of cell a
    // paired with the slots after s in run 0 and with every slot of runs 1-4 gives exactly the
    // pairs of for_each_forward_cell_pair, each once, with five loops per point instead of one per
    // occupied neighbour cell.
    struct ForwardRuns {
        std::array<std::uint32_t, 5> begin, end;
    };
    template <class F>
    void for_each_cell_forward_runs(F&& f) const;

private:
    // Sorts the keys (and m_id with them); max_key is the largest key.
    template <class Key>
    void sort_keys(std::vector<Key>& key, std::vector<Key>& key_tmp, Key max_key);
    template <class Key>
    void finish(const std::vector<Key>& key);

    std::array<std::int64_t, 3> m_dims{};  // cells per axis including one padding cell each side
    double m_inv_cell = 0.0;
    // Per point, then reused as scratch: 32-bit keys when every key of the padded box fits.
    std::vector<std::uint64_t> m_key;
    std::vector<std::uint32_t> m_key32;
    std::vector<std::uint32_t> m_id;
    std::vector<std::uint64_t> m_key_tmp;
    std::vector<std::uint32_t> m_key32_tmp;
    std::vector<std::uint32_t> m_id_tmp;
    std::vector<std::uint32_t> m_bucket;
    std::vector<std::uint32_t> m_order;
    std::vector<std::uint64_t> m_cell_key;    // occupied cells, then a sentinel above every key
    std::vector<std::uint32_t> m_cell_begin;  // per cell, then count twice (the sentinel's run)
};

template <class PointFn>
void SortedCellGrid::build(std::uint32_t count, const Vec3& origin, double cell, PointFn point)
{
    Vec3 upper = origin;
    for (std::uint32_t k = 0; k < count; ++k) upper = upper.cwiseMax(point(k));
    build(count, origin, upper, cell, point);
}

template <class PointFn>
void SortedCellGrid::build(std::uint32_t count, const Vec3& origin, const Vec3& upper, double cell, PointFn point)
{
    m_inv_cell = 1.0 / cell;
    const Vec3 extent = (upper - origin).cwiseMax(Vec3::Zero());
    std::array<std::int64_t, 3> occupied{};
    for (int a = 0; a < 3; ++a) {
        const double n = std::floor(extent[a] * m_inv_cell) + 1.0;
        occupied[a] = n < static_cast<double>(kMaxCellsPerAxis) ? static_cast<std::int64_t>(n) : kMaxCellsPerAxis;
        m_dims[a] = occupied[a] + 2;
    }
    const std::array<double, 3> top = {static_cast<double>(occupied[0] - 1), static_cast<double>(occupied[1] - 1),
                                       static_cast<double>(occupied[2] - 1)};
    // Cell coordinates of point k, clamped in double before converting: no out-of-range
    // conversion is possible. The key in the arithmetic of its own width.
    const auto bin = [&](auto& key, auto& key_tmp) {
        using Key = typename std::remove_reference_t<decltype(key)>::value_type;
        const Key d1 = static_cast<Key>(m_dims[1]), d2 = static_cast<Key>(m_dims[2]);
        key.resize(count);
        Key max_key = 0;
        for (std::uint32_t k = 0; k < count; ++k) {
            const Vec3 t = (point(k) - origin) * m_inv_cell;
            std::array<Key, 3> c{};
            for (int a = 0; a < 3; ++a) {
                const double f = std::floor(t[a]);
                c[a] = 1 + static_cast<Key>(f < top[a] ? (f > 0.0 ? f : 0.0) : top[a]);
            }
            const Key kk = (c[0] * d1 + c[1]) * d2 + c[2];
            key[k] = kk;
            m_id[k] = k;
            max_key = std::max(max_key, kk);
        }
        sort_keys(key, key_tmp, max_key);
        finish(key);
    };
    m_id.resize(count);
    // The sentinel key (2^64 - 1, or 2^32 - 1 for 32-bit keys) must lie above every key.
    if (static_cast<double>(m_dims[0]) * static_cast<double>(m_dims[1]) * static_cast<double>(m_dims[2]) < 4294967295.0)
        bin(m_key32, m_key32_tmp);
    else
        bin(m_key, m_key_tmp);
}

template <class F>
void SortedCellGrid::for_each_forward_cell_pair(std::uint32_t first, std::uint32_t last, F&& f) const
{
    // Key offsets of the 13 forward neighbours (dx, dy, dz) > (0, 0, 0) lexicographically. The
    // padding cells keep every neighbour key of an occupied cell inside the key range, so a
    // key offset is a cell offset and the sweep over sorted keys is monotone.
    std::array<std::int64_t, 13> offset{};
    int n = 0;
    for (int dx = 0; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
                if (dx == 0 && (dy < 0 || (dy == 0 && dz <= 0))) continue;
                offset[n++] = (dx * m_dims[1] + dy) * m_dims[2] + dz;
            }
    last = std::min(last, cell_count());
    if (first >= last) return;
    // Each sweep starts where a sweep from cell 0 would be at cell `first` (the offsets are
    // positive); the sentinel key ends every sweep.
    std::array<std::uint32_t, 13> sweep{};
    for (int o = 0; o < 13; ++o)
        sweep[o] =
            static_cast<std::uint32_t>(std::lower_bound(m_cell_key.begin(), m_cell_key.end(),
                                                        m_cell_key[first] + static_cast<std::uint64_t>(offset[o])) -
                                       m_cell_key.begin());
    for (std::uint32_t a = first; a < last; ++a) {
        f(a, a);
        const std::uint64_t key = m_cell_key[a];
        for (int o = 0; o < 13; ++o) {
            const std::uint64_t target = key + static_cast<std::uint64_t>(offset[o]);
            std::uint32_t& s = sweep[o];
            while (m_cell_key[s] < target) ++s;
            if (m_cell_key[s] == target) f(a, s);
        }
    }
}

template <class F>
void SortedCellGrid::for_each_cell_forward_runs(F&& f) const
{
    // Key offsets of the rows' middle cells; a row is the keys [middle - 1, middle + 1], which are
    // its three cells (the padding keeps z - 1 and z + 1 on the same row). The sweeps over the
    // sorted keys are monotone, and the sentinel ends them.
    const auto dz = static_cast<std::uint64_t>(m_dims[2]);
    const auto dyz = static_cast<std::uint64_t>(m_dims[1]) * dz;
    const std::array<std::uint64_t, 4> row = {dz, dyz - dz, dyz, dyz + dz};
    std::array<std::uint32_t, 4> lo{}, hi{};
    const std::uint64_t* key = m_cell_key.data();
    const std::uint32_t* begin = m_cell_begin.data();
    const std::uint32_t cells = cell_count();
    ForwardRuns runs{};
    for (std::uint32_t a = 0; a < cells; ++a) {
        const std::uint64_t k = key[a];
        runs.begin[0] = begin[a];
        runs.end[0] = key[a + 1] == k + 1 ? begin[a + 2] : begin[a + 1];
        for (int o = 0; o < 4; ++o) {
            const std::uint64_t first = k + row[o] - 1, last = k + row[o] + 1;
            std::uint32_t l = lo[o], h = hi[o];
            while (key[l] < first) ++l;
            if (h < l) h = l;
            while (key[h] <= last) ++h;
            lo[o] = l;
            hi[o] = h;
            runs.begin[o + 1] = begin[l];
            runs.end[o + 1] = begin[h];
        }
        f(a, runs);
    }
}

}  // namespace fixdec
