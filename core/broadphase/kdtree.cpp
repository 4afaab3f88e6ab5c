// nanoflann KD-tree (1.4 API), rebuilt every call, one radius search per particle (in the tree's
// point order, into one reused result set that applies the narrow test directly). nanoflann's
// own distance arithmetic rounds, so the search radius is inflated by a relative 2^-30 (far above
// its rounding error) and every reported neighbour goes through the exact narrow test.
//
// candidates counts the pair distance tests nanoflann makes in its leaves (a counting L2
// metric): every evaluation of a non-neighbour pair, in both directions (each pair can be met
// from either particle's search; the tree cannot skip one). The radius search is what culls
// here, so its distance tests are the pair tests; the exact test of a reported pair repeats one.
// The counting is not free: on the crumpled 128 x 128 benchmark a call took 20-30% longer with it
// than with nanoflann's own L2 adaptor (14-15 ms -> 18-20 ms, same runs), and kdtree's times
// include it.
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/grid_coordinates.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/geometry/exact_distance.hpp"

#include <nanoflann.hpp>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <utility>
#include <vector>

namespace fixdec::broadphase_backends {

namespace {

// A particle as the tree reads it: position and grid cell in one half cache line, so that the
// counting below costs no extra memory traffic.
struct alignas(32) PackedPoint {
    double x[3];
    std::int32_t col, row;
};

// nanoflann dataset adaptor over the packed particles, with the pair-test count of the current
// query.
struct PositionsAdaptor {
    const std::vector<PackedPoint>* points = nullptr;
    int rings = 0;
    std::int32_t query_col = 0, query_row = 0;  // the current query particle's grid cell
    // Eight counters, chosen by the index, so that consecutive leaf evaluations do not all chain
    // through one read-modify-write.
    mutable std::array<std::uint64_t, 8> pair_tests{};

    // Branch-free: the outcome is unpredictable.
    void count(std::size_t idx) const
    {
        const PackedPoint& c = (*points)[idx];
        const bool neighbour = std::abs(c.col - query_col) <= rings && std::abs(c.row - query_row) <= rings;
        pair_tests[idx & 7] += static_cast<std::uint64_t>(!neighbour);  // a particle is its own neighbour
    }
    std::uint64_t total() const
    {
        std::uint64_t sum = 0;
        for (std::uint64_t c : pair_tests) sum += c;
        return sum;
    }
    std::size_t kdtree_get_point_count() const { return points ? points->size() : 0; }
    double kdtree_get_pt(std::size_t idx, std::size_t dim) const { return (*points)[idx].x[dim]; }
    template <class BBox>
    bool kdtree_get_bbox(BBox&) const
    {
        return false;
    }
};

// nanoflann's L2_Simple_Adaptor, counting the leaf evaluations (evalMetric) it is asked for.
struct CountingL2 {
    using ElementType = double;
    using DistanceType = double;
    const PositionsAdaptor& data;
    explicit CountingL2(const PositionsAdaptor& d) : data(d) {}
    double evalMetric(const double* a, std::size_t idx, std::size_t size) const
    {
        data.count(idx);
        double result = 0.0;
        for (std::size_t k = 0; k < size; ++k) {
            const double diff = a[k] - data.kdtree_get_pt(idx, k);
            result += diff * diff;
        }
        return result;
    }
    template <class U, class V>
    double accum_dist(U a, V b, std::size_t) const
    {
        return (a - b) * (a - b);
    }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<CountingL2, PositionsAdaptor, 3, std::size_t>;

// nanoflann result set (the RadiusResultSet interface) that decides each reported neighbour on
// the spot, instead of collecting the neighbours into a vector first: a pair is kept from its
// smaller index only, when it is no neighbour and the exact narrow test accepts it.
struct ContactCollector {
    const std::vector<PackedPoint>* points = nullptr;
    int rings = 0;
    double r = 0.0;
    double radius_sq = 0.0;  // r^2 inflated (nanoflann's distances round)
    std::vector<ParticlePair>* contacts = nullptr;
    std::uint32_t query = 0;

    double worstDist() const { return radius_sq; }
    bool full() const { return true; }
    bool addPoint(double /*dist*/, std::size_t index)
    {
        const auto q = static_cast<std::uint32_t>(index);
        if (q <= query) return true;
        const PackedPoint& a = (*points)[query];
        const PackedPoint& b = (*points)[q];
        if (std::abs(a.col - b.col) <= rings && std::abs(a.row - b.row) <= rings) return true;
        if (closer_than_in_range(Vec3(a.x[0], a.x[1], a.x[2]), Vec3(b.x[0], b.x[1], b.x[2]), r))
            contacts->push_back({query, q});
        return true;
    }
};

class KdTreeBroadphase final : public ScanningBroadphase {
public:
    std::string_view name() const override { return "kdtree"; }

protected:
    void find(const BroadphaseInput& in, const InputScan& scan, std::vector<ParticlePair>& contacts,
              BroadphaseStats& stats) override
    {
        const Positions& x = *in.x;
        m_coords.update(in.grid, scan.count);
        m_points.resize(scan.count);
        for (std::uint32_t p = 0; p < scan.count; ++p)
            m_points[p] = PackedPoint{{x(0, p), x(1, p), x(2, p)}, m_coords.col(p), m_coords.row(p)};
        m_adaptor.points = &m_points;
        m_adaptor.rings = in.neighbour_rings;
        m_adaptor.pair_tests.fill(0);
        if (!m_index)
            m_index = std::make_unique<KdTree>(3, m_adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
        else
            m_index->buildIndex();

        const double r = in.thickness;
        ContactCollector collector{&m_points, in.neighbour_rings, r, r * r * (1.0 + 0x1p-30), &contacts};
        const nanoflann::SearchParams params(32, 0.0f, false);
        // Queries in the tree's own point order: consecutive queries are close in space, so they
        // walk the same nodes and leaves while those are in cache.
        for (const std::size_t index : m_index->vAcc) {
            const auto p = static_cast<std::uint32_t>(index);
            const PackedPoint& q = m_points[p];
            m_adaptor.query_col = q.col;
            m_adaptor.query_row = q.row;
            collector.query = p;
            m_index->findNeighbors(collector, q.x, params);
        }
        stats.candidates = m_adaptor.total();
        m_sorter.sort(contacts, scan.count);
    }

private:
    GridCoordinates m_coords;
    PositionsAdaptor m_adaptor;
    std::vector<PackedPoint> m_points;
    std::unique_ptr<KdTree> m_index;
    ContactSorter m_sorter;
};

}  // namespace

std::unique_ptr<Broadphase> make_kdtree(const BroadphaseConfig&) { return std::make_unique<KdTreeBroadphase>(); }

}  // namespace fixdec::broadphase_backends
