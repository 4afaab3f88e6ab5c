// The oracles' own broad phase: every pair of closed axis-aligned boxes that overlap (touching
// counts), found with a uniform grid and reported exactly once. It is conservative by
// construction: two boxes that overlap always share the grid cell that holds the lower corner
// of their intersection (cell indices are a monotone function of the coordinate), and the pair is
// reported only from that cell. The overlap test itself is exact (double comparisons of the
// given bounds), so no pair is lost to rounding; callers that inflate boxes round outward
// (inflated()).
#pragma once

#include "core/types.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace fixdec::oracle {

struct Aabb {
    std::array<double, 3> lo{0, 0, 0};
    std::array<double, 3> hi{0, 0, 0};

    bool overlaps(const Aabb& o) const
    {
        return lo[0] <= o.hi[0] && o.lo[0] <= hi[0] && lo[1] <= o.hi[1] && o.lo[1] <= hi[1] && lo[2] <= o.hi[2] &&
               o.lo[2] <= hi[2];
    }
};

// The box of the given points.
Aabb aabb_of(const Vec3& a);
Aabb aabb_of(const Vec3& a, const Vec3& b);
Aabb aabb_of(const Vec3& a, const Vec3& b, const Vec3& c);
// The box grown by `r >= 0` on every side, rounded outward so that it contains every point
// within exact distance r of the original box along each axis.
Aabb inflated(const Aabb& box, double r);

using IndexPair = std::pair<std::uint32_t, std::uint32_t>;

// Every (i, j), i < j, whose boxes overlap; each pair once, in an order that depends only on the
// input (not sorted: the callers sort their much smaller results).
std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& boxes);
// Every (i, j), i indexing `a` and j indexing `b`, whose boxes overlap; each pair once.
std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& a, const std::vector<Aabb>& b);

// Where a finder's grid starts and the cell size it tries first: a slab of a threaded search
// (details/slab_overlap.hpp) takes those of the whole set, so its cells are the whole set's
// (unless its own budget makes it coarsen them) and each box covers the cells it covers on one
// thread.
struct GridFrame {
    std::array<double, 3> origin{0, 0, 0};  // at or below every box's lower bounds
    double cell = 0.0;                      // > 0 and finite to be used
};

// What one pass over a set of boxes measures for a search of it: the grid frame a one-thread
// search takes (frame()) and the spread of the lower bounds (the slabs' axis). NaN bounds are
// skipped by the min and max (such a box overlaps nothing).
struct BoxSpread {
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    std::array<double, 3> lo{kInf, kInf, kInf};         // least lower bound per axis
    std::array<double, 3> lo_max{-kInf, -kInf, -kInf};  // greatest lower bound per axis
    std::array<double, 3> hi{-kInf, -kInf, -kInf};      // greatest upper bound per axis
    double side_sum = 0.0;                              // of each box's largest side, in order
    std::uint64_t n = 0;

    void add(const Aabb& b)
    {
        double side = 0.0;
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], b.lo[k]);
            lo_max[k] = std::max(lo_max[k], b.lo[k]);
            hi[k] = std::max(hi[k], b.hi[k]);
            side = std::max(side, b.hi[k] - b.lo[k]);
        }
        side_sum += side;
        ++n;
    }
    // The least lower bounds, and cells twice the mean largest side (see make_grid).
    GridFrame frame() const { return {lo, 2.0 * side_sum / static_cast<double>(n)}; }
};

// The same pairs as overlapping_pairs, written to `out` (cleared first) with buffers kept from
// one call to the next, for callers that run every frame. Within a cell the boxes are sorted by
// their lower bound along one axis (the cell's, chosen from the boxes' spread) and swept, so only
// pairs overlapping along it are compared further.
class OverlapFinder {
public:
    void self_pairs(const std::vector<Aabb>& boxes, std::vector<IndexPair>& out);
    // The same pairs, in cells of `frame`.
    void self_pairs(const std::vector<Aabb>& boxes, std::vector<IndexPair>& out, const GridFrame& frame);
    void pairs(const std::vector<Aabb>& a, const std::vector<Aabb>& b, std::vector<IndexPair>& out);

    struct Item {
        double lo[3];
        double hi[3];
        std::uint32_t id;    // box index, with the second set's tag bit
        std::uint32_t home;  // bit k: the box's lowest cell on axis k is this cell's
    };

private:
    template <bool Bipartite>
    void run(const std::vector<const std::vector<Aabb>*>& sets, std::vector<IndexPair>& out,
             const GridFrame* frame = nullptr);

    std::vector<std::uint32_t> m_lo_cells;    // 3 per box: its lowest cell on each axis
    std::vector<std::uint32_t> m_hi_cells;    // 3 per box: its highest cell on each axis
    std::vector<std::uint32_t> m_cell_begin;  // counting sort: offsets per cell
    std::vector<std::uint64_t> m_entries;     // radix sort: (cell key << 32 | tagged id)
    std::vector<std::uint64_t> m_tmp;
    std::vector<std::uint32_t> m_ids;     // tagged ids, grouped by cell
    std::vector<Item> m_items;            // one cell's boxes
    std::vector<Item> m_first, m_second;  // a bipartite cell's boxes of each set
};

}  // namespace fixdec::oracle
