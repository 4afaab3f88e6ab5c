#include "oracle/continuous/pair_contact.hpp"

#include "oracle/continuous/certified_filter.hpp"
#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/rational_point.hpp"
#include "oracle/continuous/separation_filter.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"
#include "oracle/details/plane_filter.hpp"

#include "oracle/continuous/root_time.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intersections_3/Point_3_Triangle_3.h>
#include <CGAL/Intersections_3/Segment_3_Segment_3.h>

namespace fixdec::oracle {
namespace {

// CGAL's filtered exact predicates on the doubles as given.
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
K::Point_3 point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

// Static contact, exactly; `degenerate` for a zero-area triangle or a zero-length edge, which
// these predicates do not take (left to the exact check). `undecided` from the fast paths only.
enum class Touch { yes, no, degenerate, undecided };

// The fast paths first (semi-static filters, details/plane_filter.hpp; each answer certified):
// four points certainly not coplanar cannot touch; four points with one coordinate exactly in
// common (a cloth pressed onto an axis-aligned floor) are decided by 2D orientations in the
// other two when those are certain. Whatever they leave is CGAL's.

// The axis all four points share exactly, or -1.
int shared_axis(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
    for (int k = 0; k < 3; ++k)
        if (a[k] == b[k] && a[k] == c[k] && a[k] == d[k]) return k;
    return -1;
}

int orientation_3(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s)
{
    return filtered_orientation(filtered_plane(p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), r.x(), r.y(), r.z()), s.x(),
                                s.y(), s.z());
}

// orientation_2 in the plane of the two axes other than k.
int orientation_2(int k, const Vec3& p, const Vec3& q, const Vec3& r)
{
    const int i = k == 0 ? 1 : 0, j = k == 2 ? 1 : 2;
    return filtered_orientation_2(p[i], p[j], q[i], q[j], r[i], r[j]);
}

Touch vertex_face_touch_fast(const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& c)
{
    if (orientation_3(a, b, c, v) != 0) return Touch::no;  // not coplanar, so not collinear either
    const int k = shared_axis(v, a, b, c);
    if (k < 0) return Touch::undecided;
    const int o = orientation_2(k, a, b, c);  // nonzero: not collinear
    if (o == 0) return Touch::undecided;
    const int o1 = orientation_2(k, a, b, v), o2 = orientation_2(k, b, c, v), o3 = orientation_2(k, c, a, v);
    if (o1 == -o || o2 == -o || o3 == -o) return Touch::no;  // outside one edge's line
    if (o1 == o && o2 == o && o3 == o) return Touch::yes;    // strictly inside
    return Touch::undecided;                                 // on the boundary, or uncertain
}

Touch edge_edge_touch_fast(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    if (orientation_3(p0, p1, q0, q1) != 0) return Touch::no;  // not coplanar
    const int k = shared_axis(p0, p1, q0, q1);
    if (k < 0) return Touch::undecided;
    const int o1 = orientation_2(k, p0, p1, q0), o2 = orientation_2(k, p0, p1, q1);
    if (o1 != 0 && o1 == o2) return Touch::no;  // q strictly on one side of p's line
    const int o3 = orientation_2(k, q0, q1, p0), o4 = orientation_2(k, q0, q1, p1);
    if (o3 != 0 && o3 == o4) return Touch::no;
    if (o1 * o2 == -1 && o3 * o4 == -1) return Touch::yes;  // a proper crossing
    return Touch::undecided;
}

Touch vertex_face_touch(const Vec3& v, const Vec3& a, const Vec3& b, const Vec3& c)
{
    // A fast answer certifies a triangle that is not collinear, so it comes first.
    if (const Touch fast = vertex_face_touch_fast(v, a, b, c); fast != Touch::undecided) return fast;
    const K::Point_3 pa = point(a), pb = point(b), pc = point(c);
    if (CGAL::collinear(pa, pb, pc)) return Touch::degenerate;
    return CGAL::do_intersect(point(v), K::Triangle_3(pa, pb, pc)) ? Touch::yes : Touch::no;
}

Touch edge_edge_touch(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    if (p0 == p1 || q0 == q1) return Touch::degenerate;
    if (const Touch fast = edge_edge_touch_fast(p0, p1, q0, q1); fast != Touch::undecided) return fast;
    return CGAL::do_intersect(K::Segment_3(point(p0), point(p1)), K::Segment_3(point(q0), point(q1))) ? Touch::yes
                                                                                                      : Touch::no;
}

bool coplanar(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
    return CGAL::orientation(point(a), point(b), point(c), point(d)) == CGAL::COPLANAR;
}

// A certified contact's time: the filter's bracket, or the exact check's double of its root.
double time_of(const CertifiedContact& c, const std::array<Vec3, 4>& x_t0, const std::array<Vec3, 4>& x_t1)
{
    return c.exact_time ? exact_root_time(x_t0, x_t1, c.root, c.lo, c.hi) : c.t;
}

}  // namespace

PairContact vertex_face_contact(const Vec3& v0, const Vec3& a0, const Vec3& b0, const Vec3& c0, const Vec3& v1,
                                const Vec3& a1, const Vec3& b1, const Vec3& c1, PairHint hint)
{
    const bool hinted_touch = hint.path == ContactPath::touching_at_start;
    Touch start = Touch::degenerate;  // not tested yet
    if (hinted_touch && (start = vertex_face_touch(v0, a0, b0, c0)) == Touch::yes)
        return {0.0, ContactPath::touching_at_start};
    const bool hinted_axis = hint.path == ContactPath::separating_axis;
    if (hinted_axis) {
        if (const int k = separating_axis_vertex_face(v0, a0, b0, c0, v1, a1, b1, c1, hint.axis); k >= 0)
            return {std::nullopt, ContactPath::separating_axis, static_cast<std::int8_t>(k)};
    }
    const CoplanarityBound f = coplanarity_bound_vertex_face(v0, a0, b0, c0, v1, a1, b1, c1);
    if (f.never_zero) return {std::nullopt, ContactPath::never_coplanar};
    if (!hinted_axis) {
        if (const int k = separating_axis_vertex_face(v0, a0, b0, c0, v1, a1, b1, c1, -1); k >= 0)
            return {std::nullopt, ContactPath::separating_axis, static_cast<std::int8_t>(k)};
    }
    if (!hinted_touch && f.zero_possible_at_start && (start = vertex_face_touch(v0, a0, b0, c0)) == Touch::yes)
        return {0.0, ContactPath::touching_at_start};
    const bool apart_at_start = !f.zero_possible_at_start || start == Touch::no;
    const std::array<Vec3, 4> x_t0{v0, a0, b0, c0}, x_t1{v1, a1, b1, c1};
    const CertifiedContact certified = first_contact_filter_vertex_face(v0, a0, b0, c0, v1, a1, b1, c1);
    if (certified.verdict == FilterVerdict::apart) return {std::nullopt, ContactPath::filter_apart};
    if (certified.verdict == FilterVerdict::collides)
        return {time_of(certified, x_t0, x_t1),
                certified.exact_time ? ContactPath::certified_exact_time : ContactPath::certified_crossing};
    const CertifiedContact edge = plane_edge_first_contact_vertex_face(v0, a0, b0, c0, v1, a1, b1, c1, apart_at_start);
    if (edge.verdict == FilterVerdict::collides) return {time_of(edge, x_t0, x_t1), ContactPath::certified_exact_time};
    const CertifiedContact planar = planar_first_contact_vertex_face(v0, a0, b0, c0, v1, a1, b1, c1);
    if (planar.verdict == FilterVerdict::apart) return {std::nullopt, ContactPath::filter_apart};
    if (planar.verdict == FilterVerdict::collides)
        return {time_of(planar, x_t0, x_t1),
                planar.exact_time ? ContactPath::certified_exact_time : ContactPath::certified_crossing};
    if (coplanar(a1, b1, c1, v1) && apart_before_end_vertex_face(v0, a0, b0, c0, v1, a1, b1, c1)) {
        const Touch end = vertex_face_touch(v1, a1, b1, c1);
        if (end != Touch::degenerate)
            return {end == Touch::yes ? std::optional<double>(1.0) : std::nullopt, ContactPath::contact_at_end};
    }
    const RationalQuery q = to_rational_query(v0, a0, b0, c0, v1, a1, b1, c1);
    return {vertex_face_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]), ContactPath::exact};
}

PairContact edge_edge_contact(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, const Vec3& r0,
                              const Vec3& r1, const Vec3& s0, const Vec3& s1, PairHint hint)
{
    const bool hinted_touch = hint.path == ContactPath::touching_at_start;
    Touch start = Touch::degenerate;  // not tested yet
    if (hinted_touch && (start = edge_edge_touch(p0, p1, q0, q1)) == Touch::yes)
        return {0.0, ContactPath::touching_at_start};
    const bool hinted_axis = hint.path == ContactPath::separating_axis;
    if (hinted_axis) {
        if (const int k = separating_axis_edge_edge(p0, p1, q0, q1, r0, r1, s0, s1, hint.axis); k >= 0)
            return {std::nullopt, ContactPath::separating_axis, static_cast<std::int8_t>(k)};
    }
    const CoplanarityBound f = coplanarity_bound_edge_edge(p0, p1, q0, q1, r0, r1, s0, s1);
    if (f.never_zero) return {std::nullopt, ContactPath::never_coplanar};
    if (!hinted_axis) {
        if (const int k = separating_axis_edge_edge(p0, p1, q0, q1, r0, r1, s0, s1, -1); k >= 0)
            return {std::nullopt, ContactPath::separating_axis, static_cast<std::int8_t>(k)};
    }
    if (!hinted_touch && f.zero_possible_at_start && (start = edge_edge_touch(p0, p1, q0, q1)) == Touch::yes)
        return {0.0, ContactPath::touching_at_start};
    const bool apart_at_start = !f.zero_possible_at_start || start == Touch::no;
    const std::array<Vec3, 4> x_t0{p0, p1, q0, q1}, x_t1{r0, r1, s0, s1};
    const CertifiedContact certified = first_contact_filter_edge_edge(p0, p1, q0, q1, r0, r1, s0, s1);
    if (certified.verdict == FilterVerdict::apart) return {std::nullopt, ContactPath::filter_apart};
    if (certified.verdict == FilterVerdict::collides)
        return {time_of(certified, x_t0, x_t1),
                certified.exact_time ? ContactPath::certified_exact_time : ContactPath::certified_crossing};
    const CertifiedContact edge = plane_edge_first_contact_edge_edge(p0, p1, q0, q1, r0, r1, s0, s1, apart_at_start);
    if (edge.verdict == FilterVerdict::collides) return {time_of(edge, x_t0, x_t1), ContactPath::certified_exact_time};
    const CertifiedContact planar = planar_first_contact_edge_edge(p0, p1, q0, q1, r0, r1, s0, s1);
    if (planar.verdict == FilterVerdict::apart) return {std::nullopt, ContactPath::filter_apart};
    if (planar.verdict == FilterVerdict::collides)
        return {time_of(planar, x_t0, x_t1),
                planar.exact_time ? ContactPath::certified_exact_time : ContactPath::certified_crossing};
    if (coplanar(r0, r1, s0, s1) && apart_before_end_edge_edge(p0, p1, q0, q1, r0, r1, s0, s1)) {
        const Touch end = edge_edge_touch(r0, r1, s0, s1);
        if (end != Touch::degenerate)
            return {end == Touch::yes ? std::optional<double>(1.0) : std::nullopt, ContactPath::contact_at_end};
    }
    const RationalQuery q = to_rational_query(p0, p1, q0, q1, r0, r1, s0, s1);
    return {edge_edge_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]), ContactPath::exact};
}

}  // namespace fixdec::oracle
