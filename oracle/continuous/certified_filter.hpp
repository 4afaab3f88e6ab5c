// A CERTIFIED floating-point filter in front of the exact continuous checks: it answers
// "certainly apart", "certainly collides" or "undecided", and it is never wrong, so the filtered
// check keeps the exact check's answer (no false negatives, no false positives).
//
// Method. Both checks reduce to the coplanarity function f(t) = det(e1(t), e2(t), e3(t)) of three
// difference vectors that move linearly (vertex-face: b-a, c-a, p-a; edge-edge: a1-a0, b1-b0,
// b0-a0). f is trilinear in the e_i, so its cubic Bernstein coefficients on [0, 1] are blossom
// values, i.e. sums of determinants of the t = 0 and t = 1 differences. Each is computed in
// doubles with a rigorous bound on its rounding error (below); a coefficient counts only when it
// exceeds its bound.
//  * All four Bernstein coefficients of one strict sign: f has no root in [0, 1], the points are
//    never coplanar, so they never meet -> apart.
//  * In a coordinate projection (dropping the normal's dominant axis), every 2D orientation that
//    decides "inside" is a quadratic in t whose Bernstein coefficients are blossoms too. If they
//    prove the point strictly outside the projected triangle (edges: one segment strictly on one
//    side of the other's line) at every t -> apart (contact in 3D implies contact in projection).
//  * f(0) and f(1) of certain opposite signs (a root in (0, 1)) AND the projection proves the
//    point strictly inside the triangle (edges: the segments strictly cross) at EVERY t -> at the
//    root the four points are coplanar, the projection is a bijection of their plane (the
//    projected triangle / edge pair is non-degenerate), so they meet in 3D -> collides.
// Anything touching, coplanar, degenerate or within rounding of contact is left undecided.
//
// Error bounds (u = 2^-53). A term is a product of k rounded differences (each fl(x - y) =
// (x - y)(1 + d), |d| <= u) computed with k - 1 multiplications; a sum of such terms adds one
// rounding per addition. With at most 10 roundings on any path, |fl(S) - S| <= gamma_10 P, P the
// sum of |terms| (the permanent) and gamma_10 = 10u / (1 - 10u) < 1.12e-15; P itself is computed
// within a factor (1 + gamma_10), so 2e-15 fl(P) bounds the error. Underflow adds at most 2^-1075
// per operation, multiplied by later factors of at most 2e75; the absolute terms (1e-240 for
// cubic terms, 1e-300 for quadratic ones) cover it. Inputs beyond 1e75 in magnitude, NaN or
// infinite are never decided, so nothing overflows (cubic terms stay below 1e228).
#pragma once

#include "core/types.hpp"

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

} // namespace fixdec::oracle
