#include "oracle/triangle_intersections.hpp"

#include "oracle/details/planar_rule.hpp"
#include "oracle/details/shared_vertices.hpp"
#include "oracle/exact_triangle_test.hpp"
#include "oracle/mesh_validation.hpp"

#include <algorithm>

namespace fixdec::oracle {

namespace {

// Chunk sizes of the parallel loops (triangles; candidate pairs, a few microseconds each).
constexpr std::size_t kTriangleGrain = 2048;
constexpr std::size_t kCandidateGrain = 1024;

// The filter in front of the rule: true only when the pair certainly does not count, decided
// by the semi-static orientation filter (details/plane_filter.hpp) with the same early outs the
// rule takes exactly (a triangle strictly on one side of the other's plane; for a shared edge,
// the four vertices not coplanar). Anything it cannot certify goes to the rule, so every verdict
// is the rule's. The orientation of a cyclic rotation of a triangle is the orientation of the
// triangle, so the plane prepared from (t0, t1, t2) serves every rotation the rule uses.
bool certainly_apart(const Positions& V, const Triangle& a, const Triangle& b, const FilteredPlane& pa,
                     const FilteredPlane& pb)
{
    auto side = [&](const FilteredPlane& plane, std::uint32_t i) {
        return filtered_orientation(plane, V(0, i), V(1, i), V(2, i));
    };
    const SharedVertices sv = shared_vertices(a, b);
    if (sv.count == 0) {
        const int s0 = side(pa, b[0]);
        if (s0 != 0 && side(pa, b[1]) == s0 && side(pa, b[2]) == s0) return true;
        const int t0 = side(pb, a[0]);
        return t0 != 0 && side(pb, a[1]) == t0 && side(pb, a[2]) == t0;
    }
    const int ia = sv.ia, ib = sv.ib;
    if (sv.count == 1) {
        const int s1 = side(pa, b[(ib + 1) % 3]);
        if (s1 != 0 && side(pa, b[(ib + 2) % 3]) == s1) return true;
        const int t1 = side(pb, a[(ia + 1) % 3]);
        return t1 != 0 && side(pb, a[(ia + 2) % 3]) == t1;
    }
    if (sv.count == 2) return side(pa, b[ib]) != 0 || side(pb, a[ia]) != 0;
    return false;
}

FilteredPlane plane_of(const Positions& V, const Triangle& t)
{
    return filtered_plane(V(0, t[0]), V(1, t[0]), V(2, t[0]), V(0, t[1]), V(1, t[1]), V(2, t[1]), V(0, t[2]),
                          V(1, t[2]), V(2, t[2]));
}

}  // namespace

TriTriResult find_intersecting_triangles(const Positions& V, const std::vector<Triangle>& F)
{
    TriTriWorkspace work;
    return find_intersecting_triangles(V, F, work);
}

TriTriResult find_intersecting_triangles(const Positions& V, const std::vector<Triangle>& F, TriTriWorkspace& work,
                                         WorkerPool& pool)
{
    validate_mesh(V, F);
    TriangleCandidates& c = work.candidates;
    work.broad_phase.find(V, F, c, pool);
    TriTriResult r;
    r.degenerate = c.degenerate;
    r.degenerate_triangles = r.degenerate.size();
    r.candidate_pairs = c.size();

    work.planes.resize(F.size());
    pool.for_chunks(F.size(), kTriangleGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t t = begin; t < end; ++t)
            if (!c.is_degenerate[t]) work.planes[t] = plane_of(V, F[t]);
    });
    // Each candidate's verdict in its own slot, collected in candidate order afterwards.
    work.hit.resize(c.regular.size());
    pool.for_chunks(c.regular.size(), kCandidateGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const auto [a, b] = c.regular[k];
            if (certainly_apart(V, F[a], F[b], work.planes[a], work.planes[b])) {
                work.hit[k] = 0;
                continue;
            }
            // A pair lying flat in an axis-aligned plane in exact 2D orientations, the rest by the rule.
            const std::optional<bool> planar = planar_triangles_intersect(V, F[a], F[b]);
            work.hit[k] = planar ? *planar : triangles_intersect(V, F[a], F[b]);
        }
    });
    collect_marked(pool, work.hit, kCandidateGrain, work.offsets, r.pairs, [&](std::size_t k) { return c.regular[k]; });
    // Zero-area triangles, as the segments or points they are, against every triangle whose box
    // overlaps theirs.
    for (const auto& [a, b] : c.collapsed)
        if (collapsed_pair_intersects(V, F[a], c.is_degenerate[a] != 0, F[b], c.is_degenerate[b] != 0))
            r.pairs.emplace_back(a, b);
    parallel_sort(pool, r.pairs, work.sort_tmp);
    r.adjacency.resize(r.pairs.size());
    pool.for_chunks(r.pairs.size(), kCandidateGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k)
            r.adjacency[k] = adjacency_of(F[r.pairs[k].first], F[r.pairs[k].second]);
    });
    for (const Adjacency adj : r.adjacency) {
        (adj == Adjacency::disjoint        ? r.by_adjacency.disjoint
         : adj == Adjacency::shared_vertex ? r.by_adjacency.shared_vertex
                                           : r.by_adjacency.shared_edge)++;
    }
    return r;
}

}  // namespace fixdec::oracle
