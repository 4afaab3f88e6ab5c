// Optimized spatial hashing (Teschner et al. 2003): cells of edge r hashed with the primes
// 73856093, 19349663, 83492791 into a table of about 2N buckets. Each particle queries its own
// cell and the 13 forward neighbouring cells; a bucket may hold particles of other cells (hash
// collisions), so every entry's cell is compared first: collisions neither add pair tests nor
// report a pair twice.
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/broadphase/sorted_cell_grid.hpp"
#include "core/geometry/exact_distance.hpp"

#include <array>
#include <cmath>
#include <cstdlib>

namespace fixdec::broadphase_backends {

namespace {

struct Cell {
    std::int64_t x, y, z;
    friend bool operator==(const Cell&, const Cell&) = default;
};

class SpatialHashBroadphase final : public ScanningBroadphase {
public:
    std::string_view name() const override { return "spatial-hash"; }

protected:
    void find(const BroadphaseInput& in, const InputScan& scan, std::vector<ParticlePair>& contacts,
              BroadphaseStats& stats) override
    {
        const Positions& x = *in.x;
        const std::uint32_t n = scan.count;
        // Same cell edge and clamping as the uniform grid (see sorted_cell_grid.hpp).
        const double inv_cell = 1.0 / (in.thickness * (1.0 + 0x1p-20));
        const double top = static_cast<double>(SortedCellGrid::kMaxCellsPerAxis);
        m_table_size = 2 * static_cast<std::uint64_t>(n) + 1;

        m_cell.resize(n);
        m_bucket_of.resize(n);
        m_bucket_begin.assign(m_table_size + 1, 0u);
        for (std::uint32_t p = 0; p < n; ++p) {
            const Vec3 t = (x.col(p) - scan.lo) * inv_cell;
            std::array<std::int64_t, 3> c{};
            for (int a = 0; a < 3; ++a) {
                const double f = std::floor(t[a]);
                c[a] = static_cast<std::int64_t>(f < top ? f : top);
            }
            m_cell[p] = {c[0], c[1], c[2]};
            m_bucket_of[p] = hash(m_cell[p]);
            ++m_bucket_begin[m_bucket_of[p] + 1];
        }
        for (std::uint64_t b = 0; b < m_table_size; ++b) m_bucket_begin[b + 1] += m_bucket_begin[b];
        // Each bucket's entries hold their cell, so scanning a bucket reads one contiguous run.
        m_entries.resize(n);
        m_fill.assign(m_bucket_begin.begin(), m_bucket_begin.end() - 1);
        for (std::uint32_t p = 0; p < n; ++p) m_entries[m_fill[m_bucket_of[p]]++] = {m_cell[p], p};

        const int rings = in.neighbour_rings;
        const double r = in.thickness;
        for (std::uint32_t p = 0; p < n; ++p) {
            const Cell cp = m_cell[p];
            const Vec3 xp = x.col(p);
            const int pc = in.grid.col(p), pr = in.grid.row(p);
            for (int o = 0; o < 14; ++o) {
                const Cell target{cp.x + kOffsets[o][0], cp.y + kOffsets[o][1], cp.z + kOffsets[o][2]};
                const std::uint64_t b = hash(target);
                for (std::uint32_t e = m_bucket_begin[b]; e < m_bucket_begin[b + 1]; ++e) {
                    if (!(m_entries[e].cell == target)) continue;
                    const std::uint32_t q = m_entries[e].particle;
                    if (o == 0 && q <= p) continue;  // own cell: each pair once
                    if (std::abs(in.grid.col(q) - pc) <= rings && std::abs(in.grid.row(q) - pr) <= rings) continue;
                    ++stats.candidates;
                    if (closer_than_in_range(xp, x.col(q), r)) contacts.push_back(make_pair_canonical(p, q));
                }
            }
        }
        m_sorter.sort(contacts, n);
    }

private:
    std::uint64_t hash(const Cell& c) const
    {
        const std::uint64_t h = (static_cast<std::uint64_t>(c.x) * 73856093u) ^
                                (static_cast<std::uint64_t>(c.y) * 19349663u) ^
                                (static_cast<std::uint64_t>(c.z) * 83492791u);
        return h % m_table_size;
    }

    // Own cell first, then the 13 forward neighbours: each unordered neighbouring cell pair once.
    static constexpr std::array<std::array<int, 3>, 14> kOffsets = {{
        {0, 0, 0},
        {0, 0, 1},
        {0, 1, -1},
        {0, 1, 0},
        {0, 1, 1},
        {1, -1, -1},
        {1, -1, 0},
        {1, -1, 1},
        {1, 0, -1},
        {1, 0, 0},
        {1, 0, 1},
        {1, 1, -1},
        {1, 1, 0},
        {1, 1, 1},
    }};

    std::uint64_t m_table_size = 1;
    std::vector<Cell> m_cell;
    std::vector<std::uint64_t> m_bucket_of;
    std::vector<std::uint32_t> m_bucket_begin;
    std::vector<std::uint32_t> m_fill;
    struct Entry {
        Cell cell;
        std::uint32_t particle;
    };
    std::vector<Entry> m_entries;
    ContactSorter m_sorter;
};

}  // namespace

std::unique_ptr<Broadphase> make_spatial_hash(const BroadphaseConfig&)
{
    return std::make_unique<SpatialHashBroadphase>();
}

}  // namespace fixdec::broadphase_backends
