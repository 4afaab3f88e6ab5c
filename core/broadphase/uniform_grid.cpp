// Uniform grid with cell edge r: particles sorted by cell key (counting or radix sort,
// sorted_cell_grid.hpp), their positions and grid coordinates gathered in cell order so that each
// cell is a contiguous run, and every pair in the same or one of the 13 forward neighbouring cells
// tested: per particle five runs of slots (its own cell with the next one in z, and four rows of
// three cells; SortedCellGrid::for_each_cell_forward_runs). The pair loop is branch-free: each
// pair's slot is written and kept when it is a non-neighbour pair inside the narrow test's filter
// bound, and only the kept ones go to the exact test. Cells are r (1 + 2^-20) wide so that
// rounding in the cell index can never put a contact pair two cells apart (sorted_cell_grid.hpp).
// Measured against the tuned reference grid of bench/tuned_grid.hpp (BM_tuned_grid).
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/grid_coordinates.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/broadphase/sorted_cell_grid.hpp"
#include "core/geometry/exact_distance.hpp"

#include <array>
#include <cstdlib>

namespace fixdec::broadphase_backends {

namespace {

class UniformGridBroadphase final : public ScanningBroadphase {
public:
    std::string_view name() const override { return "grid"; }

protected:
    void find(const BroadphaseInput& in, const InputScan& scan, std::vector<ParticlePair>& contacts,
              BroadphaseStats& stats) override
    {
        const Positions& x = *in.x;
        const double r = in.thickness;
        const std::uint32_t n = scan.count;
        m_coords.update(in.grid, n);
        m_grid.build(n, scan.lo, scan.hi, r * (1.0 + 0x1p-20), [&](std::uint32_t k) { return Vec3(x.col(k)); });

        // Positions and grid coordinates gathered in cell order: the pair loops read memory
        // sequentially.
        const std::uint32_t* order = m_grid.order().data();
        m_px.resize(n);
        m_py.resize(n);
        m_pz.resize(n);
        m_pc.resize(n);
        m_pr.resize(n);
        m_kept.resize(n);
        const double* xd = x.data();
        for (std::uint32_t s = 0; s < n; ++s) {
            const std::uint32_t p = order[s];
            m_px[s] = xd[3 * static_cast<std::size_t>(p)];
            m_py[s] = xd[3 * static_cast<std::size_t>(p) + 1];
            m_pz[s] = xd[3 * static_cast<std::size_t>(p) + 2];
            m_pc[s] = m_coords.col(p);
            m_pr[s] = m_coords.row(p);
        }
        std::uint64_t candidates = 0;
        m_grid.for_each_cell_forward_runs([&](std::uint32_t a, const SortedCellGrid::ForwardRuns& runs) {
            candidates += cell_pairs(m_grid.begin(a), m_grid.end(a), runs, in.neighbour_rings, in.thickness, contacts);
        });
        stats.candidates = candidates;
        m_sorter.sort(contacts, n);
    }

private:
    // The pairs of cell slots [s0, s1) with its forward runs: appends the contacts, returns the
    // number of non-neighbour pairs tested. Everything the loop reads is local, so nothing it
    // stores can alias it.
    std::uint64_t cell_pairs(std::uint32_t s0, std::uint32_t s1, const SortedCellGrid::ForwardRuns& runs,
                             const int rings, const double r, std::vector<ParticlePair>& contacts)
    {
        const double *px = m_px.data(), *py = m_py.data(), *pz = m_pz.data();
        const int *pc = m_pc.data(), *pr = m_pr.data();
        const std::uint32_t* order = m_grid.order().data();
        std::uint32_t* kept = m_kept.data();
        const std::array<std::uint32_t, 5> begin = runs.begin, end = runs.end;
        // The filter's upper bound (compare_distance_in_range): beyond it a pair is never closer
        // than r; the kept pairs are decided by the exact test.
        const double upper = r * r * detail::kFilterUpper;
        std::uint64_t candidates = 0;
        for (std::uint32_t s = s0; s < s1; ++s) {
            const double xs = px[s], ys = py[s], zs = pz[s];
            const int cs = pc[s], rs = pr[s];
            std::uint32_t count = 0;
            for (int o = 0; o < 5; ++o)
                for (std::uint32_t t = o == 0 ? s + 1 : begin[o]; t < end[o]; ++t) {
                    const double dx = xs - px[t], dy = ys - py[t], dz = zs - pz[t];
                    const bool near = dx * dx + dy * dy + dz * dz <= upper;
                    const bool apart = (std::abs(cs - pc[t]) > rings) | (std::abs(rs - pr[t]) > rings);
                    candidates += static_cast<std::uint64_t>(apart);
                    kept[count] = t;
                    count += static_cast<std::uint32_t>(near & apart);
                }
            for (std::uint32_t h = 0; h < count; ++h) {
                const std::uint32_t t = kept[h];
                if (closer_than_in_range(Vec3(xs, ys, zs), Vec3(px[t], py[t], pz[t]), r))
                    contacts.push_back(make_pair_canonical(order[s], order[t]));
            }
        }
        return candidates;
    }

    GridCoordinates m_coords;
    SortedCellGrid m_grid;
    std::vector<double> m_px, m_py, m_pz;  // in cell order
    std::vector<int> m_pc, m_pr;
    std::vector<std::uint32_t> m_kept;  // one particle's partners inside the filter bound
    ContactSorter m_sorter;
};

}  // namespace

std::unique_ptr<Broadphase> make_uniform_grid(const BroadphaseConfig&)
{
    return std::make_unique<UniformGridBroadphase>();
}

}  // namespace fixdec::broadphase_backends
