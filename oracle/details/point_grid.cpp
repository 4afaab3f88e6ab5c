#include "oracle/details/point_grid.hpp"

#include "oracle/details/radix_sort.hpp"
#include "oracle/exact_closer_than.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace fixdec::oracle {
namespace {

constexpr double kMaxCellsPerAxis = 0x1p20;

// Tasks per thread of the sweep (the cells' work is uneven); points per chunk of the binning.
constexpr std::size_t kTasksPerThread = 4;
constexpr std::size_t kPointGrain = 4096;
// From this many points on, two threads sort a half each and merge: at 128 x 128 (16,384 points,
// 16 key bits) the serial sort was a third of the two-thread call, the merge is a pass of moves.
constexpr std::size_t kSplitSortMin = 4096;

}  // namespace

void PointGrid::bin(const Positions& x, double r, WorkerPool& pool)
{
    const auto n = static_cast<std::size_t>(x.cols());
    const double* p = x.data();
    const std::size_t chunks = (n + kPointGrain - 1) / kPointGrain;
    // The quarter coordinates' bounds, per chunk and then over the chunks.
    m_chunk_bounds.resize(chunks);
    pool.for_chunks(n, kPointGrain, [&](std::size_t begin, std::size_t end) {
        Bounds& b = m_chunk_bounds[begin / kPointGrain];
        for (int a = 0; a < 3; ++a) b.lo[a] = b.hi[a] = 0.25 * p[3 * begin + a];
        for (std::size_t k = begin; k < end; ++k)
            for (int a = 0; a < 3; ++a) {
                const double q = 0.25 * p[3 * k + a];
                b.lo[a] = std::min(b.lo[a], q);
                b.hi[a] = std::max(b.hi[a], q);
            }
    });
    Bounds all{{0, 0, 0}, {0, 0, 0}};
    for (std::size_t c = 0; c < chunks; ++c)
        for (int a = 0; a < 3; ++a) {
            all.lo[a] = c == 0 ? m_chunk_bounds[c].lo[a] : std::min(all.lo[a], m_chunk_bounds[c].lo[a]);
            all.hi[a] = c == 0 ? m_chunk_bounds[c].hi[a] : std::max(all.hi[a], m_chunk_bounds[c].hi[a]);
        }
    const double* lo = all.lo;
    double w = std::max(0.25 * r * (1.0 + 0x1p-19), 0x1p-1000);
    for (int a = 0; a < 3; ++a) w = std::max(w, (all.hi[a] - lo[a]) * (1.0 + 0x1p-19) / kMaxCellsPerAxis);
    const double inv = 1.0 / w;
    std::uint64_t top[3];
    for (int a = 0; a < 3; ++a) {
        const double occupied = std::min(std::floor((all.hi[a] - lo[a]) * inv) + 1.0, kMaxCellsPerAxis);
        m_dims[a] = static_cast<std::uint64_t>(occupied) + 2;
        top[a] = m_dims[a] - 3;
    }
    m_entries.resize(n);
    m_tmp.resize(n);
    m_px.resize(n);
    m_py.resize(n);
    m_pz.resize(n);
    m_id.resize(n);
    const std::uint64_t dz = m_dims[2], dyz = m_dims[1] * m_dims[2];
    // Each part's keys, then the part sorted by key, stably (so by index within a cell): a serial
    // LSD radix sort over the bits its keys use, kRadixBits a pass, on the part's own thread.
    const std::size_t parts = pool.threads() > 1 && n >= kSplitSortMin ? 2 : 1;
    const Entry* run[2] = {nullptr, nullptr};
    pool.for_tasks(parts, [&](std::size_t part) {
        const std::size_t begin = part * n / parts, end = (part + 1) * n / parts;
        std::uint64_t any = 0;
        for (std::size_t k = begin; k < end; ++k) {
            std::uint64_t c[3];
            // x / 4 >= lo / 4, so the difference and f are >= 0 (rounding is monotone), and f is
            // at most about 2^20: truncation is the floor, without a call.
            for (int a = 0; a < 3; ++a) {
                const double f = (0.25 * p[3 * k + a] - lo[a]) * inv;
                c[a] = 1 + std::min(static_cast<std::uint64_t>(f), top[a]);
            }
            m_entries[k] = {c[0] * dyz + c[1] * dz + c[2], static_cast<std::uint32_t>(k)};
            any |= m_entries[k].key;
        }
        Entry* from = m_entries.data() + begin;
        Entry* to = m_tmp.data() + begin;
        for (int shift = 0; shift < std::bit_width(any); shift += kRadixBits) {
            radix_pass(from, to, end - begin, shift, [](const Entry& e) { return e.key; });
            std::swap(from, to);
        }
        run[part] = from;
    });
    // The points gathered in cell order: from the one sorted part, or from the merge of the two
    // (the first part's entries first among equal keys, so still by index within a cell), in
    // pieces of equal output length, each gathering its own.
    const Entry* sorted = run[0];
    const auto gather = [&](const Entry* e, std::size_t begin, std::size_t end) {
        for (std::size_t s = begin; s < end; ++s) {
            const std::uint32_t id = e[s].id;
            m_px[s] = p[3 * id];
            m_py[s] = p[3 * id + 1];
            m_pz[s] = p[3 * id + 2];
            m_id[s] = id;
        }
    };
    if (parts == 1) {
        pool.for_chunks(n, kPointGrain, [&](std::size_t begin, std::size_t end) { gather(sorted, begin, end); });
    } else {
        m_merged.resize(n);
        const std::size_t na = n / 2, nb = n - na, pieces = static_cast<std::size_t>(pool.threads());
        pool.for_tasks(pieces, [&](std::size_t q) {
            const std::size_t d0 = q * n / pieces, d1 = (q + 1) * n / pieces;
            const std::size_t i0 = merge_split(run[0], na, run[1], nb, d0),
                              i1 = merge_split(run[0], na, run[1], nb, d1);
            std::merge(run[0] + i0, run[0] + i1, run[1] + (d0 - i0), run[1] + (d1 - i1), m_merged.data() + d0);
            gather(m_merged.data(), d0, d1);
        });
        sorted = m_merged.data();
    }
    m_cell_key.clear();
    m_cell_begin.clear();
    for (std::size_t s = 0; s < n; ++s)
        if (s == 0 || sorted[s].key != sorted[s - 1].key) {
            m_cell_key.push_back(sorted[s].key);
            m_cell_begin.push_back(static_cast<std::uint32_t>(s));
        }
    // A sentinel above every key (keys are below 2^61), so the sweeps need no bounds checks.
    m_cell_key.push_back(std::numeric_limits<std::uint64_t>::max());
    m_cell_begin.push_back(static_cast<std::uint32_t>(n));
    m_cell_begin.push_back(static_cast<std::uint32_t>(n));
}

void PointGrid::sweep_cells(std::size_t first, std::size_t last, double r, Decide decide, const void* keep,
                            std::vector<ParticlePair>& found, std::vector<std::uint32_t>& hits) const
{
    found.clear();
    if (first >= last) return;
    const std::uint64_t dz = m_dims[2], dyz = m_dims[1] * m_dims[2];
    // The forward rows of three cells (z - 1 .. z + 1) at (dx, dy) = (0, 1), (1, -1), (1, 0),
    // (1, 1); with the own cell and its z + 1 neighbour, the 13 forward neighbours.
    const std::uint64_t row[4] = {dz, dyz - dz, dyz, dyz + dz};
    const std::uint64_t* key = m_cell_key.data();
    const std::uint32_t* begin = m_cell_begin.data();
    std::size_t lo[4], hi[4];
    for (int o = 0; o < 4; ++o) {
        lo[o] = hi[o] = static_cast<std::size_t>(
            std::lower_bound(m_cell_key.begin(), m_cell_key.end(), key[first] + row[o] - 1) - m_cell_key.begin());
    }
    // exact_closer_than's filter: a pair it certainly finds apart (squared distance in doubles
    // above r^2 by more than the rounding) is dropped; every other one is decided exactly.
    const double rr = r * r;
    const double *px = m_px.data(), *py = m_py.data(), *pz = m_pz.data();
    hits.resize(m_px.size() + 1);
    std::uint32_t* hit = hits.data();
    for (std::size_t cell = first; cell < last; ++cell) {
        const std::uint64_t k = key[cell];
        std::uint32_t run_begin[5], run_end[5];
        run_end[0] = key[cell + 1] == k + 1 ? begin[cell + 2] : begin[cell + 1];
        for (int o = 0; o < 4; ++o) {
            while (key[lo[o]] < k + row[o] - 1) ++lo[o];
            if (hi[o] < lo[o]) hi[o] = lo[o];
            while (key[hi[o]] <= k + row[o] + 1) ++hi[o];
            run_begin[o + 1] = begin[lo[o]];
            run_end[o + 1] = begin[hi[o]];
        }
        for (std::uint32_t s = begin[cell]; s < begin[cell + 1]; ++s) {
            const double xs = px[s], ys = py[s], zs = pz[s];
            run_begin[0] = s + 1;
            // Branch-free: every partner's slot is written, and kept (the count advanced) when it
            // is inside the filter's bound; the rare kept ones are then decided.
            std::uint32_t kept = 0;
            for (int o = 0; o < 5; ++o)
                for (std::uint32_t t = run_begin[o]; t < run_end[o]; ++t) {
                    const double dx = xs - px[t], dy = ys - py[t], dzz = zs - pz[t];
                    const double d2 = dx * dx + dy * dy + dzz * dzz;
                    hit[kept] = t;
                    kept += point_point_certainly_apart(d2, rr) ? 0u : 1u;
                }
            for (std::uint32_t h = 0; h < kept; ++h) {
                const std::uint32_t t = hit[h];
                const ParticlePair pair = make_pair_canonical(m_id[s], m_id[t]);
                if (decide(keep, pair.i, pair.j) && point_point_closer(Vec3(xs, ys, zs), Vec3(px[t], py[t], pz[t]), r))
                    found.push_back(pair);
            }
        }
    }
}

void PointGrid::sweep(double r, WorkerPool& pool, Decide decide, const void* keep, std::vector<ParticlePair>& out)
{
    out.clear();
    const std::size_t cells = m_cell_key.size() - 1, n = m_px.size();
    if (cells == 0) return;
    const std::size_t tasks =
        pool.threads() == 1 ? 1
                            : std::min<std::size_t>(kTasksPerThread * pool.threads(), std::max<std::size_t>(cells, 1));
    if (m_found.size() < tasks) {
        m_found.resize(tasks);
        m_hits.resize(tasks);
    }
    // Task t sweeps the cells from the one holding point t n / tasks (the cells are cut at
    // quantiles of the points, an input-only choice).
    const auto cut = [&](std::size_t t) -> std::size_t {
        if (t >= tasks) return cells;
        const std::size_t point = t * n / tasks;
        return static_cast<std::size_t>(std::upper_bound(m_cell_begin.begin(), m_cell_begin.begin() + cells,
                                                         static_cast<std::uint32_t>(point)) -
                                        m_cell_begin.begin()) -
               1;
    };
    pool.for_tasks(tasks, [&](std::size_t t) {
        const std::size_t first = t == 0 ? 0 : cut(t), last = cut(t + 1);
        sweep_cells(first, last, r, decide, keep, m_found[t], m_hits[t]);
    });
    parallel_sort_concat(pool, m_found, tasks, out, m_sort_tmp);
}

}  // namespace fixdec::oracle
