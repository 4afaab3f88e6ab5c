#include "oracle/cgal_triangle_triangle.hpp"

#include "oracle/aabb_grid.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intersections_3/Segment_3_Triangle_3.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace fixdec::oracle {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;

Point point(const Vec3& v) { return Point(v[0], v[1], v[2]); }
Point point(const Positions& V, std::uint32_t i) { return Point(V(0, i), V(1, i), V(2, i)); }

// Non-degenerate triangles sharing exactly one vertex, given as (s, a1, a2) and (s, b1, b2):
// true when they meet anywhere but s.
bool meet_beyond_vertex(const Point& s, const Point& a1, const Point& a2, const Point& b1, const Point& b2)
{
    // If both other vertices of one triangle lie strictly on one side of the other's plane, the
    // triangles meet in s only: two orientation tests decide most pairs of a cloth.
    const CGAL::Orientation ob1 = CGAL::orientation(s, a1, a2, b1);
    const CGAL::Orientation ob2 = CGAL::orientation(s, a1, a2, b2);
    if (ob1 == ob2 && ob1 != CGAL::COPLANAR) return false;
    const CGAL::Orientation oa1 = CGAL::orientation(s, b1, b2, a1);
    const CGAL::Orientation oa2 = CGAL::orientation(s, b1, b2, a2);
    if (oa1 == oa2 && oa1 != CGAL::COPLANAR) return false;
    return CGAL::do_intersect(K::Segment_3(a1, a2), K::Triangle_3(s, b1, b2)) ||
           CGAL::do_intersect(K::Segment_3(b1, b2), K::Triangle_3(s, a1, a2));
}

// Non-degenerate triangles (u, v, a) and (u, v, b) sharing the edge uv: true when their interiors
// overlap, i.e. coplanar with a and b on the same side of the line uv.
bool overlap_beyond_edge(const Point& u, const Point& v, const Point& a, const Point& b)
{
    if (CGAL::orientation(u, v, a, b) != CGAL::COPLANAR) return false;
    return CGAL::coplanar_orientation(u, v, a, b) == CGAL::POSITIVE;
}

class CgalOracle final : public Oracle {
public:
    std::string_view name() const override { return "cgal"; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        if (!in.x || !in.triangles) throw InputError("oracle cgal: the frame has no positions or no triangles");
        const Positions& V = *in.x;
        const std::vector<Triangle>& F = *in.triangles;
        const TriTriResult r = find_intersecting_triangles(V, F);
        verdict.penetrations += r.pairs.size();
        for (std::size_t k = 0; k < r.pairs.size(); ++k) {
            const auto [a, b] = r.pairs[k];
            Discrepancy d;
            d.frame = in.frame;
            d.kind = "penetration";
            d.oracle = "cgal";
            d.ids = {a, b};
            for (std::uint32_t t : {a, b})
                for (int c = 0; c < 3; ++c) d.coordinates.push_back(V.col(F[t][c]));
            d.detail = adjacency_name(r.adjacency[k]);
            verdict.discrepancies.push_back(std::move(d));
        }
        for (std::uint32_t t : r.degenerate) {
            Discrepancy d;
            d.frame = in.frame;
            d.kind = "degenerate_triangle";
            d.oracle = "cgal";
            d.ids = {t};
            for (int c = 0; c < 3; ++c) d.coordinates.push_back(V.col(F[t][c]));
            d.detail = "zero-area triangle, left out of the pair tests";
            verdict.discrepancies.push_back(std::move(d));
        }
    }
};

} // namespace

const char* adjacency_name(Adjacency a)
{
    switch (a) {
    case Adjacency::disjoint: return "disjoint";
    case Adjacency::shared_vertex: return "shared_vertex";
    case Adjacency::shared_edge: return "shared_edge";
    }
    return "disjoint";
}

Adjacency adjacency_of(const Triangle& a, const Triangle& b)
{
    int shared = 0;
    for (std::uint32_t i : a)
        if (i == b[0] || i == b[1] || i == b[2]) ++shared;
    return shared == 0 ? Adjacency::disjoint : shared == 1 ? Adjacency::shared_vertex : Adjacency::shared_edge;
}

void validate_mesh(const Positions& V, const std::vector<Triangle>& F)
{
    const auto n = static_cast<std::uint64_t>(V.cols());
    for (std::size_t t = 0; t < F.size(); ++t)
        for (std::uint32_t i : F[t])
            if (i >= n)
                throw InputError("triangle " + std::to_string(t) + " uses vertex " + std::to_string(i) +
                                 " but there are only " + std::to_string(n) + " vertices");
    if (!V.allFinite()) throw InputError("the positions contain a NaN or infinite coordinate");
}

bool triangle_is_degenerate(const Positions& V, const Triangle& t)
{
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
    return CGAL::collinear(point(V, t[0]), point(V, t[1]), point(V, t[2]));
}

bool triangles_touch_exact(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0, const Vec3& b1,
                           const Vec3& b2)
{
    return CGAL::do_intersect(K::Triangle_3(point(a0), point(a1), point(a2)),
                              K::Triangle_3(point(b0), point(b1), point(b2)));
}

bool triangles_intersect(const Positions& V, const Triangle& a, const Triangle& b)
{
    // Position in b of each vertex of a (-1: not shared).
    int in_b[3];
    int shared = 0;
    for (int i = 0; i < 3; ++i) {
        in_b[i] = a[i] == b[0] ? 0 : a[i] == b[1] ? 1 : a[i] == b[2] ? 2 : -1;
        if (in_b[i] >= 0) ++shared;
    }
    if (shared == 0)
        return CGAL::do_intersect(K::Triangle_3(point(V, a[0]), point(V, a[1]), point(V, a[2])),
                                  K::Triangle_3(point(V, b[0]), point(V, b[1]), point(V, b[2])));
    if (shared == 3) return true;  // the same (non-degenerate) face twice: full overlap
    if (shared == 1) {
        const int ia = in_b[0] >= 0 ? 0 : in_b[1] >= 0 ? 1 : 2;
        const int ib = in_b[ia];
        return meet_beyond_vertex(point(V, a[ia]), point(V, a[(ia + 1) % 3]), point(V, a[(ia + 2) % 3]),
                                  point(V, b[(ib + 1) % 3]), point(V, b[(ib + 2) % 3]));
    }
    // Shared edge: the unshared vertex of each.
    const int ia = in_b[0] < 0 ? 0 : in_b[1] < 0 ? 1 : 2;
    const int ib = 3 - in_b[(ia + 1) % 3] - in_b[(ia + 2) % 3];
    return overlap_beyond_edge(point(V, a[(ia + 1) % 3]), point(V, a[(ia + 2) % 3]), point(V, a[ia]),
                               point(V, b[ib]));
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> triangle_candidate_pairs(const Positions& V,
                                                                              const std::vector<Triangle>& F)
{
    std::vector<Aabb> boxes(F.size());
    for (std::size_t t = 0; t < F.size(); ++t) boxes[t] = aabb_of(V.col(F[t][0]), V.col(F[t][1]), V.col(F[t][2]));
    return overlapping_pairs(boxes);
}

TriTriResult find_intersecting_triangles(const Positions& V, const std::vector<Triangle>& F)
{
    validate_mesh(V, F);
    TriTriResult r;
    std::vector<char> degenerate(F.size(), 0);
    for (std::uint32_t t = 0; t < F.size(); ++t)
        if (triangle_is_degenerate(V, F[t])) {
            degenerate[t] = 1;
            r.degenerate.push_back(t);
        }
    r.degenerate_triangles = r.degenerate.size();

    const auto candidates = triangle_candidate_pairs(V, F);
    r.candidate_pairs = candidates.size();
    for (const auto& [i, j] : candidates) {
        if (degenerate[i] || degenerate[j]) continue;
        const std::uint32_t a = std::min(i, j), b = std::max(i, j);
        if (triangles_intersect(V, F[a], F[b])) r.pairs.emplace_back(a, b);
    }
    std::sort(r.pairs.begin(), r.pairs.end());
    r.adjacency.reserve(r.pairs.size());
    for (const auto& [a, b] : r.pairs) {
        const Adjacency adj = adjacency_of(F[a], F[b]);
        r.adjacency.push_back(adj);
        (adj == Adjacency::disjoint ? r.by_adjacency.disjoint
         : adj == Adjacency::shared_vertex ? r.by_adjacency.shared_vertex
                                           : r.by_adjacency.shared_edge)++;
    }
    return r;
}

std::unique_ptr<Oracle> make_cgal_oracle() { return std::make_unique<CgalOracle>(); }

} // namespace fixdec::oracle
