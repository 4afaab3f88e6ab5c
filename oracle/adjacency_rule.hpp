// The adjacency rule of cgal_triangle_triangle.hpp as kernel templates, so the cgal oracle
// (Exact_predicates_inexact_constructions_kernel) and the reference pipeline
// (reference_self_intersections.hpp, Exact_predicates_exact_constructions_kernel) decide every
// pair with the same formulation. Both triangles must be non-degenerate.
#pragma once

#include "core/types.hpp"

#include <CGAL/Intersections_3/Segment_3_Triangle_3.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>
#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/enum.h>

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
    // Position in b of each vertex of a (-1: not shared).
    int in_b[3];
    int shared = 0;
    for (int i = 0; i < 3; ++i) {
        in_b[i] = a[i] == b[0] ? 0 : a[i] == b[1] ? 1 : a[i] == b[2] ? 2 : -1;
        if (in_b[i] >= 0) ++shared;
    }
    if (shared == 0)
        return CGAL::do_intersect(typename K::Triangle_3(point(a[0]), point(a[1]), point(a[2])),
                                  typename K::Triangle_3(point(b[0]), point(b[1]), point(b[2])));
    if (shared == 3) return true;  // the same (non-degenerate) face twice: full overlap
    if (shared == 1) {
        const int ia = in_b[0] >= 0 ? 0 : in_b[1] >= 0 ? 1 : 2;
        const int ib = in_b[ia];
        return meet_beyond_vertex<K>(point(a[ia]), point(a[(ia + 1) % 3]), point(a[(ia + 2) % 3]),
                                     point(b[(ib + 1) % 3]), point(b[(ib + 2) % 3]));
    }
    // Shared edge: the unshared vertex of each.
    const int ia = in_b[0] < 0 ? 0 : in_b[1] < 0 ? 1 : 2;
    const int ib = 3 - in_b[(ia + 1) % 3] - in_b[(ia + 2) % 3];
    return overlap_beyond_edge<K>(point(a[(ia + 1) % 3]), point(a[(ia + 2) % 3]), point(a[ia]), point(b[ib]));
}

} // namespace fixdec::oracle::rule
