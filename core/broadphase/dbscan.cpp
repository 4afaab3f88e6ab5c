// The seed's comparison method: density-based grouping of the particles (DBSCAN-style), then
// brute force inside each group.
//
// Region queries use a sorted-key grid of cell eps, eps = max(dbscan_eps, r) (0: r); an eps below
// the thickness would make the grouping unsound and is raised to r. Like every backend this one is
// topology-aware: grid neighbours (Chebyshev distance <= rings) are never pair-tested and are not
// eps-neighbours either.
//
// Soundness: plain DBSCAN assigns a border point to one cluster only and drops noise points, so
// two noise points, or a border point and a core point of another cluster, can be a contact
// that no group holds. Here the groups are the connected components of the whole eps-graph
// (single linkage): every contact pair (distance < r <= eps) is an edge of that graph, so both
// ends are in one group and the brute force inside it finds the pair. DBSCAN's core / border /
// noise classification (min_points) is kept for the statistics only.
//
// Statistics: clusters = groups of two or more particles (the groups brute-forced);
// border_clusters = those groups holding at least one core particle (DBSCAN's clusters);
// noise_points = DBSCAN noise (neither core nor within eps of a core); candidates = the region
// query tests plus the brute-force tests.
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/broadphase/sorted_cell_grid.hpp"
#include "core/geometry/exact_distance.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fixdec::broadphase_backends {

namespace {

class DbscanBroadphase final : public ScanningBroadphase {
public:
    explicit DbscanBroadphase(const BroadphaseConfig& config)
        : m_eps(config.dbscan_eps), m_min_points(config.dbscan_min_points)
    {
        if (!std::isfinite(m_eps) || m_eps < 0.0) throw InputError("dbscan: dbscan_eps must be finite and >= 0");
        if (m_min_points < 1) throw InputError("dbscan: dbscan_min_points must be >= 1");
    }

    std::string_view name() const override { return "dbscan"; }

protected:
    void find(const BroadphaseInput& in, const InputScan& scan, std::vector<ParticlePair>& contacts,
              BroadphaseStats& stats) override
    {
        const Positions& x = *in.x;
        const std::uint32_t n = scan.count;
        const double r = in.thickness;
        const double eps = std::max(m_eps, r);
        if (eps > kBroadphaseMaxThickness) throw InputError("dbscan: dbscan_eps above the supported range 2^400");
        const int rings = in.neighbour_rings;

        // 1. Region queries: every eps-edge between non-neighbours, with neighbour counts.
        m_grid.build(n, scan.lo, eps * (1.0 + 0x1p-20), [&](std::uint32_t k) { return Vec3(x.col(k)); });
        m_degree.assign(n, 0u);
        m_edges.clear();
        const auto& order = m_grid.order();
        auto query = [&](std::uint32_t a, std::uint32_t b) {
            if (in.grid.are_neighbours(a, b, rings)) return;
            ++stats.candidates;
            if (!closer_than_in_range(x.col(a), x.col(b), eps)) return;
            ++m_degree[a];
            ++m_degree[b];
            m_edges.push_back(make_pair_canonical(a, b));
        };
        m_grid.for_each_forward_cell_pair([&](std::uint32_t ca, std::uint32_t cb) {
            for (std::uint32_t sa = m_grid.begin(ca); sa < m_grid.end(ca); ++sa)
                for (std::uint32_t sb = (ca == cb ? sa + 1 : m_grid.begin(cb)); sb < m_grid.end(cb); ++sb)
                    query(order[sa], order[sb]);
        });

        // 2. Single-linkage groups: union-find over every eps-edge.
        m_parent.resize(n);
        std::iota(m_parent.begin(), m_parent.end(), 0u);
        for (const ParticlePair& e : m_edges) unite(e.i, e.j);

        // DBSCAN classification, for the statistics.
        m_is_core.assign(n, 0);
        m_near_core.assign(n, 0);
        for (std::uint32_t p = 0; p < n; ++p) m_is_core[p] = m_degree[p] >= static_cast<std::uint32_t>(m_min_points);
        for (const ParticlePair& e : m_edges) {
            if (m_is_core[e.i]) m_near_core[e.j] = 1;
            if (m_is_core[e.j]) m_near_core[e.i] = 1;
        }

        // 3. Members of each group, contiguous (counting sort by root).
        m_group_begin.assign(n + 1, 0u);
        for (std::uint32_t p = 0; p < n; ++p) ++m_group_begin[find(p) + 1];
        for (std::uint32_t g = 0; g < n; ++g) m_group_begin[g + 1] += m_group_begin[g];
        m_members.resize(n);
        m_fill.assign(m_group_begin.begin(), m_group_begin.end() - 1);
        for (std::uint32_t p = 0; p < n; ++p) m_members[m_fill[find(p)]++] = p;

        // 4. Brute force inside each group of two or more.
        for (std::uint32_t g = 0; g < n; ++g) {
            const std::uint32_t b0 = m_group_begin[g], b1 = m_group_begin[g + 1];
            if (b1 - b0 < 2) {
                if (b1 - b0 == 1 && !m_is_core[m_members[b0]] && !m_near_core[m_members[b0]]) ++stats.noise_points;
                continue;
            }
            ++stats.clusters;
            bool has_core = false;
            for (std::uint32_t s = b0; s < b1; ++s) {
                const std::uint32_t p = m_members[s];
                has_core = has_core || m_is_core[p];
                if (!m_is_core[p] && !m_near_core[p]) ++stats.noise_points;
                for (std::uint32_t t = s + 1; t < b1; ++t) {
                    const std::uint32_t q = m_members[t];
                    if (in.grid.are_neighbours(p, q, rings)) continue;
                    ++stats.candidates;
                    if (closer_than_in_range(x.col(p), x.col(q), r)) contacts.push_back(make_pair_canonical(p, q));
                }
            }
            if (has_core) ++stats.border_clusters;
        }
        m_sorter.sort(contacts, n);
    }

private:
    std::uint32_t find(std::uint32_t p)
    {
        while (m_parent[p] != p) {
            m_parent[p] = m_parent[m_parent[p]];
            p = m_parent[p];
        }
        return p;
    }
    void unite(std::uint32_t a, std::uint32_t b)
    {
        a = find(a);
        b = find(b);
        if (a != b) m_parent[std::max(a, b)] = std::min(a, b);
    }

    double m_eps;
    int m_min_points;
    SortedCellGrid m_grid;
    std::vector<std::uint32_t> m_degree;
    std::vector<ParticlePair> m_edges;
    std::vector<std::uint32_t> m_parent;
    std::vector<char> m_is_core;
    std::vector<char> m_near_core;
    std::vector<std::uint32_t> m_group_begin;
    std::vector<std::uint32_t> m_fill;
    std::vector<std::uint32_t> m_members;
    ContactSorter m_sorter;
};

}  // namespace

std::unique_ptr<Broadphase> make_dbscan(const BroadphaseConfig& config)
{
    return std::make_unique<DbscanBroadphase>(config);
}

}  // namespace fixdec::broadphase_backends
