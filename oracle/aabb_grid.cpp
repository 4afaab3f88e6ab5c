#include "oracle/aabb_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

// Cell keys fit in 32 bits, so an entry is (key << 32 | tagged id) and sorting needs only the
// key's bits.
constexpr double max_cells = 4294967295.0;
constexpr std::uint32_t set_bit = 0x80000000u;

struct Grid {
    std::array<double, 3> origin{0, 0, 0};
    double inv_cell = 0.0;
    std::array<std::uint32_t, 3> dims{1, 1, 1};

    // Monotone non-decreasing in x: rounded subtraction, multiplication by a positive constant,
    // floor and clamping all are. Hence cell(max(a, b)) = max(cell(a), cell(b)), which is what
    // makes the home-cell rule below exact.
    std::uint32_t axis_cell(double x, int k) const
    {
        double c = std::floor((x - origin[k]) * inv_cell);
        c = c >= 0.0 ? c : 0.0;  // also maps NaN to 0
        const double top = static_cast<double>(dims[k] - 1);
        c = c <= top ? c : top;
        return static_cast<std::uint32_t>(c);
    }
    std::uint32_t key(std::uint32_t i, std::uint32_t j, std::uint32_t l) const { return (i * dims[1] + j) * dims[2] + l; }
};

// The cells a box covers, per axis.
struct CellRange {
    std::uint32_t lo[3];
    std::uint32_t hi[3];
    std::uint64_t count() const
    {
        return std::uint64_t{hi[0] - lo[0] + 1} * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
    }
};

CellRange range_of(const Grid& g, const Aabb& b)
{
    CellRange r;
    for (int k = 0; k < 3; ++k) {
        r.lo[k] = g.axis_cell(b.lo[k], k);
        r.hi[k] = g.axis_cell(b.hi[k], k);
    }
    return r;
}

// Cell size near the mean box size, grown until the boxes occupy a bounded number of cells in
// total (a few huge boxes then cost no more than a coarser grid; in the limit one cell holds
// every box, which is brute force) and the cell count fits a 32-bit key.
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
    if (!(extent > 0.0) || !std::isfinite(extent)) return g;  // inv_cell 0: one cell
    double cell = side_sum / static_cast<double>(n);
    if (!(cell > 0.0)) cell = extent / std::cbrt(static_cast<double>(n));
    const std::uint64_t budget = 8 * n + 1024;
    for (;;) {
        double total_cells = 1.0;
        for (int k = 0; k < 3; ++k) total_cells *= std::floor((hi[k] - lo[k]) / cell) + 1.0;
        if (total_cells <= max_cells) {
            g.inv_cell = 1.0 / cell;
            for (int k = 0; k < 3; ++k) g.dims[k] = static_cast<std::uint32_t>(std::floor((hi[k] - lo[k]) / cell) + 1.0);
            std::uint64_t total = 0;
            for (const auto* set : sets)
                for (const Aabb& b : *set) total += range_of(g, b).count();
            if (total <= budget || cell >= extent) return g;
        }
        cell *= 2.0;
    }
}

void insert(const Grid& g, const std::vector<Aabb>& boxes, std::uint32_t tag, std::vector<std::uint64_t>& entries,
            std::vector<CellRange>& ranges)
{
    for (std::uint32_t id = 0; id < boxes.size(); ++id) {
        const CellRange r = range_of(g, boxes[id]);
        ranges.push_back(r);
        for (std::uint32_t i = r.lo[0]; i <= r.hi[0]; ++i)
            for (std::uint32_t j = r.lo[1]; j <= r.hi[1]; ++j)
                for (std::uint32_t l = r.lo[2]; l <= r.hi[2]; ++l)
                    entries.push_back((std::uint64_t{g.key(i, j, l)} << 32) | (id | tag));
    }
}

// Stable LSD radix sort on the key (high 32 bits), 11 bits per pass over the bits in use.
void sort_by_key(std::vector<std::uint64_t>& v, std::uint32_t max_key)
{
    std::vector<std::uint64_t> tmp(v.size());
    int bits = 0;
    while (bits < 32 && (std::uint64_t{max_key} >> bits) != 0) ++bits;
    for (int shift = 0; shift < bits; shift += 11) {
        std::uint32_t count[2049] = {0};
        for (std::uint64_t e : v) ++count[((e >> 32 >> shift) & 2047) + 1];
        for (int d = 0; d < 2048; ++d) count[d + 1] += count[d];
        for (std::uint64_t e : v) tmp[count[(e >> 32 >> shift) & 2047]++] = e;
        v.swap(tmp);
    }
}

// A pair is reported only from the cell holding the lower corner of the two boxes'
// intersection: the component-wise maximum of their lower cells (monotone cells).
bool is_home(const CellRange& a, const CellRange& b, const std::uint32_t cell[3])
{
    return std::max(a.lo[0], b.lo[0]) == cell[0] && std::max(a.lo[1], b.lo[1]) == cell[1] &&
           std::max(a.lo[2], b.lo[2]) == cell[2];
}

template <class Emit>
void for_each_run(const Grid& g, const std::vector<std::uint64_t>& entries, Emit&& emit)
{
    for (std::size_t begin = 0; begin < entries.size();) {
        const std::uint32_t key = static_cast<std::uint32_t>(entries[begin] >> 32);
        std::size_t end = begin + 1;
        while (end < entries.size() && static_cast<std::uint32_t>(entries[end] >> 32) == key) ++end;
        if (end - begin > 1) {
            const std::uint32_t cell[3] = {key / (g.dims[1] * g.dims[2]), (key / g.dims[2]) % g.dims[1], key % g.dims[2]};
            emit(begin, end, cell);
        }
        begin = end;
    }
}

void check_size(std::size_t n)
{
    if (n >= set_bit) throw std::length_error("overlapping_pairs: more than 2^31 boxes");
}

} // namespace

std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& boxes)
{
    check_size(boxes.size());
    const Grid g = make_grid({&boxes});
    std::vector<std::uint64_t> entries;
    std::vector<CellRange> ranges;
    entries.reserve(boxes.size() * 4);
    ranges.reserve(boxes.size());
    insert(g, boxes, 0, entries, ranges);
    sort_by_key(entries, g.key(g.dims[0] - 1, g.dims[1] - 1, g.dims[2] - 1));
    std::vector<IndexPair> pairs;
    for_each_run(g, entries, [&](std::size_t begin, std::size_t end, const std::uint32_t cell[3]) {
        for (std::size_t p = begin; p < end; ++p) {
            const auto ip = static_cast<std::uint32_t>(entries[p]);
            const Aabb& bp = boxes[ip];
            for (std::size_t q = p + 1; q < end; ++q) {
                const auto iq = static_cast<std::uint32_t>(entries[q]);
                if (bp.overlaps(boxes[iq]) && is_home(ranges[ip], ranges[iq], cell)) pairs.emplace_back(ip, iq);
            }
        }
    });
    return pairs;
}

std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& a, const std::vector<Aabb>& b)
{
    check_size(a.size());
    check_size(b.size());
    const Grid g = make_grid({&a, &b});
    std::vector<std::uint64_t> entries;
    std::vector<CellRange> ra, rb;
    entries.reserve((a.size() + b.size()) * 4);
    ra.reserve(a.size());
    rb.reserve(b.size());
    insert(g, a, 0, entries, ra);
    insert(g, b, set_bit, entries, rb);
    sort_by_key(entries, g.key(g.dims[0] - 1, g.dims[1] - 1, g.dims[2] - 1));
    std::vector<IndexPair> pairs;
    for_each_run(g, entries, [&](std::size_t begin, std::size_t end, const std::uint32_t cell[3]) {
        // Stable sort: the first set's entries come first in each run.
        std::size_t split = begin;
        while (split < end && (static_cast<std::uint32_t>(entries[split]) & set_bit) == 0) ++split;
        for (std::size_t p = begin; p < split; ++p) {
            const auto ip = static_cast<std::uint32_t>(entries[p]);
            const Aabb& bp = a[ip];
            for (std::size_t q = split; q < end; ++q) {
                const auto iq = static_cast<std::uint32_t>(entries[q]) & ~set_bit;
                if (bp.overlaps(b[iq]) && is_home(ra[ip], rb[iq], cell)) pairs.emplace_back(ip, iq);
            }
        }
    });
    return pairs;
}

} // namespace fixdec::oracle
