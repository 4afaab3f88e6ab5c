#include "oracle/aabb_grid.hpp"

#include "oracle/details/radix_sort.hpp"
#include "oracle/details/ulp.hpp"

#include <algorithm>
#include <bit>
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
    Aabb out;
    for (int k = 0; k < 3; ++k) {
        // One ulp outward covers the rounding of the subtraction and the addition.
        out.lo[k] = next_down(box.lo[k] - r);
        out.hi[k] = next_up(box.hi[k] + r);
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
    std::uint32_t key(std::uint32_t i, std::uint32_t j, std::uint32_t l) const
    {
        return (i * dims[1] + j) * dims[2] + l;
    }
};

// The cells a box covers, per axis.
struct CellRange {
    std::uint32_t lo[3];
    std::uint32_t hi[3];
    // 0 for a box with a lower bound above its upper bound (it overlaps nothing in the grid).
    std::uint64_t count() const
    {
        if (hi[0] < lo[0] || hi[1] < lo[1] || hi[2] < lo[2]) return 0;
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

// Cell size twice the mean box size, grown until the boxes occupy a bounded number of cells in
// total (a few huge boxes then cost no more than a coarser grid; in the limit one cell holds
// every box, which is brute force) and the cell count fits a 32-bit key. Twice: with the sweep
// axis chosen per cell, the finder's instructions (callgrind, the boxes of BM_judge at 128 x 128)
// were 0.84x (cgal, crumpled), 0.48x (cgal, accordion), 0.71x and 0.24x (contacts) those of the
// mean size with x sweeps; 1.5x, 3x and 4x the mean were each worse on some of the four.
Grid make_grid(const std::vector<const std::vector<Aabb>*>& sets, const GridFrame* frame)
{
    Grid g;
    BoxSpread spread;
    for (const auto* set : sets)
        for (const Aabb& b : *set) spread.add(b);
    const std::uint64_t n = spread.n;
    if (n == 0) return g;
    // A given frame's origin is at or below these boxes' lower bounds.
    const GridFrame f = frame ? *frame : spread.frame();
    const std::array<double, 3>& lo = f.origin;
    const std::array<double, 3>& hi = spread.hi;
    double extent = 0.0;
    for (int k = 0; k < 3; ++k) extent = std::max(extent, hi[k] - lo[k]);
    g.origin = lo;
    if (!(extent > 0.0) || !std::isfinite(extent)) return g;  // inv_cell 0: one cell
    double cell = f.cell;
    if (!(cell > 0.0)) cell = extent / std::cbrt(static_cast<double>(n));
    const std::uint64_t budget = 8 * n + 1024;
    for (;;) {
        double total_cells = 1.0;
        for (int k = 0; k < 3; ++k) total_cells *= std::floor((hi[k] - lo[k]) / cell) + 1.0;
        if (total_cells <= max_cells) {
            g.inv_cell = 1.0 / cell;
            for (int k = 0; k < 3; ++k)
                g.dims[k] = static_cast<std::uint32_t>(std::floor((hi[k] - lo[k]) / cell) + 1.0);
            std::uint64_t total = 0;
            for (const auto* set : sets)
                for (const Aabb& b : *set) total += range_of(g, b).count();
            if (total <= budget || cell >= extent) return g;
        }
        cell *= 2.0;
    }
}

// Stable LSD radix sort on the key (high 32 bits), over the bits in use (details/radix_sort.hpp).
void sort_by_key(std::vector<std::uint64_t>& v, std::vector<std::uint64_t>& tmp, std::uint32_t max_key)
{
    tmp.resize(v.size());
    for (int shift = 0; shift < std::bit_width(max_key); shift += kRadixBits) {
        radix_pass(v.data(), tmp.data(), v.size(), shift, [](std::uint64_t e) { return e >> 32; });
        v.swap(tmp);
    }
}

void check_size(std::size_t n)
{
    if (n >= set_bit) throw std::length_error("overlapping_pairs: more than 2^31 boxes");
}

// A box with a NaN bound overlaps nothing (every comparison with NaN is false).
bool has_nan(const Aabb& b)
{
    for (int k = 0; k < 3; ++k)
        if (std::isnan(b.lo[k]) || std::isnan(b.hi[k])) return true;
    return false;
}

}  // namespace

// Every box goes into each cell it covers. A pair is reported only from the cell holding the
// lower corner of the two boxes' intersection: the component-wise maximum of their lowest cells
// (monotone cells). Both boxes cover that cell, so their lowest cell on axis k is at most the
// cell's; the maximum equals it iff one of the two does, which is the `home` bit of an item.
template <bool Bipartite>
void OverlapFinder::run(const std::vector<const std::vector<Aabb>*>& sets, std::vector<IndexPair>& out,
                        const GridFrame* frame)
{
    // `out` is used as scratch up to its current size (written at `w`, never value-initialized
    // again) and cut to the pairs found at the end.
    std::size_t w = 0;
    const Grid g = make_grid(sets, frame);
    std::size_t n = 0;
    for (const auto* set : sets) n += set->size();
    m_lo_cells.resize(3 * n);
    m_hi_cells.resize(3 * n);
    std::uint64_t total = 0;
    {
        std::size_t box = 0;
        for (const auto* set : sets)
            for (const Aabb& b : *set) {
                const CellRange r = range_of(g, b);
                for (int k = 0; k < 3; ++k) {
                    m_lo_cells[3 * box + k] = r.lo[k];
                    m_hi_cells[3 * box + k] = r.hi[k];
                }
                total += has_nan(b) ? 0 : r.count();
                ++box;
            }
    }
    if (total >= (std::uint64_t{1} << 32))
        throw std::length_error("overlapping_pairs: more than 2^32 box-cell entries");
    const std::size_t first_size = sets.front()->size();
    const auto tagged = [&](std::size_t box) {
        return box < first_size ? static_cast<std::uint32_t>(box)
                                : static_cast<std::uint32_t>(box - first_size) | set_bit;
    };
    const auto box_of = [&](std::uint32_t id) -> const Aabb& {
        return (id & set_bit) ? (*sets[1])[id & ~set_bit] : (*sets[0])[id];
    };
    const auto global = [&](std::uint32_t id) {
        return (id & set_bit) ? first_size + (id & ~set_bit) : std::size_t{id};
    };
    // Calls f(key) for every cell the box covers (none for a box with a NaN bound).
    const auto for_each_cell = [&](std::size_t box, const Aabb& b, auto&& f) {
        if (has_nan(b)) return;
        const std::uint32_t* lo = &m_lo_cells[3 * box];
        const std::uint32_t* hi = &m_hi_cells[3 * box];
        for (std::uint32_t i = lo[0]; i <= hi[0]; ++i)
            for (std::uint32_t j = lo[1]; j <= hi[1]; ++j)
                for (std::uint32_t l = lo[2]; l <= hi[2]; ++l) f(g.key(i, j, l));
    };

    const auto cell_pairs = [&](std::uint32_t key, const std::uint32_t* ids, std::size_t count) {
        const std::uint32_t cell[3] = {key / (g.dims[1] * g.dims[2]), (key / g.dims[2]) % g.dims[1], key % g.dims[2]};
        m_items.resize(count);
        for (std::size_t p = 0; p < count; ++p) {
            Item& it = m_items[p];
            const Aabb& b = box_of(ids[p]);
            const std::uint32_t* lo = &m_lo_cells[3 * global(ids[p])];
            for (int k = 0; k < 3; ++k) {
                it.lo[k] = b.lo[k];
                it.hi[k] = b.hi[k];
            }
            it.id = ids[p];
            it.home = (lo[0] == cell[0] ? 1u : 0u) | (lo[1] == cell[1] ? 2u : 0u) | (lo[2] == cell[2] ? 4u : 0u);
        }
        // The sweep axis: the one along which the fewest pairs are expected to overlap, about
        // count^2 x (mean side) / (spread of the lower bounds + mean side) (stacked layers of flat
        // triangles overlap along the sweep's x in every layer pair, but hardly at all along the
        // stacking axis). Any axis finds the same pairs; only the number compared differs.
        int ax = 0;
        if (count > 4) {
            double best = std::numeric_limits<double>::infinity();
            for (int k = 0; k < 3; ++k) {
                double side = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
                for (std::size_t p = 0; p < count; ++p) {
                    side += m_items[p].hi[k] - m_items[p].lo[k];
                    lo = std::min(lo, m_items[p].lo[k]);
                    hi = std::max(hi, m_items[p].lo[k]);
                }
                const double mean = side / static_cast<double>(count);
                const double expected = mean / (hi - lo + mean);  // NaN (all equal and flat): not taken
                if (expected < best) {
                    best = expected;
                    ax = k;
                }
            }
        }
        const int ay = ax == 0 ? 1 : 0, az = ax == 2 ? 1 : 2;
        // No NaN here (has_nan boxes are in no cell), so < on lo[ax] is a strict weak order.
        const auto by_lo = [ax](const Item& a, const Item& b) { return a.lo[ax] < b.lo[ax]; };
        if (count <= 24) {
            for (std::size_t p = 1; p < count; ++p) {
                const Item x = m_items[p];
                std::size_t q = p;
                for (; q > 0 && by_lo(x, m_items[q - 1]); --q) m_items[q] = m_items[q - 1];
                m_items[q] = x;
            }
        } else {
            std::sort(m_items.begin(), m_items.end(), by_lo);
        }
        // The rest of the overlap test: the two other axes and the home rule.
        const auto others = [ay, az](const Item& a, const Item& b) {
            return ((a.home | b.home) == 7u) & (a.lo[ay] <= b.hi[ay]) & (b.lo[ay] <= a.hi[ay]) &
                   (a.lo[az] <= b.hi[az]) & (b.lo[az] <= a.hi[az]);
        };
        if constexpr (Bipartite) {
            // The two sets apart (each still sorted by lo along the axis), swept against each
            // other: the box that starts first (a tie: the first set's) meets the other set's
            // boxes that start within its extent, so each pair overlapping along the axis is
            // compared once and no pair of one set is compared at all.
            m_first.clear();
            m_second.clear();
            for (const Item& it : m_items) ((it.id & set_bit) ? m_second : m_first).push_back(it);
            if (m_first.empty() || m_second.empty()) return;
            if (out.size() < w + m_first.size() * m_second.size())
                out.resize(std::max(2 * out.size(), w + m_first.size() * m_second.size() + 4096));
            IndexPair* const dst = out.data();
            const auto test = [&](const Item& a, const Item& b) {
                dst[w] = IndexPair(a.id, b.id & ~set_bit);
                w += others(a, b) ? 1 : 0;
            };
            std::size_t i = 0, j = 0;
            const std::size_t na = m_first.size(), nb = m_second.size();
            while (i < na && j < nb) {
                if (m_first[i].lo[ax] <= m_second[j].lo[ax]) {
                    const Item& a = m_first[i++];
                    for (std::size_t q = j; q < nb && m_second[q].lo[ax] <= a.hi[ax]; ++q) test(a, m_second[q]);
                } else {
                    const Item& b = m_second[j++];
                    for (std::size_t q = i; q < na && m_first[q].lo[ax] <= b.hi[ax]; ++q) test(m_first[q], b);
                }
            }
            return;
        }
        // Sorted by lo along the axis: q after p overlaps p along it iff q.lo <= p.hi. The rest
        // of the test is evaluated without branches (it is true for a near-random half of the
        // pairs) and the pair written unconditionally, kept by advancing w.
        for (std::size_t p = 0; p < count; ++p) {
            // At most every later box of the cell pairs with this one.
            if (out.size() < w + count) out.resize(std::max(2 * out.size(), w + count + 4096));
            IndexPair* const dst = out.data();
            const Item& a = m_items[p];
            for (std::size_t q = p + 1; q < count && m_items[q].lo[ax] <= a.hi[ax]; ++q) {
                const Item& b = m_items[q];
                dst[w] = IndexPair(std::min(a.id, b.id), std::max(a.id, b.id));
                w += others(a, b) ? 1 : 0;
            }
        }
    };

    const std::uint64_t cells = std::uint64_t{g.dims[0]} * g.dims[1] * g.dims[2];
    m_ids.resize(static_cast<std::size_t>(total));
    if (cells <= 2 * total + 4096) {
        // Counting sort by cell: m_cell_begin[key] ends up as the end of the key's run.
        m_cell_begin.assign(static_cast<std::size_t>(cells) + 1, 0);
        std::size_t box = 0;
        for (const auto* set : sets)
            for (const Aabb& b : *set) {
                for_each_cell(box, b, [&](std::uint32_t key) { ++m_cell_begin[key + 1]; });
                ++box;
            }
        for (std::size_t c = 0; c < cells; ++c) m_cell_begin[c + 1] += m_cell_begin[c];
        box = 0;
        for (const auto* set : sets)
            for (const Aabb& b : *set) {
                const std::uint32_t id = tagged(box);
                for_each_cell(box, b, [&](std::uint32_t key) { m_ids[m_cell_begin[key]++] = id; });
                ++box;
            }
        std::uint32_t begin = 0;
        for (std::size_t c = 0; c < cells; ++c) {
            const std::uint32_t end = m_cell_begin[c];
            if (end - begin > 1) cell_pairs(static_cast<std::uint32_t>(c), m_ids.data() + begin, end - begin);
            begin = end;
        }
    } else {
        // Sparse grid: radix sort of (key, id) entries.
        m_entries.clear();
        m_entries.reserve(static_cast<std::size_t>(total));
        std::size_t box = 0;
        for (const auto* set : sets)
            for (const Aabb& b : *set) {
                const std::uint64_t id = tagged(box);
                for_each_cell(box, b, [&](std::uint32_t key) { m_entries.push_back((std::uint64_t{key} << 32) | id); });
                ++box;
            }
        sort_by_key(m_entries, m_tmp, g.key(g.dims[0] - 1, g.dims[1] - 1, g.dims[2] - 1));
        for (std::size_t p = 0; p < m_entries.size(); ++p) m_ids[p] = static_cast<std::uint32_t>(m_entries[p]);
        for (std::size_t begin = 0; begin < m_entries.size();) {
            const auto key = static_cast<std::uint32_t>(m_entries[begin] >> 32);
            std::size_t end = begin + 1;
            while (end < m_entries.size() && static_cast<std::uint32_t>(m_entries[end] >> 32) == key) ++end;
            if (end - begin > 1) cell_pairs(key, m_ids.data() + begin, end - begin);
            begin = end;
        }
    }
    out.resize(w);
}

void OverlapFinder::self_pairs(const std::vector<Aabb>& boxes, std::vector<IndexPair>& out)
{
    check_size(boxes.size());
    if (boxes.size() < 2) {
        out.clear();
        return;
    }
    run<false>({&boxes}, out);
}

void OverlapFinder::self_pairs(const std::vector<Aabb>& boxes, std::vector<IndexPair>& out, const GridFrame& frame)
{
    check_size(boxes.size());
    if (boxes.size() < 2) {
        out.clear();
        return;
    }
    run<false>({&boxes}, out, &frame);
}

void OverlapFinder::pairs(const std::vector<Aabb>& a, const std::vector<Aabb>& b, std::vector<IndexPair>& out)
{
    check_size(a.size());
    check_size(b.size());
    if (a.empty() || b.empty()) {
        out.clear();
        return;
    }
    run<true>({&a, &b}, out);
}

std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& boxes)
{
    OverlapFinder finder;
    std::vector<IndexPair> out;
    finder.self_pairs(boxes, out);
    return out;
}

std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& a, const std::vector<Aabb>& b)
{
    OverlapFinder finder;
    std::vector<IndexPair> out;
    finder.pairs(a, b, out);
    return out;
}

}  // namespace fixdec::oracle
