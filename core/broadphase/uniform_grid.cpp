// Uniform grid with cell edge r: particles sorted by cell key, every pair in the same or one of
// the 13 forward neighbouring cells tested (the fastest off-the-shelf design measured; see
// design/measurements.md). Cells are r (1 + 2^-20) wide so that rounding in the cell index can
// never put a contact pair two cells apart (sorted_cell_grid.hpp).
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/broadphase/sorted_cell_grid.hpp"
#include "core/geometry/exact_distance.hpp"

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
        m_grid.build(scan.count, scan.lo, r * (1.0 + 0x1p-20), [&](std::uint32_t k) { return Vec3(x.col(k)); });

        // Positions and grid coordinates gathered in cell order: the pair loops read memory
        // sequentially.
        const auto& order = m_grid.order();
        m_pos.resize(scan.count);
        m_col.resize(scan.count);
        m_row.resize(scan.count);
        for (std::uint32_t s = 0; s < scan.count; ++s) {
            const std::uint32_t p = order[s];
            m_pos[s] = x.col(p);
            m_col[s] = in.grid.col(p);
            m_row[s] = in.grid.row(p);
        }
        const int rings = in.neighbour_rings;
        auto test = [&](std::uint32_t sa, std::uint32_t sb) {
            if (std::abs(m_col[sa] - m_col[sb]) <= rings && std::abs(m_row[sa] - m_row[sb]) <= rings) return;
            ++stats.candidates;
            if (closer_than_in_range(m_pos[sa], m_pos[sb], r))
                contacts.push_back(make_pair_canonical(order[sa], order[sb]));
        };
        m_grid.for_each_forward_cell_pair([&](std::uint32_t ca, std::uint32_t cb) {
            const std::uint32_t a0 = m_grid.begin(ca), a1 = m_grid.end(ca);
            if (ca == cb) {
                for (std::uint32_t sa = a0; sa < a1; ++sa)
                    for (std::uint32_t sb = sa + 1; sb < a1; ++sb) test(sa, sb);
                return;
            }
            const std::uint32_t b0 = m_grid.begin(cb), b1 = m_grid.end(cb);
            for (std::uint32_t sa = a0; sa < a1; ++sa)
                for (std::uint32_t sb = b0; sb < b1; ++sb) test(sa, sb);
        });
        m_sorter.sort(contacts, scan.count);
    }

private:
    SortedCellGrid m_grid;
    std::vector<Vec3> m_pos;
    std::vector<int> m_col;
    std::vector<int> m_row;
    ContactSorter m_sorter;
};

}  // namespace

std::unique_ptr<Broadphase> make_uniform_grid(const BroadphaseConfig&)
{
    return std::make_unique<UniformGridBroadphase>();
}

}  // namespace fixdec::broadphase_backends
