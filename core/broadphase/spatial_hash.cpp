// Optimized spatial hashing (Teschner et al. 2003): cells of edge r hashed with the primes
// 73856093, 19349663, 83492791 into a table of 2N + 1 buckets. Each particle queries its own cell
// and the 13 forward neighbouring cells; a bucket may hold particles of other cells (hash
// collisions), so every entry's cell is compared first: collisions neither add pair tests nor
// report a pair twice.
//
// The care a grid gets (uniform_grid.cpp): the table is one counting sort of the particles by
// bucket, each entry one record (packed cell key, position, grid coordinates) in bucket order, so
// a bucket is one contiguous run; the queries run in particle order; the reduction modulo the
// table size is Lemire's fastmod (a multiplication, not a division); entries of other cells are
// skipped first, and the rest of the pair loop is branch-free (an entry is kept when it is no
// neighbour and inside the narrow test's filter bound, and only the kept ones go to the exact
// test); grid coordinates are cached.
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/grid_coordinates.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/broadphase/sorted_cell_grid.hpp"
#include "core/geometry/exact_distance.hpp"

#include <array>
#include <cmath>
#include <cstdlib>

namespace fixdec::broadphase_backends {

namespace {

__extension__ typedef unsigned __int128 Uint128;

// Cell coordinates packed 21 bits each (x high, z low), each biased by one so that a neighbour's
// coordinates (-1 .. +1 away) stay inside their field: a neighbour's key is the key plus the
// packed offset.
constexpr int kFieldBits = 21;
constexpr std::int64_t kFieldMask = (std::int64_t{1} << kFieldBits) - 1;
// Cells per axis: the grid's limit less one, so that a biased neighbour coordinate fits its field.
constexpr double kTopCell = static_cast<double>(SortedCellGrid::kMaxCellsPerAxis - 1);

class SpatialHashBroadphase final : public ScanningBroadphase {
public:
    std::string_view name() const override { return "spatial-hash"; }

protected:
    void find(const BroadphaseInput& in, const InputScan& scan, std::vector<ParticlePair>& contacts,
              BroadphaseStats& stats) override
    {
        const Positions& x = *in.x;
        const std::uint32_t n = scan.count;
        // The table size 2n + 1 and fastmod's divisor must fit in 32 bits.
        if (n > (std::uint32_t{1} << 31) - 1)
            throw InputError("broadphase 'spatial-hash': more than 2^31 - 1 particles are not supported");
        m_coords.update(in.grid, n);
        // Same cell edge as the uniform grid (see sorted_cell_grid.hpp).
        const double inv_cell = 1.0 / (in.thickness * (1.0 + 0x1p-20));
        m_table_size = 2 * n + 1;
        m_fastmod = ~std::uint64_t{0} / m_table_size + 1;

        m_key.resize(n);
        m_bucket_of.resize(n);
        m_bucket_begin.assign(static_cast<std::size_t>(m_table_size) + 1, 0u);
        const double* xd = x.data();
        for (std::uint32_t p = 0; p < n; ++p) {
            std::array<std::int64_t, 3> c{};
            for (int a = 0; a < 3; ++a) {
                const double f = std::floor((xd[3 * static_cast<std::size_t>(p) + a] - scan.lo[a]) * inv_cell);
                c[a] = static_cast<std::int64_t>(f < kTopCell ? f : kTopCell);
            }
            m_key[p] = pack(c[0] + 1, c[1] + 1, c[2] + 1);
            m_bucket_of[p] = hash(c[0], c[1], c[2]);
            ++m_bucket_begin[m_bucket_of[p] + 1];
        }
        for (std::uint32_t b = 0; b < m_table_size; ++b) m_bucket_begin[b + 1] += m_bucket_begin[b];
        // Entries in bucket order (particles of one bucket in ascending id), structure of arrays.
        m_entries.resize(n);
        m_entry_of.resize(n);
        m_kept.resize(n);
        m_fill.assign(m_bucket_begin.begin(), m_bucket_begin.end() - 1);
        for (std::uint32_t p = 0; p < n; ++p) {
            const std::uint32_t e = m_fill[m_bucket_of[p]]++;
            m_entries[e] = Entry{m_key[p],
                                 {xd[3 * static_cast<std::size_t>(p)], xd[3 * static_cast<std::size_t>(p) + 1],
                                  xd[3 * static_cast<std::size_t>(p) + 2]},
                                 m_coords.col(p),
                                 m_coords.row(p),
                                 p};
            m_entry_of[p] = e;
        }

        const int rings = in.neighbour_rings;
        const double r = in.thickness;
        const double upper = r * r * detail::kFilterUpper;
        const Entry* entries = m_entries.data();
        const std::uint32_t* begin = m_bucket_begin.data();
        std::uint32_t* kept = m_kept.data();
        std::uint64_t candidates = 0;
        // Queries in particle order: consecutive particles are close on the cloth, hence mostly
        // in space, so their target buckets are still in cache (bucket order is random in space).
        for (std::uint32_t p = 0; p < n; ++p) {
            const std::uint32_t e = m_entry_of[p];
            const Entry& query = entries[e];
            const std::uint64_t key = query.key;
            const std::int64_t cx = static_cast<std::int64_t>(key >> (2 * kFieldBits)) - 1;
            const std::int64_t cy = static_cast<std::int64_t>((key >> kFieldBits) & kFieldMask) - 1;
            const std::int64_t cz = static_cast<std::int64_t>(key & kFieldMask) - 1;
            const double xs = query.x[0], ys = query.x[1], zs = query.x[2];
            const int cs = query.col, rs = query.row;
            std::uint32_t count = 0;
            for (int o = 0; o < 14; ++o) {
                const std::int64_t dx = kOffsets[o][0], dy = kOffsets[o][1], dz = kOffsets[o][2];
                const std::uint64_t target = key + static_cast<std::uint64_t>(pack(dx, dy, dz));
                const std::uint32_t b = hash(cx + dx, cy + dy, cz + dz);
                // Own cell: the entries after this one (the cell's entries share its bucket).
                for (std::uint32_t f = o == 0 ? e + 1 : begin[b]; f < begin[b + 1]; ++f) {
                    const Entry& other = entries[f];
                    // Entries of other cells (collisions) are skipped before any arithmetic.
                    if (other.key != target) continue;
                    const double ddx = xs - other.x[0], ddy = ys - other.x[1], ddz = zs - other.x[2];
                    const bool near = ddx * ddx + ddy * ddy + ddz * ddz <= upper;
                    const bool apart = (std::abs(cs - other.col) > rings) | (std::abs(rs - other.row) > rings);
                    candidates += static_cast<std::uint64_t>(apart);
                    kept[count] = f;
                    count += static_cast<std::uint32_t>(apart & near);
                }
            }
            for (std::uint32_t h = 0; h < count; ++h) {
                const std::uint32_t f = kept[h];
                const Entry& other = entries[f];
                if (closer_than_in_range(Vec3(xs, ys, zs), Vec3(other.x[0], other.x[1], other.x[2]), r))
                    contacts.push_back(make_pair_canonical(p, other.particle));
            }
        }
        stats.candidates = candidates;
        m_sorter.sort(contacts, n);
    }

private:
    // Offsets may be negative: two's complement addition of the packed offset moves each field by
    // its own offset, as no field leaves [0, 2^21).
    static std::int64_t pack(std::int64_t x, std::int64_t y, std::int64_t z)
    {
        return x * (std::int64_t{1} << (2 * kFieldBits)) + y * (std::int64_t{1} << kFieldBits) + z;
    }

    // Teschner et al.'s hash of a cell, reduced modulo the table size by Lemire's fastmod on the
    // hash folded to 32 bits.
    std::uint32_t hash(std::int64_t x, std::int64_t y, std::int64_t z) const
    {
        const std::uint64_t h = (static_cast<std::uint64_t>(x) * 73856093u) ^
                                (static_cast<std::uint64_t>(y) * 19349663u) ^
                                (static_cast<std::uint64_t>(z) * 83492791u);
        const auto h32 = static_cast<std::uint32_t>(h ^ (h >> 32));
        const std::uint64_t low = m_fastmod * h32;
        return static_cast<std::uint32_t>((static_cast<Uint128>(low) * m_table_size) >> 64);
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

    std::uint32_t m_table_size = 1;
    std::uint64_t m_fastmod = 0;  // ceil(2^64 / table size)
    GridCoordinates m_coords;
    std::vector<std::uint64_t> m_key;  // per particle: packed cell key
    std::vector<std::uint32_t> m_bucket_of;
    std::vector<std::uint32_t> m_bucket_begin;
    std::vector<std::uint32_t> m_fill;
    // Entries in bucket order.
    // An entry holds all a pair test reads, in one 48-byte record: a bucket's run of entries
    // touches as few cache lines as it can (bucket order is random in space).
    struct Entry {
        std::uint64_t key;
        double x[3];
        int col, row;
        std::uint32_t particle;
    };
    std::vector<Entry> m_entries;
    std::vector<std::uint32_t> m_entry_of;  // per particle: its entry
    std::vector<std::uint32_t> m_kept;      // one entry's partners inside the filter bound
    ContactSorter m_sorter;
};

}  // namespace

std::unique_ptr<Broadphase> make_spatial_hash(const BroadphaseConfig&)
{
    return std::make_unique<SpatialHashBroadphase>();
}

}  // namespace fixdec::broadphase_backends
