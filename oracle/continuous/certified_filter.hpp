// A CERTIFIED floating-point filter in front of the exact continuous checks: it answers
// "certainly apart", "certainly collides" or "undecided", and it is never wrong, so the filtered
// check keeps the exact check's answer (no false negatives, no false positives).
//
// Method. Both checks reduce to the coplanarity function f(t) = det(e1(t), e2(t), e3(t)) of three
// difference vectors that move linearly (vertex-face: b-a, c-a, p-a; edge-edge: a1-a0, b1-b0,
// b0-a0). f is trilinear in the e_i, so its cubic Bernstein coefficients on [0, 1] are blossom
// values, i.e. sums of determinants of the t = 0 and t = 1 differences. In a coordinate
// projection (dropping the dominant axis of the normal), the 2D orientations that decide
// "inside" are quadratics whose Bernstein coefficients are blossoms too. Every coefficient is
// computed in doubles and enclosed in an interval by a rigorous error bound (below); a sign
// counts only when the interval excludes 0. On a subinterval of [0, 1]:
//  * all coefficients of f of one strict sign: never coplanar there, so no contact there;
//  * the projected orientations prove the point strictly outside the projected triangle (edges:
//    one segment strictly on one side of the other's line) throughout: no contact there
//    (contact in 3D implies contact in the projection);
//  * f certainly changes sign between the subinterval's ends (a root inside) AND the projection
//    proves the point strictly inside the triangle (edges: the segments strictly cross)
//    throughout: at the root the four points are coplanar and the projection is a bijection of
//    their plane (the projected triangle / edge pair is non-degenerate), so they meet in 3D.
// [0, 1] is tried first, then halves by de Casteljau in interval arithmetic, down to 1/64:
// "collides" when some subinterval proves a contact, "apart" when every one proves none.
// Anything touching, coplanar, degenerate or within rounding of contact stays undecided: touching
// at t = 0 makes f(0) = 0 and puts the point in the closed triangle, so no subinterval holding 0
// can pass a test; only a separate, certain crossing later in the step could prove "collides".
//
// Error bounds (u = 2^-53). A term is a product of k rounded differences (each fl(x - y) =
// (x - y)(1 + d), |d| <= u) computed with k - 1 multiplications; a sum of such terms adds one
// rounding per addition. With at most 10 roundings on any path, |fl(S) - S| <= gamma_10 P, P the
// sum of |terms| (the permanent) and gamma_10 = 10u / (1 - 10u) < 1.12e-15; P itself is computed
// within a factor (1 + gamma_10), so 2e-15 fl(P) bounds the error. Underflow adds at most 2^-1075
// per operation, multiplied by later factors of at most 2e75; the absolute terms (1e-240 for
// cubic terms, 1e-300 for quadratic ones) cover it. Subdivision takes half sums of interval
// ends, each widened outwards by 2^-51 of its magnitude plus 1e-310 (two roundings and the
// widening's own). Inputs beyond 1e75 in magnitude, NaN or infinite are never decided, so
// nothing overflows (cubic terms stay below 1e228).
#pragma once

#include "core/types.hpp"
#include "oracle/continuous/root_time.hpp"

namespace fixdec::oracle {

enum class FilterVerdict { apart, collides, undecided };

// The answer of a filtered continuous check, and whether the filter gave it (false: the exact
// check did). Returned by vertex_face_ccd_decision and edge_edge_ccd_decision.
struct CcdDecision {
    bool collides = false;
    bool by_filter = false;
};

// Arguments in the order of a Sample-Queries vertex-face query.
FilterVerdict filter_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                 const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1);

// Arguments in the order of a Sample-Queries edge-edge query.
FilterVerdict filter_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                               const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1);

// The first contact time, when the filter can certify it: the same subintervals, walked from
// t = 0; every one before the first that is not apart must be apart, and that one must prove a
// contact (the point strictly inside the projected triangle, or the projected segments strictly
// crossing, throughout) with the coplanarity cubic's coefficients there of certain signs with a
// single sign change, so that the cubic has a single root there: the first contact. The root is
// bracketed by halving (the cubic's sign at each midpoint, enclosed) down to a bracket of width
// 2 kCertifiedTimeError; t is its midpoint, so |t - first contact| <= kCertifiedTimeError, and t is
// in (0, 1) (strictly: the root is inside a subinterval whose ends are not roots). Verdicts:
// collides with that t; apart (no contact on [0, 1], as filter_*); undecided (left to the exact
// check: touching, coplanar, degenerate, several roots close together, within rounding...).
// When the bracket cannot be narrowed that far in doubles (a midpoint's sign uncertain: motion
// tiny against the coordinates), the contact is certain all the same, and exact_time says that
// its time is the single root of `root` inside (lo, hi), for exact_root_time (root_time.hpp),
// which gives the exact check's double.
constexpr double kCertifiedTimeError = 0x1p-45;  // ~2.8e-14
struct CertifiedContact {
    FilterVerdict verdict = FilterVerdict::undecided;
    double t = 0.0;  // verdict collides, !exact_time: the first contact time within kCertifiedTimeError
    bool exact_time = false;
    double lo = 0.0, hi = 0.0;  // exact_time: the subinterval, multiples of 2^-6
    RootPolynomial root;  // exact_time: the polynomial, by the query's points (v, f0, f1, f2 / ea0, ea1, eb0, eb1)
};
CertifiedContact first_contact_filter_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                                  const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                                  const Vec3& f1_t1, const Vec3& f2_t1);
CertifiedContact first_contact_filter_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                                const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                                const Vec3& eb0_t1, const Vec3& eb1_t1);

// The same for primitives moving in one axis-aligned plane (all eight points share one
// coordinate exactly: a cloth pressed on the floor), where the coplanarity cubic is zero and
// proves nothing: the problem is the 2D one in the other two coordinates, exactly. Collides when,
// walked from t = 0, every subinterval before the first that is not apart is apart, and on that
// one the contact certainly starts on one edge: the point (an endpoint) crosses an edge's line
// (one orientation quadratic with a single root there, from outside) while strictly inside the
// rest of the triangle (strictly between the other edge's endpoints, through the crossing of the
// two lines). t as above (|t - first contact| <= kCertifiedTimeError, in (0, 1)). Undecided for
// every other configuration, and for motion that is not planar in that sense.
CertifiedContact planar_first_contact_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                                  const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                                  const Vec3& f1_t1, const Vec3& f2_t1);
CertifiedContact planar_first_contact_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                                const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                                const Vec3& eb0_t1, const Vec3& eb1_t1);

// A contact in an axis-aligned plane that one primitive lies in (its points share one coordinate
// c exactly, at t = 0 and t = 1) while the other meets that plane only in a smaller piece: one
// point (the vertex, or one edge's endpoint) also stays in the plane, and the remaining points of
// that primitive (one face corner, or the edge's other endpoint) stay strictly on one side of it,
// except possibly at t = 0 or t = 1. A cloth on the floor with one vertex lifted: its face meets
// the floor in one edge, its edge in one endpoint. Then, wherever the lifted point is off the
// plane, contact is exactly that of a point (the vertex; the edge's endpoint on the plane) with
// a segment (the face's edge on the plane; the other edge) in the 2D projection that drops the
// axis; and the coplanarity cubic is the lifted point's height times that projected orientation,
// so the filter above, which needs a point strictly inside, cannot decide these (the contact is
// on the face's boundary). Collides when, walked from t = 0, every subinterval before the first
// that is not apart is apart (the point strictly beyond the segment's line, or strictly beyond
// one end of the segment, throughout), and on that one the orientation has a single root while
// the point is strictly between the segment's ends throughout: the contact time is that root
// (always exact_time). Undecided otherwise, and never apart (a contact at t = 1, where the lifted
// point may land, is left to the other tests). apart_at_start: the caller knows the primitives do
// not touch at t = 0 (needed only when the lifted point is in the plane at t = 0).
CertifiedContact plane_edge_first_contact_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                                      const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                                      const Vec3& f1_t1, const Vec3& f2_t1, bool apart_at_start);
CertifiedContact plane_edge_first_contact_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                                    const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                                    const Vec3& eb0_t1, const Vec3& eb1_t1, bool apart_at_start);

// The filter's first and cheapest test alone, the enclosure of the coplanarity cubic on [0, 1]:
// never_zero only if it certainly keeps one strict sign (the primitives never meet: what filter_*
// says "apart" to first); zero_possible_at_start false only if it is certainly non-zero at t = 0
// (so the primitives do not touch at t = 0). Inputs out of range: {false, true}.
struct CoplanarityBound {
    bool never_zero = false;
    bool zero_possible_at_start = true;
};
CoplanarityBound coplanarity_bound_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                               const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                               const Vec3& f1_t1, const Vec3& f2_t1);
CoplanarityBound coplanarity_bound_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                             const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                             const Vec3& eb0_t1, const Vec3& eb1_t1);

// Contact that can only begin at t = 1 (a vertex landing exactly on a face lying in the floor
// plane: the common "crossing" of a cloth pressed flat). PRECONDITION: the four points are
// exactly coplanar at t = 1 (the caller decides it with an exact predicate). True only if the
// primitives provably do not meet for any t in [0, 1); then they meet on [0, 1] iff they touch at
// t = 1, and t = 1 is their first contact. The same tests as filter_*, except that the
// subintervals ending at 1 are judged on [a, 1) (see certified_filter.cpp, Span).
bool apart_before_end_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                  const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1);
bool apart_before_end_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                                const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1);

}  // namespace fixdec::oracle
