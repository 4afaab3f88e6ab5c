// nanoflann KD-tree (1.4 API), rebuilt every call, one radius search per particle. nanoflann's
// own distance arithmetic rounds, so the search radius is inflated by a relative 2^-30 (far above
// its rounding error) and every reported neighbour goes through the exact narrow test.
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/geometry/exact_distance.hpp"

#include <nanoflann.hpp>

#include <cstdlib>
#include <memory>
#include <utility>

namespace fixdec::broadphase_backends {

namespace {

// nanoflann dataset adaptor over the 3 x N position matrix.
struct PositionsAdaptor {
    const Positions* x = nullptr;
    std::size_t kdtree_get_point_count() const { return x ? static_cast<std::size_t>(x->cols()) : 0; }
    double kdtree_get_pt(std::size_t idx, std::size_t dim) const
    {
        return (*x)(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(idx));
    }
    template <class BBox>
    bool kdtree_get_bbox(BBox&) const
    {
        return false;
    }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PositionsAdaptor, double, std::size_t>,
                                                   PositionsAdaptor, 3, std::size_t>;

class KdTreeBroadphase final : public ScanningBroadphase {
public:
    std::string_view name() const override { return "kdtree"; }

protected:
    void find(const BroadphaseInput& in, const InputScan& scan, std::vector<ParticlePair>& contacts,
              BroadphaseStats& stats) override
    {
        const Positions& x = *in.x;
        m_adaptor.x = &x;
        if (!m_index)
            m_index = std::make_unique<KdTree>(3, m_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
        else
            m_index->buildIndex();

        const double r = in.thickness;
        const double search_radius_sq = r * r * (1.0 + 0x1p-30);
        const nanoflann::SearchParams params(32, 0.0f, false);
        const int rings = in.neighbour_rings;
        for (std::uint32_t p = 0; p < scan.count; ++p) {
            const double query[3] = {x(0, p), x(1, p), x(2, p)};
            m_found.clear();
            m_index->radiusSearch(query, search_radius_sq, m_found, params);
            const int pc = in.grid.col(p), pr = in.grid.row(p);
            for (const auto& [q_index, d2] : m_found) {
                const auto q = static_cast<std::uint32_t>(q_index);
                if (q <= p) continue;  // each pair once, from its smaller index
                if (std::abs(in.grid.col(q) - pc) <= rings && std::abs(in.grid.row(q) - pr) <= rings) continue;
                ++stats.candidates;
                if (closer_than_in_range(x.col(p), x.col(q), r)) contacts.push_back({p, q});
            }
        }
        m_sorter.sort(contacts, scan.count);
    }

private:
    PositionsAdaptor m_adaptor;
    std::unique_ptr<KdTree> m_index;
    std::vector<std::pair<std::size_t, double>> m_found;
    ContactSorter m_sorter;
};

} // namespace

std::unique_ptr<Broadphase> make_kdtree(const BroadphaseConfig&)
{
    return std::make_unique<KdTreeBroadphase>();
}

} // namespace fixdec::broadphase_backends
