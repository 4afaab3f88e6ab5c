// A uniform grid over a set of boxes, for the partial rebuilds of the primitive broad phase
// (core/collision/primitive_broadphase.hpp): built once from the boxes, then queried with other
// boxes. Cells of about the mean box's largest extent over the boxes' finite bounds (at least
// 1/128 of them, at most 129 cells a side, at most kCellsPerBox cells a box (plus 64) in all), stored as ranges of box ids (compressed rows). The
// cell of a coordinate is a monotone function of it, clamped to the grid, so a point of a box lies
// in a cell the box was binned in, wherever the box lies. A box that spans more than kMaxCells
// cells (or has a non-finite bound) is kept in a list of its own that every query tests; a query
// box that spans more tests every box. A query reports each overlapping box once: from the cell
// holding the low corner of the two boxes' intersection (a point of both). Overlap is decided by
// exact comparisons (boxes_overlap). Buffers are kept: after reserve(), a build allocates nothing
// unless its entries outgrow every earlier build's (then they double).
#pragma once

#include "core/collision/primitive_candidates.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace fixdec::primitive_details {

class BoxGrid {
public:
    static constexpr std::int64_t kMaxCells = 512;
    static constexpr std::size_t kCellsPerBox = 8;

    // Room for a grid of `boxes` boxes: the cells (at most kCellsPerBox per box, the cell edge
    // grown to fit) and the big boxes never need more; the entries grow by doubling.
    void reserve(std::size_t boxes);
    void build(const std::vector<PrimitiveBox>& boxes);
    // f(j) for every box j of `boxes` (the boxes built from, at the ids not flagged in `skip`:
    // those are current) that overlaps b and is not flagged in skip, each once.
    template <class F>
    void query(const PrimitiveBox& b, const std::vector<PrimitiveBox>& boxes, const std::vector<std::uint8_t>& skip,
               F&& f) const
    {
        const std::array<int, 3> lo = cells(b.lo), hi = cells(b.hi);
        if (!finite(b) || span(lo, hi) > kMaxCells) {
            for (std::uint32_t j = 0; j < boxes.size(); ++j)
                if (!skip[j] && boxes_overlap(b, boxes[j])) f(j);
            return;
        }
        for (const std::uint32_t j : m_big)
            if (!skip[j] && boxes_overlap(b, boxes[j])) f(j);
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int x = lo[0]; x <= hi[0]; ++x) {
                    const std::size_t c = index(x, y, z);
                    for (std::uint32_t i = m_begin[c]; i < m_begin[c + 1]; ++i) {
                        const std::uint32_t j = m_items[i];
                        if (skip[j] || !boxes_overlap(b, boxes[j])) continue;
                        const std::array<int, 3> at = cells(b.lo.cwiseMax(boxes[j].lo));
                        if (at[0] != x || at[1] != y || at[2] != z) continue;  // reported in another cell
                        f(j);
                    }
                }
    }

private:
    static bool finite(const PrimitiveBox& b) { return b.lo.allFinite() && b.hi.allFinite(); }
    static std::int64_t span(const std::array<int, 3>& lo, const std::array<int, 3>& hi)
    {
        std::int64_t s = 1;
        for (std::size_t k = 0; k < 3; ++k) s *= std::int64_t{hi[k]} - lo[k] + 1;
        return s;
    }
    int cell(int k, double x) const
    {
        const double c = (x - m_origin[k]) * m_inv_cell;
        if (!(c >= 0.0)) return 0;  // below the grid, or NaN
        const int last = m_dims[static_cast<std::size_t>(k)] - 1;
        return c >= last ? last : static_cast<int>(c);
    }
    std::array<int, 3> cells(const Vec3& p) const { return {cell(0, p[0]), cell(1, p[1]), cell(2, p[2])}; }
    std::size_t index(int x, int y, int z) const
    {
        return (static_cast<std::size_t>(z) * static_cast<std::size_t>(m_dims[1]) + static_cast<std::size_t>(y)) *
                   static_cast<std::size_t>(m_dims[0]) +
               static_cast<std::size_t>(x);
    }

    Vec3 m_origin = Vec3::Zero();
    double m_inv_cell = 1.0;
    std::array<int, 3> m_dims{1, 1, 1};
    std::vector<std::uint32_t> m_begin, m_items, m_fill, m_big;
};

}  // namespace fixdec::primitive_details
