// Exact continuous collision check of a vertex against a triangle, both moving linearly over
// t in [0, 1]: is there a t at which the point lies in the closed triangle?
//
// Method (exact, no false positives and no false negatives):
//  * f(t) = ((b-a) x (c-a)) . (p-a), a cubic with rational coefficients, vanishes exactly when the
//    four points are coplanar. If f is not identically zero, every contact is one of its roots in
//    [0, 1]; they are isolated exactly (Sturm) and the in-triangle test is decided at each root
//    by exact signs of polynomials at the algebraic root (see real_root.hpp).
//  * If f is identically zero (always coplanar), the earliest contact is at t = 0 or at a time
//    when the point reaches an edge of the triangle (it must enter through the boundary), so the
//    point-segment contact times of the three edges are the candidates.
//  * A degenerate triangle at the root (zero area: collinear or coincident corners) is the union
//    of its three edges, tested as point-on-segment; a zero-length edge is a point.
// Touching counts as contact: a point on an edge or a corner, at t = 0 or t = 1 included.
#pragma once

#include "core/types.hpp"
#include "oracle/continuous/certified_filter.hpp"
#include "oracle/continuous/rational_point.hpp"

#include <optional>

namespace fixdec::oracle {

// Arguments in the order of a Sample-Queries vertex-face query.
bool vertex_face_ccd(const RationalPoint& v_t0, const RationalPoint& f0_t0, const RationalPoint& f1_t0,
                     const RationalPoint& f2_t0, const RationalPoint& v_t1, const RationalPoint& f0_t1,
                     const RationalPoint& f1_t1, const RationalPoint& f2_t1);

// The earliest contact time (a double within about 1e-16 of the exact algebraic time), or
// nullopt when the trajectories never meet.
std::optional<double> vertex_face_first_contact(const RationalPoint& v_t0, const RationalPoint& f0_t0,
                                                const RationalPoint& f1_t0, const RationalPoint& f2_t0,
                                                const RationalPoint& v_t1, const RationalPoint& f0_t1,
                                                const RationalPoint& f1_t1, const RationalPoint& f2_t1);

// Double input: the certified filter (certified_filter.hpp) first, then, when it cannot decide,
// the exact check on the doubles converted exactly (InputError on NaN or infinity). The answer
// is exact for the given doubles either way. These are the entry points every caller uses.
bool vertex_face_ccd(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0, const Vec3& v_t1,
                     const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1);
std::optional<double> vertex_face_first_contact(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                                const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                                const Vec3& f1_t1, const Vec3& f2_t1);

// The same answer, and whether the filter gave it (statistics for `fixdec queries`).
CcdDecision vertex_face_ccd_decision(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                     const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1);

}  // namespace fixdec::oracle
