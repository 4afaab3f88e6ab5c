// FixDeC as the seed describes it (design/algorithms.md "FixDeC", seed Figs. 6-8), kept as the
// baseline the engineered `fixdec` backend is measured against:
//   - centroids on a grid stride s (centroid_stride, default 2k + 1) starting at (k, k), the last
//     one clamped onto the grid, so with the default stride the clusters tile the grid;
//   - cluster = the grid patch of Chebyshev radius k around its centroid (clipped at the edges);
//   - sphere of the fixed radius R = k * SL_max around the centroid's current position, no refit;
//   - border clusters: clusters whose sphere comes within r of another cluster's sphere, found
//     by an all-pairs cluster-vs-cluster test as in the seed;
//   - noise points: particles in no border cluster (skipped);
//   - pairs: every non-neighbour particle pair of two touching clusters, and, as the rule for the
//     case the seed leaves open, the non-neighbour pairs inside every cluster (a patch can fold
//     onto itself; a sphere always meets itself);
//   - bound_violations: particles farther than R from a centroid of a cluster holding them. The
//     seed has no remedy: a violation can hide a contact, and this backend then misses it (that
//     is what the harness measures). A stride above 2k + 1 is refused: the particles between
//     patches would belong to no cluster and never be tested, with no violation reported.
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/geometry/exact_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace fixdec::broadphase_backends {

namespace {

class FixdecSeedBroadphase final : public Broadphase {
public:
    explicit FixdecSeedBroadphase(const BroadphaseConfig& config) : m_k(config.k), m_stride(config.centroid_stride)
    {
        if (m_k < 1) throw InputError("fixdec-seed: k must be >= 1");
        if (m_stride < 0) throw InputError("fixdec-seed: centroid_stride must be >= 0 (0: 2k + 1)");
        if (m_stride == 0) m_stride = 2 * m_k + 1;
        // Wider strides leave particles between the patches in no cluster: their contacts would be
        // missed with no bound violation to explain them (252 of 672 on an accordion fold).
        if (m_stride > 2 * m_k + 1)
            throw InputError("fixdec-seed: centroid_stride " + std::to_string(m_stride) +
                             " is above 2k + 1 = " + std::to_string(2 * m_k + 1) + " (k = " + std::to_string(m_k) +
                             "): particles between the patches would belong to no cluster and never be tested");
    }

    std::string_view name() const override { return "fixdec-seed"; }

    void find_contacts(const BroadphaseInput& in, std::vector<ParticlePair>& contacts, BroadphaseStats& stats) override
    {
        contacts.clear();
        stats = BroadphaseStats{};
        const InputScan scan = scan_input(in, name());
        if (!std::isfinite(in.max_spring_length) || in.max_spring_length < 0.0 ||
            in.max_spring_length > kBroadphaseMaxThickness)
            throw InputError("fixdec-seed: max_spring_length must be in [0, 2^400]");
        if (!scan.any_contact_possible) return;
        const Positions& x = *in.x;
        const GridTopology& g = in.grid;
        const double radius = m_k * in.max_spring_length;
        const double r = in.thickness;
        const int rings = in.neighbour_rings;

        // Clusters: centroid (ci, cj) and the clipped patch around it.
        centroid_axis(g.nx, m_cols);
        centroid_axis(g.ny, m_rows);
        m_clusters.clear();
        for (int cj : m_rows)
            for (int ci : m_cols)
                m_clusters.push_back({g.index(ci, cj), std::max(0, ci - m_k), std::min(g.nx - 1, ci + m_k),
                                      std::max(0, cj - m_k), std::min(g.ny - 1, cj + m_k)});
        const std::size_t c_count = m_clusters.size();
        stats.clusters = c_count;

        // Bound check: every member against its centroid's fixed sphere.
        m_violating.assign(scan.count, 0);
        for (const Cluster& c : m_clusters) {
            const Vec3 centre = x.col(c.centroid);
            for (int j = c.j0; j <= c.j1; ++j)
                for (int i = c.i0; i <= c.i1; ++i) {
                    const std::uint32_t p = g.index(i, j);
                    if (compare_distance(x.col(p), centre, radius) > 0) m_violating[p] = 1;
                }
        }
        for (char v : m_violating) stats.bound_violations += v;

        // Border clusters: the seed's all-pairs sphere test, |ca - cb| < 2R + r.
        m_touching.clear();
        m_border.assign(c_count, 0);
        // Rounded outward: a rounded-down 2R + r would call spheres apart that touch within r.
        const double reach = std::nextafter(2.0 * radius + r, std::numeric_limits<double>::infinity());
        for (std::size_t a = 0; a < c_count; ++a)
            for (std::size_t b = a + 1; b < c_count; ++b)
                if (closer_than(x.col(m_clusters[a].centroid), x.col(m_clusters[b].centroid), reach)) {
                    m_touching.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)});
                    m_border[a] = m_border[b] = 1;
                }
        m_in_border.assign(scan.count, 0);
        for (std::size_t c = 0; c < c_count; ++c) {
            if (!m_border[c]) continue;
            ++stats.border_clusters;
            const Cluster& cl = m_clusters[c];
            for (int j = cl.j0; j <= cl.j1; ++j)
                for (int i = cl.i0; i <= cl.i1; ++i) m_in_border[g.index(i, j)] = 1;
        }
        for (char v : m_in_border) stats.noise_points += v ? 0 : 1;

        auto test = [&](std::uint32_t p, std::uint32_t q) {
            if (p == q || g.are_neighbours(p, q, rings)) return;
            ++stats.candidates;
            if (closer_than_in_range(x.col(p), x.col(q), r)) contacts.push_back(make_pair_canonical(p, q));
        };
        for (const Cluster& c : m_clusters)
            for_each_member(c, g, [&](std::uint32_t p) {
                for_each_member(c, g, [&](std::uint32_t q) {
                    if (p < q) test(p, q);
                });
            });
        for (const ParticlePair& t : m_touching)
            for_each_member(m_clusters[t.i], g, [&](std::uint32_t p) {
                for_each_member(m_clusters[t.j], g, [&](std::uint32_t q) { test(p, q); });
            });

        m_sorter.sort(contacts, scan.count);
        // Overlapping patches (stride < 2k + 1) can test a pair more than once.
        contacts.erase(std::unique(contacts.begin(), contacts.end()), contacts.end());
    }

private:
    struct Cluster {
        std::uint32_t centroid;
        int i0, i1, j0, j1;  // inclusive patch
    };

    void centroid_axis(int n, std::vector<int>& out) const
    {
        out.clear();
        for (int c = m_k; c - m_k < n; c += m_stride) out.push_back(std::min(c, n - 1));
    }

    template <class F>
    static void for_each_member(const Cluster& c, const GridTopology& g, F&& f)
    {
        for (int j = c.j0; j <= c.j1; ++j)
            for (int i = c.i0; i <= c.i1; ++i) f(g.index(i, j));
    }

    int m_k;
    int m_stride;
    std::vector<int> m_cols, m_rows;
    std::vector<Cluster> m_clusters;
    std::vector<char> m_violating;
    std::vector<char> m_border;
    std::vector<char> m_in_border;
    std::vector<ParticlePair> m_touching;
    ContactSorter m_sorter;
};

}  // namespace

std::unique_ptr<Broadphase> make_fixdec_seed(const BroadphaseConfig& config)
{
    return std::make_unique<FixdecSeedBroadphase>(config);
}

}  // namespace fixdec::broadphase_backends
