#include "oracle/aabb_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fixdec::oracle {

Aabb aabb_of(const Vec3& a)
{
    Aabb b;
    for (int k = 0; k < 3; ++k) b.lo[k] = b.hi[k] = a[k];
    return b;
}

Aabb aabb_of(const Vec3& a, const Vec3& b)
{
    Aabb r;
    for (int k = 0; k < 3; ++k) {
        r.lo[k] = std::min(a[k], b[k]);
        r.hi[k] = std::max(a[k], b[k]);
    }
    return r;
}

Aabb aabb_of(const Vec3& a, const Vec3& b, const Vec3& c)
{
    Aabb r;
    for (int k = 0; k < 3; ++k) {
        r.lo[k] = std::min({a[k], b[k], c[k]});
        r.hi[k] = std::max({a[k], b[k], c[k]});
    }
    return r;
}

Aabb inflated(const Aabb& box, double r)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    Aabb out;
    for (int k = 0; k < 3; ++k) {
        // One ulp outward covers the rounding of the subtraction and the addition.
        out.lo[k] = std::nextafter(box.lo[k] - r, -inf);
        out.hi[k] = std::nextafter(box.hi[k] + r, inf);
    }
    return out;
}

namespace {

constexpr std::int64_t max_dim = std::int64_t{1} << 20;

struct Grid {
    std::array<double, 3> origin{0, 0, 0};
    double inv_cell = 1.0;
    std::array<std::int64_t, 3> dims{1, 1, 1};

    // Monotone non-decreasing in each coordinate: rounded subtraction and multiplication by a
    // positive constant are monotone, and so are floor and clamping.
    std::int64_t axis_cell(double x, int k) const
    {
        double c = std::floor((x - origin[k]) * inv_cell);
        c = c >= 0.0 ? c : 0.0;  // also maps NaN to 0
        const double top = static_cast<double>(dims[k] - 1);
        c = c <= top ? c : top;
        return static_cast<std::int64_t>(c);
    }
    std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t l) const
    {
        return static_cast<std::uint64_t>((i * dims[1] + j) * dims[2] + l);
    }
    std::uint64_t key_of(const std::array<double, 3>& p) const
    {
        return key(axis_cell(p[0], 0), axis_cell(p[1], 1), axis_cell(p[2], 2));
    }
    std::uint64_t cells_spanned(const Aabb& b) const
    {
        std::uint64_t n = 1;
        for (int k = 0; k < 3; ++k) n *= static_cast<std::uint64_t>(axis_cell(b.hi[k], k) - axis_cell(b.lo[k], k) + 1);
        return n;
    }
};

// Cell size near the mean box size, grown until the boxes occupy a bounded number of cells in
// total (a few huge boxes then cost no more than a coarser grid; in the limit one cell holds all
// boxes, which is brute force).
Grid make_grid(const std::vector<const std::vector<Aabb>*>& sets)
{
    Grid g;
    std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity()};
    std::array<double, 3> hi{-lo[0], -lo[1], -lo[2]};
    double side_sum = 0.0;
    std::uint64_t n = 0;
    for (const auto* set : sets)
        for (const Aabb& b : *set) {
            double side = 0.0;
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], b.lo[k]);
                hi[k] = std::max(hi[k], b.hi[k]);
                side = std::max(side, b.hi[k] - b.lo[k]);
            }
            side_sum += side;
            ++n;
        }
    if (n == 0) return g;
    double extent = 0.0;
    for (int k = 0; k < 3; ++k) extent = std::max(extent, hi[k] - lo[k]);
    g.origin = lo;
    double cell = side_sum / static_cast<double>(n);
    if (!(extent > 0.0) || !std::isfinite(extent)) {
        g.inv_cell = 0.0;  // every box in cell (0, 0, 0)
        return g;
    }
    if (!(cell > 0.0)) cell = extent / std::cbrt(static_cast<double>(n));
    cell = std::max(cell, extent / static_cast<double>(max_dim - 1));
    const std::uint64_t budget = 8 * n + 1024;
    for (;;) {
        g.inv_cell = 1.0 / cell;
        for (int k = 0; k < 3; ++k)
            g.dims[k] = std::min<std::int64_t>(max_dim, static_cast<std::int64_t>((hi[k] - lo[k]) / cell) + 1);
        std::uint64_t total = 0;
        for (const auto* set : sets)
            for (const Aabb& b : *set) total += g.cells_spanned(b);
        if (total <= budget || cell >= extent) return g;
        cell *= 2.0;
    }
}

struct Entry {
    std::uint64_t key;
    std::uint32_t set;
    std::uint32_t id;
    bool operator<(const Entry& o) const
    {
        return key != o.key ? key < o.key : set != o.set ? set < o.set : id < o.id;
    }
};

void insert(const Grid& g, const std::vector<Aabb>& boxes, std::uint32_t set, std::vector<Entry>& out)
{
    for (std::uint32_t id = 0; id < boxes.size(); ++id) {
        const Aabb& b = boxes[id];
        const std::int64_t i0 = g.axis_cell(b.lo[0], 0), i1 = g.axis_cell(b.hi[0], 0);
        const std::int64_t j0 = g.axis_cell(b.lo[1], 1), j1 = g.axis_cell(b.hi[1], 1);
        const std::int64_t l0 = g.axis_cell(b.lo[2], 2), l1 = g.axis_cell(b.hi[2], 2);
        for (std::int64_t i = i0; i <= i1; ++i)
            for (std::int64_t j = j0; j <= j1; ++j)
                for (std::int64_t l = l0; l <= l1; ++l) out.push_back(Entry{g.key(i, j, l), set, id});
    }
}

// The cell that reports a pair: the one holding the lower corner of the boxes' intersection.
bool is_home_cell(const Grid& g, const Aabb& a, const Aabb& b, std::uint64_t key)
{
    const std::array<double, 3> corner{std::max(a.lo[0], b.lo[0]), std::max(a.lo[1], b.lo[1]),
                                       std::max(a.lo[2], b.lo[2])};
    return g.key_of(corner) == key;
}

} // namespace

std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& boxes)
{
    const Grid g = make_grid({&boxes});
    std::vector<Entry> entries;
    entries.reserve(boxes.size() * 2);
    insert(g, boxes, 0, entries);
    std::sort(entries.begin(), entries.end());
    std::vector<IndexPair> pairs;
    for (std::size_t begin = 0; begin < entries.size();) {
        std::size_t end = begin + 1;
        while (end < entries.size() && entries[end].key == entries[begin].key) ++end;
        for (std::size_t p = begin; p < end; ++p) {
            const Aabb& bp = boxes[entries[p].id];
            for (std::size_t q = p + 1; q < end; ++q) {
                const Aabb& bq = boxes[entries[q].id];
                if (bp.overlaps(bq) && is_home_cell(g, bp, bq, entries[begin].key))
                    pairs.emplace_back(entries[p].id, entries[q].id);
            }
        }
        begin = end;
    }
    return pairs;
}

std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& a, const std::vector<Aabb>& b)
{
    const Grid g = make_grid({&a, &b});
    std::vector<Entry> entries;
    entries.reserve((a.size() + b.size()) * 2);
    insert(g, a, 0, entries);
    insert(g, b, 1, entries);
    std::sort(entries.begin(), entries.end());
    std::vector<IndexPair> pairs;
    for (std::size_t begin = 0; begin < entries.size();) {
        std::size_t end = begin + 1;
        while (end < entries.size() && entries[end].key == entries[begin].key) ++end;
        std::size_t split = begin;
        while (split < end && entries[split].set == 0) ++split;
        for (std::size_t p = begin; p < split; ++p) {
            const Aabb& bp = a[entries[p].id];
            for (std::size_t q = split; q < end; ++q) {
                const Aabb& bq = b[entries[q].id];
                if (bp.overlaps(bq) && is_home_cell(g, bp, bq, entries[begin].key))
                    pairs.emplace_back(entries[p].id, entries[q].id);
            }
        }
        begin = end;
    }
    return pairs;
}

} // namespace fixdec::oracle
