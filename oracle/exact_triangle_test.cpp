#include "oracle/exact_triangle_test.hpp"

#include "oracle/details/adjacency_rule.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intersections_3/Triangle_3_Triangle_3.h>

namespace fixdec::oracle {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;

Point point(const Vec3& v) { return Point(v[0], v[1], v[2]); }
Point point(const Positions& V, std::uint32_t i) { return Point(V(0, i), V(1, i), V(2, i)); }

}  // namespace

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

}  // namespace fixdec::oracle
