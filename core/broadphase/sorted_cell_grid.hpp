// A uniform grid stored as sorted cell keys (no hash table, no dense array): points are binned
// into cubic cells, sorted by cell key (counting sort when the keys are dense, LSD radix sort
// otherwise), and neighbouring cells are found by sweeping the sorted keys once per forward
// offset. Used by the uniform-grid and DBSCAN backends for particles and by FixDeC for tile
// centres.
#pragma once

#include "core/types.hpp"

#include <array>
#include <cmath>
#include <cstdint>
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

    std::uint32_t cell_count() const { return static_cast<std::uint32_t>(m_cell_key.size()); }
    // Point ids of cell c: order()[begin(c) .. begin(c + 1)).
    std::uint32_t begin(std::uint32_t c) const { return m_cell_begin[c]; }
    std::uint32_t end(std::uint32_t c) const { return m_cell_begin[c + 1]; }
    const std::vector<std::uint32_t>& order() const { return m_order; }

    // Calls f(a, b) for every cell a and every occupied cell b among a itself (b == a first) and
    // its 13 forward neighbours (the half of the 26 neighbours that follow a in key order), so
    // each unordered pair of neighbouring cells is visited exactly once.
    template <class F>
    void for_each_forward_cell_pair(F&& f) const;

private:
    void sort_keys();

    std::array<std::int64_t, 3> m_dims{};  // cells per axis including one padding cell each side
    double m_inv_cell = 0.0;
    std::vector<std::uint64_t> m_key;  // per point, then reused as scratch
    std::vector<std::uint32_t> m_id;
    std::vector<std::uint64_t> m_key_tmp;
    std::vector<std::uint32_t> m_id_tmp;
    std::vector<std::uint32_t> m_bucket;
    std::vector<std::uint32_t> m_order;
    std::vector<std::uint64_t> m_cell_key;
    std::vector<std::uint32_t> m_cell_begin;
    mutable std::array<std::uint32_t, 13> m_sweep{};
};

template <class PointFn>
void SortedCellGrid::build(std::uint32_t count, const Vec3& origin, double cell, PointFn point)
{
    m_inv_cell = 1.0 / cell;
    Vec3 extent = Vec3::Zero();
    for (std::uint32_t k = 0; k < count; ++k) extent = extent.cwiseMax(point(k) - origin);
    std::array<std::int64_t, 3> occupied{};
    for (int a = 0; a < 3; ++a) {
        const double n = std::floor(extent[a] * m_inv_cell) + 1.0;
        occupied[a] = n < static_cast<double>(kMaxCellsPerAxis) ? static_cast<std::int64_t>(n) : kMaxCellsPerAxis;
        m_dims[a] = occupied[a] + 2;
    }
    m_key.resize(count);
    m_id.resize(count);
    for (std::uint32_t k = 0; k < count; ++k) {
        const Vec3 t = (point(k) - origin) * m_inv_cell;
        std::array<std::int64_t, 3> c{};
        for (int a = 0; a < 3; ++a) {
            // Clamp in double before converting: no out-of-range conversion is possible.
            const double f = std::floor(t[a]);
            const double top = static_cast<double>(occupied[a] - 1);
            c[a] = 1 + static_cast<std::int64_t>(f < top ? (f > 0.0 ? f : 0.0) : top);
        }
        m_key[k] = static_cast<std::uint64_t>((c[0] * m_dims[1] + c[1]) * m_dims[2] + c[2]);
        m_id[k] = k;
    }
    sort_keys();
}

template <class F>
void SortedCellGrid::for_each_forward_cell_pair(F&& f) const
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
    const std::uint32_t cells = cell_count();
    m_sweep.fill(0);
    for (std::uint32_t a = 0; a < cells; ++a) {
        f(a, a);
        const std::uint64_t key = m_cell_key[a];
        for (int o = 0; o < 13; ++o) {
            const std::uint64_t target = key + static_cast<std::uint64_t>(offset[o]);
            std::uint32_t& s = m_sweep[o];
            while (s < cells && m_cell_key[s] < target) ++s;
            if (s < cells && m_cell_key[s] == target) f(a, s);
        }
    }
}

}  // namespace fixdec
