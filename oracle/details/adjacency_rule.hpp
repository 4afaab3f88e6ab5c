// The adjacency rule of exact_triangle_test.hpp as kernel templates, so the cgal oracle
// (Exact_predicates_inexact_constructions_kernel) and the reference pipeline
// (reference_self_intersections.hpp, Exact_predicates_exact_constructions_kernel) decide every
// pair with the same formulation. triangles_intersect takes two non-degenerate triangles;
// collapsed_pair_intersects takes pairs where one or both have zero area.
#pragma once

#include "core/types.hpp"
#include "oracle/details/shared_vertices.hpp"

#include <CGAL/Intersections_3/Point_3_Segment_3.h>
#include <CGAL/Intersections_3/Point_3_Triangle_3.h>
#include <CGAL/Intersections_3/Segment_3_Segment_3.h>
#include <CGAL/Intersections_3/Segment_3_Triangle_3.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>
#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>

namespace fixdec::oracle::rule {

// Non-degenerate triangles sharing exactly one vertex, given as (s, a1, a2) and (s, b1, b2):
// true when they meet anywhere but s.
template <class K>
bool meet_beyond_vertex(const typename K::Point_3& s, const typename K::Point_3& a1, const typename K::Point_3& a2,
                        const typename K::Point_3& b1, const typename K::Point_3& b2)
{
    // If both other vertices of one triangle lie strictly on one side of the other's plane, the
    // triangles meet in s only: two orientation tests decide most pairs of a cloth.
    const CGAL::Orientation ob1 = CGAL::orientation(s, a1, a2, b1);
    const CGAL::Orientation ob2 = CGAL::orientation(s, a1, a2, b2);
    if (ob1 == ob2 && ob1 != CGAL::COPLANAR) return false;
    const CGAL::Orientation oa1 = CGAL::orientation(s, b1, b2, a1);
    const CGAL::Orientation oa2 = CGAL::orientation(s, b1, b2, a2);
    if (oa1 == oa2 && oa1 != CGAL::COPLANAR) return false;
    return CGAL::do_intersect(typename K::Segment_3(a1, a2), typename K::Triangle_3(s, b1, b2)) ||
           CGAL::do_intersect(typename K::Segment_3(b1, b2), typename K::Triangle_3(s, a1, a2));
}

// Non-degenerate triangles (u, v, a) and (u, v, b) sharing the edge uv: true when their interiors
// overlap, i.e. coplanar with a and b on the same side of the line uv.
template <class K>
bool overlap_beyond_edge(const typename K::Point_3& u, const typename K::Point_3& v, const typename K::Point_3& a,
                         const typename K::Point_3& b)
{
    if (CGAL::orientation(u, v, a, b) != CGAL::COPLANAR) return false;
    return CGAL::coplanar_orientation(u, v, a, b) == CGAL::POSITIVE;
}

// The verdict of one pair of non-degenerate triangles under the rule; point(i) gives vertex i as
// a K::Point_3 (by value or by reference).
template <class K, class PointOf>
bool triangles_intersect(const Triangle& a, const Triangle& b, PointOf&& point)
{
    const SharedVertices sv = shared_vertices(a, b);
    if (sv.count == 0)
        return CGAL::do_intersect(typename K::Triangle_3(point(a[0]), point(a[1]), point(a[2])),
                                  typename K::Triangle_3(point(b[0]), point(b[1]), point(b[2])));
    if (sv.count == 3) return true;  // the same (non-degenerate) face twice: full overlap
    const int ia = sv.ia, ib = sv.ib;
    if (sv.count == 1)
        return meet_beyond_vertex<K>(point(a[ia]), point(a[(ia + 1) % 3]), point(a[(ia + 2) % 3]),
                                     point(b[(ib + 1) % 3]), point(b[(ib + 2) % 3]));
    // Shared edge: the unshared vertex of each.
    return overlap_beyond_edge<K>(point(a[(ia + 1) % 3]), point(a[(ia + 2) % 3]), point(a[ia]), point(b[ib]));
}

// --- Zero-area triangles ---------------------------------------------------------------------
// A zero-area triangle has no plane and no interior: its point set is the segment between its
// two extreme vertices, or a point. A pair where one or both have zero area counts when the two
// point sets meet anywhere beyond the vertices they share by index (their convex hull: nothing,
// a point, or a segment), the same rule as for non-degenerate pairs:
//  - no shared vertex: the point sets meet at all;
//  - shared vertices at one position s: the sets meet beyond s;
//  - a shared edge uv (u and v apart): a zero-area triangle lies on the line uv, so against a
//    non-degenerate triangle (whose intersection with that line is the edge) it never counts;
//    two zero-area ones count when both reach beyond uv on the same side;
//  - the same three indices twice: the same point set, nothing beyond the shared ones.
// Every decision is an exact predicate (orientation, collinear ordering, do_intersect).

// The point set of a zero-area triangle: the segment [p, q], a point when p == q.
template <class K>
struct Collapsed {
    typename K::Point_3 p, q;
    bool is_point() const { return p == q; }
};

// a, b, c collinear (or coincident).
template <class K>
Collapsed<K> collapsed(const typename K::Point_3& a, const typename K::Point_3& b, const typename K::Point_3& c)
{
    if (CGAL::collinear_are_ordered_along_line(a, c, b)) return {a, b};  // c between a and b
    if (CGAL::collinear_are_ordered_along_line(b, a, c)) return {b, c};  // a between b and c
    return {a, c};                                                       // b between a and c
}

// p lies on the closed segment [s, t] (a point when s == t).
template <class K>
bool on_segment(const typename K::Point_3& s, const typename K::Point_3& t, const typename K::Point_3& p)
{
    if (s == t) return p == s;
    return CGAL::collinear(s, t, p) && CGAL::collinear_are_ordered_along_line(s, p, t);
}

template <class K>
bool sets_meet(const Collapsed<K>& a, const Collapsed<K>& b)
{
    if (a.is_point()) return on_segment<K>(b.p, b.q, a.p);
    if (b.is_point()) return on_segment<K>(a.p, a.q, b.p);
    return CGAL::do_intersect(typename K::Segment_3(a.p, a.q), typename K::Segment_3(b.p, b.q));
}

template <class K>
bool sets_meet(const Collapsed<K>& a, const typename K::Triangle_3& t)
{
    if (a.is_point()) return CGAL::do_intersect(a.p, t);
    return CGAL::do_intersect(typename K::Segment_3(a.p, a.q), t);
}

// The ends x != s of the halves [s, x] of a collapsed set that contains s.
template <class K>
int halves(const Collapsed<K>& c, const typename K::Point_3& s, typename K::Point_3 (&ends)[2])
{
    int n = 0;
    if (c.p != s) ends[n++] = c.p;
    if (c.q != s) ends[n++] = c.q;
    return n;
}

// A collapsed set containing s and a non-degenerate triangle (s, b1, b2): the set reaches beyond s
// into the triangle when, for a half [s, x], x lies in the triangle or [s, x] meets the edge
// [b1, b2] (the triangle is convex: [s, x] leaves it, if at all, through that edge or stays in).
template <class K>
bool collapsed_meets_corner_beyond(const Collapsed<K>& c, const typename K::Point_3& s, const typename K::Point_3& b1,
                                   const typename K::Point_3& b2)
{
    typename K::Point_3 ends[2];
    const int n = halves<K>(c, s, ends);
    const typename K::Triangle_3 t(s, b1, b2);
    for (int k = 0; k < n; ++k)
        if (CGAL::do_intersect(ends[k], t) ||
            CGAL::do_intersect(typename K::Segment_3(s, ends[k]), typename K::Segment_3(b1, b2)))
            return true;
    return false;
}

// Two collapsed sets containing s: they overlap beyond s when a half of one lies along a half of
// the other (the shorter one's end on the longer one).
template <class K>
bool collapsed_meet_beyond(const Collapsed<K>& a, const Collapsed<K>& b, const typename K::Point_3& s)
{
    typename K::Point_3 ea[2], eb[2];
    const int na = halves<K>(a, s, ea), nb = halves<K>(b, s, eb);
    for (int i = 0; i < na; ++i)
        for (int j = 0; j < nb; ++j)
            if (on_segment<K>(s, ea[i], eb[j]) || on_segment<K>(s, eb[j], ea[i])) return true;
    return false;
}

// The verdict of a pair of which at least one triangle has zero area (a_degenerate or
// b_degenerate), under the rule above; point(i) gives vertex i as a K::Point_3.
template <class K, class PointOf>
bool collapsed_pair_intersects(const Triangle& a, bool a_degenerate, const Triangle& b, bool b_degenerate,
                               PointOf&& point)
{
    using P = typename K::Point_3;
    if (!a_degenerate) return collapsed_pair_intersects<K>(b, b_degenerate, a, a_degenerate, point);
    const Collapsed<K> A = collapsed<K>(point(a[0]), point(a[1]), point(a[2]));
    auto b_set = [&] { return collapsed<K>(point(b[0]), point(b[1]), point(b[2])); };

    // The distinct indices the two share.
    std::array<std::uint32_t, 3> shared{};
    int n_shared = 0;
    for (std::uint32_t i : a)
        if ((i == b[0] || i == b[1] || i == b[2]) &&
            std::find(shared.begin(), shared.begin() + n_shared, i) == shared.begin() + n_shared)
            shared[n_shared++] = i;
    if (n_shared == 0) {
        if (b_degenerate) return sets_meet<K>(A, b_set());
        return sets_meet<K>(A, typename K::Triangle_3(point(b[0]), point(b[1]), point(b[2])));
    }
    if (n_shared == 3) return false;  // the same index set twice: the same point set
    const P s = point(shared[0]);
    if (n_shared == 1 || point(shared[1]) == s) {
        if (b_degenerate) return collapsed_meet_beyond<K>(A, b_set(), s);
        // A non-degenerate b shares the one index shared[0] (two shared indices at one position
        // would give it zero area).
        const int k = b[0] == shared[0] ? 0 : b[1] == shared[0] ? 1 : 2;
        return collapsed_meets_corner_beyond<K>(A, s, point(b[(k + 1) % 3]), point(b[(k + 2) % 3]));
    }
    // A shared edge uv, u and v apart: a lies on the line uv.
    if (!b_degenerate) return false;
    const P u = s, v = point(shared[1]);
    auto unshared = [&](const Triangle& t) {
        for (std::uint32_t i : t)
            if (i != shared[0] && i != shared[1]) return point(i);
        return u;  // (u, u, v): the set is [u, v] itself
    };
    const P pa = unshared(a), pb = unshared(b);
    if (on_segment<K>(u, v, pa) || on_segment<K>(u, v, pb)) return false;
    // Both beyond [u, v] on its line: on the same side when [pa, pb] does not contain u.
    return !on_segment<K>(pa, pb, u);
}

}  // namespace fixdec::oracle::rule
