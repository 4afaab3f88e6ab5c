#include "oracle/cgal_triangle_triangle.hpp"

#include "oracle/aabb_grid.hpp"
#include "oracle/adjacency_rule.hpp"
#include "oracle/plane_filter.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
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

// The filter in front of the rule: true only when the pair certainly does not count, decided
// by the semi-static orientation filter (plane_filter.hpp) with the same early outs the rule
// takes exactly (a triangle strictly on one side of the other's plane; for a shared edge, the
// four vertices not coplanar). Anything it cannot certify goes to the rule, so every verdict is
// the rule's. The orientation of a cyclic rotation of a triangle is the orientation of the
// triangle, so the plane prepared from (t0, t1, t2) serves every rotation the rule uses.
bool certainly_apart(const Positions& V, const Triangle& a, const Triangle& b, const FilteredPlane& pa,
                     const FilteredPlane& pb)
{
    auto side = [&](const FilteredPlane& plane, std::uint32_t i) {
        return filtered_orientation(plane, V(0, i), V(1, i), V(2, i));
    };
    int in_b[3];
    int shared = 0;
    for (int i = 0; i < 3; ++i) {
        in_b[i] = a[i] == b[0] ? 0 : a[i] == b[1] ? 1 : a[i] == b[2] ? 2 : -1;
        if (in_b[i] >= 0) ++shared;
    }
    if (shared == 0) {
        const int s0 = side(pa, b[0]);
        if (s0 != 0 && side(pa, b[1]) == s0 && side(pa, b[2]) == s0) return true;
        const int t0 = side(pb, a[0]);
        return t0 != 0 && side(pb, a[1]) == t0 && side(pb, a[2]) == t0;
    }
    if (shared == 1) {
        const int ia = in_b[0] >= 0 ? 0 : in_b[1] >= 0 ? 1 : 2;
        const int ib = in_b[ia];
        const int s1 = side(pa, b[(ib + 1) % 3]);
        if (s1 != 0 && side(pa, b[(ib + 2) % 3]) == s1) return true;
        const int t1 = side(pb, a[(ia + 1) % 3]);
        return t1 != 0 && side(pb, a[(ia + 2) % 3]) == t1;
    }
    if (shared == 2) {
        const int ia = in_b[0] < 0 ? 0 : in_b[1] < 0 ? 1 : 2;
        const int ib = 3 - in_b[(ia + 1) % 3] - in_b[(ia + 2) % 3];
        return side(pa, b[ib]) != 0 || side(pb, a[ia]) != 0;
    }
    return false;
}

FilteredPlane plane_of(const Positions& V, const Triangle& t)
{
    return filtered_plane(V(0, t[0]), V(1, t[0]), V(2, t[0]), V(0, t[1]), V(1, t[1]), V(2, t[1]), V(0, t[2]),
                          V(1, t[2]), V(2, t[2]));
}

class CgalOracle final : public Oracle {
public:
    std::string_view name() const override { return "cgal"; }
    std::vector<Metric> measures() const override { return {Metric::penetrations}; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        if (!in.x || !in.triangles) throw InputError("oracle cgal: the frame has no positions or no triangles");
        const Positions& V = *in.x;
        const std::vector<Triangle>& F = *in.triangles;
        const TriTriResult r = find_intersecting_triangles(V, F, m_work);
        verdict.penetrations += r.pairs.size();
        verdict.discrepancies.reserve(verdict.discrepancies.size() + r.pairs.size() + r.degenerate.size());
        for (std::size_t k = 0; k < r.pairs.size(); ++k) {
            const auto [a, b] = r.pairs[k];
            Discrepancy& d = verdict.discrepancies.emplace_back();
            d.frame = in.frame;
            d.kind = DiscrepancyKind::penetration;
            d.oracle = "cgal";
            d.ids = {a, b};
            d.coordinates.reserve(6);
            for (std::uint32_t t : {a, b})
                for (int c = 0; c < 3; ++c) d.coordinates.push_back(V.col(F[t][c]));
            d.detail = penetration_detail(r.adjacency[k]);
        }
        for (std::uint32_t t : r.degenerate) {
            Discrepancy d;
            d.frame = in.frame;
            d.kind = DiscrepancyKind::degenerate_triangle;
            d.oracle = "cgal";
            d.ids = {t};
            for (int c = 0; c < 3; ++c) d.coordinates.push_back(V.col(F[t][c]));
            d.detail = "zero-area triangle, tested as the segment or point it is";
            verdict.discrepancies.push_back(std::move(d));
        }
    }

private:
    TriTriWorkspace m_work;
};

}  // namespace

const char* adjacency_name(Adjacency a)
{
    switch (a) {
    case Adjacency::disjoint: return "disjoint";
    case Adjacency::shared_vertex: return "shared_vertex";
    case Adjacency::shared_edge: return "shared_edge";
    }
    return "disjoint";
}

std::string penetration_detail(Adjacency a)
{
    switch (a) {
    case Adjacency::disjoint: return "intersecting triangles; adjacency: no shared vertex";
    case Adjacency::shared_vertex: return "intersecting triangles; adjacency: shared vertex";
    case Adjacency::shared_edge: return "intersecting triangles; adjacency: shared edge";
    }
    return "intersecting triangles";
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
    return rule::triangles_intersect<K>(a, b, [&](std::uint32_t i) { return point(V, i); });
}

bool collapsed_pair_intersects(const Positions& V, const Triangle& a, bool a_degenerate, const Triangle& b,
                               bool b_degenerate)
{
    return rule::collapsed_pair_intersects<K>(a, a_degenerate, b, b_degenerate,
                                              [&](std::uint32_t i) { return point(V, i); });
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
    TriTriWorkspace work;
    return find_intersecting_triangles(V, F, work);
}

TriTriResult find_intersecting_triangles(const Positions& V, const std::vector<Triangle>& F, TriTriWorkspace& work)
{
    validate_mesh(V, F);
    TriTriResult r;
    // Per triangle: its prepared plane and box; zero-area triangles go to their own list (below).
    work.planes.resize(F.size());
    work.boxes.clear();
    work.box_triangle.clear();
    work.boxes.reserve(F.size());
    work.box_triangle.reserve(F.size());
    for (std::uint32_t t = 0; t < F.size(); ++t) {
        const Triangle& tri = F[t];
        if (triangle_is_degenerate(V, tri)) {
            r.degenerate.push_back(t);
            continue;
        }
        work.planes[t] = plane_of(V, tri);
        work.boxes.push_back(aabb_of(V.col(tri[0]), V.col(tri[1]), V.col(tri[2])));
        work.box_triangle.push_back(t);
    }
    r.degenerate_triangles = r.degenerate.size();

    work.finder.self_pairs(work.boxes, work.candidates);
    r.candidate_pairs = work.candidates.size();
    for (const auto& [bi, bj] : work.candidates) {
        const std::uint32_t i = work.box_triangle[bi], j = work.box_triangle[bj];
        const std::uint32_t a = std::min(i, j), b = std::max(i, j);
        if (certainly_apart(V, F[a], F[b], work.planes[a], work.planes[b])) continue;
        if (triangles_intersect(V, F[a], F[b])) r.pairs.emplace_back(a, b);
    }
    // Zero-area triangles, as the segments or points they are, against every triangle whose box
    // overlaps theirs (candidate_pairs counts these pairs too).
    if (!r.degenerate.empty()) {
        work.degenerate_boxes.clear();
        for (std::uint32_t t : r.degenerate)
            work.degenerate_boxes.push_back(aabb_of(V.col(F[t][0]), V.col(F[t][1]), V.col(F[t][2])));
        auto judge = [&](std::uint32_t i, std::uint32_t j, bool j_degenerate) {
            const std::uint32_t a = std::min(i, j), b = std::max(i, j);
            const bool a_degenerate = a == i || j_degenerate, b_degenerate = b == i || j_degenerate;
            ++r.candidate_pairs;
            if (collapsed_pair_intersects(V, F[a], a_degenerate, F[b], b_degenerate)) r.pairs.emplace_back(a, b);
        };
        work.finder.self_pairs(work.degenerate_boxes, work.candidates);
        for (const auto& [di, dj] : work.candidates) judge(r.degenerate[di], r.degenerate[dj], true);
        work.finder.pairs(work.degenerate_boxes, work.boxes, work.candidates);
        for (const auto& [di, bj] : work.candidates) judge(r.degenerate[di], work.box_triangle[bj], false);
    }
    std::sort(r.pairs.begin(), r.pairs.end());
    r.adjacency.reserve(r.pairs.size());
    for (const auto& [a, b] : r.pairs) {
        const Adjacency adj = adjacency_of(F[a], F[b]);
        r.adjacency.push_back(adj);
        (adj == Adjacency::disjoint        ? r.by_adjacency.disjoint
         : adj == Adjacency::shared_vertex ? r.by_adjacency.shared_vertex
                                           : r.by_adjacency.shared_edge)++;
    }
    return r;
}

std::unique_ptr<Oracle> make_cgal_oracle() { return std::make_unique<CgalOracle>(); }

}  // namespace fixdec::oracle
