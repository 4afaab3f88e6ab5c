#include "tuned_grid.hpp"

#include "core/geometry/exact_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace fixdec::bench {

void TunedGrid::find(const Positions& x, const GridTopology& grid, int rings, double r, std::vector<ParticlePair>& out)
{
    out.clear();
    if (!(r >= 0x1p-400 && r <= 0x1p+400)) throw std::invalid_argument("TunedGrid: r outside [2^-400, 2^400]");
    if (static_cast<std::uint64_t>(x.cols()) != grid.size() || grid.size() < 2)
        throw std::invalid_argument("TunedGrid: positions do not match the grid");
    if (grid.nx != m_grid.nx || grid.ny != m_grid.ny) {
        m_grid = grid;
        m_col.resize(grid.size());
        m_row.resize(grid.size());
        for (std::uint32_t p = 0; p < grid.size(); ++p) {
            m_col[p] = grid.col(p);
            m_row[p] = grid.row(p);
        }
    }
    bin(x, r);
    sort_keys();
    gather(x);
    sweep(rings, r);
    sort_pairs(out);
}

void TunedGrid::bin(const Positions& x, double r)
{
    const auto n = static_cast<std::uint32_t>(x.cols());
    const double* p = x.data();
    double lo[3] = {p[0], p[1], p[2]}, hi[3] = {p[0], p[1], p[2]};
    for (std::uint32_t k = 0; k < n; ++k)
        for (int a = 0; a < 3; ++a) {
            const double v = p[3 * k + a];
            if (!(std::fabs(v) <= 0x1p+400)) throw std::invalid_argument("TunedGrid: position out of range");
            lo[a] = std::min(lo[a], v);
            hi[a] = std::max(hi[a], v);
        }
    const double inv_cell = 1.0 / (r * (1.0 + 0x1p-20));
    double top[3];
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
        const double occupied = std::floor((hi[a] - lo[a]) * inv_cell) + 1.0;
        cells *= occupied + 2.0;
        if (!(cells < 4294967295.0)) throw std::invalid_argument("TunedGrid: more than 2^32 - 2 cells");
        m_dims[a] = static_cast<std::uint32_t>(occupied) + 2;
        top[a] = occupied - 1.0;
    }
    m_key.resize(n);
    m_id.resize(n);
    m_max_key = 0;
    const std::uint32_t dyz = m_dims[1] * m_dims[2], dz = m_dims[2];
    for (std::uint32_t k = 0; k < n; ++k) {
        std::uint32_t c[3];
        for (int a = 0; a < 3; ++a) {
            const double f = std::floor((p[3 * k + a] - lo[a]) * inv_cell);
            c[a] = 1 + static_cast<std::uint32_t>(f < top[a] ? (f > 0.0 ? f : 0.0) : top[a]);
        }
        const std::uint32_t key = c[0] * dyz + c[1] * dz + c[2];
        m_key[k] = key;
        m_id[k] = k;
        m_max_key = std::max(m_max_key, key);
    }
}

void TunedGrid::sort_keys()
{
    const std::size_t n = m_key.size();
    m_key_tmp.resize(n);
    m_id_tmp.resize(n);
    if (m_max_key < 4 * n) {
        // Dense keys: one counting sort.
        m_bucket.assign(static_cast<std::size_t>(m_max_key) + 2, 0u);
        for (std::uint32_t k : m_key) ++m_bucket[k + 1];
        for (std::size_t b = 1; b < m_bucket.size(); ++b) m_bucket[b] += m_bucket[b - 1];
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t dst = m_bucket[m_key[i]]++;
            m_key_tmp[dst] = m_key[i];
            m_id_tmp[dst] = m_id[i];
        }
        m_key.swap(m_key_tmp);
        m_id.swap(m_id_tmp);
        return;
    }
    // LSD radix sort: as many digits of equal width (at most 11 bits) as the largest key needs.
    int bits = 0;
    while (bits < 32 && (m_max_key >> bits) != 0) ++bits;
    const int passes = (bits + 10) / 11;
    const int width = (bits + passes - 1) / passes;
    const std::uint32_t mask = (1u << width) - 1u;
    m_bucket.resize(std::size_t{1} << width);
    for (int shift = 0; shift < passes * width; shift += width) {
        std::fill(m_bucket.begin(), m_bucket.end(), 0u);
        for (std::uint32_t k : m_key) ++m_bucket[(k >> shift) & mask];
        std::uint32_t sum = 0;
        for (std::uint32_t& b : m_bucket) {
            const std::uint32_t c = b;
            b = sum;
            sum += c;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t dst = m_bucket[(m_key[i] >> shift) & mask]++;
            m_key_tmp[dst] = m_key[i];
            m_id_tmp[dst] = m_id[i];
        }
        m_key.swap(m_key_tmp);
        m_id.swap(m_id_tmp);
    }
}

void TunedGrid::gather(const Positions& x)
{
    const std::size_t n = m_key.size();
    m_px.resize(n);
    m_py.resize(n);
    m_pz.resize(n);
    m_pc.resize(n);
    m_pr.resize(n);
    m_cell_key.clear();
    m_cell_begin.clear();
    m_cell_key.reserve(n + 1);
    m_cell_begin.reserve(n + 2);
    const double* p = x.data();
    for (std::size_t s = 0; s < n; ++s) {
        const std::uint32_t id = m_id[s];
        m_px[s] = p[3 * id];
        m_py[s] = p[3 * id + 1];
        m_pz[s] = p[3 * id + 2];
        m_pc[s] = m_col[id];
        m_pr[s] = m_row[id];
        if (s == 0 || m_key[s] != m_key[s - 1]) {
            m_cell_key.push_back(m_key[s]);
            m_cell_begin.push_back(static_cast<std::uint32_t>(s));
        }
    }
    // A sentinel cell above every key, so the sweeps need no bounds checks.
    m_cell_key.push_back(std::numeric_limits<std::uint32_t>::max());
    m_cell_begin.push_back(static_cast<std::uint32_t>(n));
    m_cell_begin.push_back(static_cast<std::uint32_t>(n));
}

void TunedGrid::sweep(int rings, double r)
{
    m_found.clear();
    const std::uint32_t cells = static_cast<std::uint32_t>(m_cell_key.size()) - 1;
    const std::uint32_t dz = m_dims[2], dyz = m_dims[1] * m_dims[2];
    // The forward rows of three cells (z - 1 .. z + 1) at (dx, dy) = (0, 1), (1, -1), (1, 0),
    // (1, 1); with the own cell and its z + 1 neighbour, the 13 forward neighbours.
    const std::uint32_t row[4] = {dz, dyz - dz, dyz, dyz + dz};
    std::uint32_t lo[4] = {0, 0, 0, 0}, hi[4] = {0, 0, 0, 0};
    const double upper = r * r * detail::kFilterUpper;
    const std::uint32_t* key = m_cell_key.data();
    const std::uint32_t* begin = m_cell_begin.data();
    const double *px = m_px.data(), *py = m_py.data(), *pz = m_pz.data();
    const std::int32_t *pc = m_pc.data(), *pr = m_pr.data();
    m_hits.resize(m_px.size() + 1);
    std::uint32_t* hits = m_hits.data();
    for (std::uint32_t a = 0; a < cells; ++a) {
        const std::uint32_t k = key[a];
        std::uint32_t run_begin[5], run_end[5];
        run_end[0] = key[a + 1] == k + 1 ? begin[a + 2] : begin[a + 1];
        for (int o = 0; o < 4; ++o) {
            while (key[lo[o]] < k + row[o] - 1) ++lo[o];
            if (hi[o] < lo[o]) hi[o] = lo[o];
            while (key[hi[o]] <= k + row[o] + 1) ++hi[o];
            run_begin[o + 1] = begin[lo[o]];
            run_end[o + 1] = begin[hi[o]];
        }
        for (std::uint32_t s = begin[a]; s < begin[a + 1]; ++s) {
            const double xs = px[s], ys = py[s], zs = pz[s];
            const std::int32_t cs = pc[s], rs = pr[s];
            run_begin[0] = s + 1;
            // Branch-free: every pair's index is written, and kept (the count advanced) when it
            // is a non-neighbour pair inside the filter's upper bound; the rare kept ones are
            // then decided exactly.
            std::uint32_t kept = 0;
            for (int o = 0; o < 5; ++o)
                for (std::uint32_t t = run_begin[o]; t < run_end[o]; ++t) {
                    const double dx = xs - px[t], dy = ys - py[t], dzz = zs - pz[t];
                    const bool near = dx * dx + dy * dy + dzz * dzz <= upper;
                    const bool apart = (std::abs(cs - pc[t]) > rings) | (std::abs(rs - pr[t]) > rings);
                    hits[kept] = t;
                    kept += static_cast<std::uint32_t>(near & apart);
                }
            for (std::uint32_t h = 0; h < kept; ++h) {
                const std::uint32_t t = hits[h];
                if (closer_than_in_range(Vec3(xs, ys, zs), Vec3(px[t], py[t], pz[t]), r))
                    m_found.push_back(make_pair_canonical(m_id[s], m_id[t]));
            }
        }
    }
}

void TunedGrid::sort_pairs(std::vector<ParticlePair>& out)
{
    const std::size_t m = m_found.size();
    const std::size_t n = m_key.size();
    out.resize(m);
    m_run.assign(n + 1, 0u);
    for (const ParticlePair& q : m_found) ++m_run[q.i + 1];
    for (std::size_t i = 0; i < n; ++i) m_run[i + 1] += m_run[i];
    for (const ParticlePair& q : m_found) {
        out[m_run[q.i]++] = q;
    }
    // m_run[i] is now the end of run i, and the start of run i + 1.
    std::uint32_t run_start = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t run_end = m_run[i];
        if (run_end - run_start > 16) {
            std::sort(out.begin() + run_start, out.begin() + run_end);
            run_start = run_end;
            continue;
        }
        for (std::uint32_t k = run_start + 1; k < run_end; ++k) {
            const ParticlePair q = out[k];
            std::uint32_t at = k;
            while (at > run_start && out[at - 1].j > q.j) {
                out[at] = out[at - 1];
                --at;
            }
            out[at] = q;
        }
        run_start = run_end;
    }
}

}  // namespace fixdec::bench
