// Exact continuous collision check of two edges (closed segments), both moving linearly over
// t in [0, 1]: is there a t at which they share a point?
//
// Method (exact, no false positives and no false negatives):
//  * f(t) = ((a1-a0) x (b1-b0)) . (b0-a0), a cubic with rational coefficients, vanishes exactly
//    when the four end points are coplanar. If f is not identically zero, every contact is one of
//    its roots in [0, 1], isolated exactly; at each root the segments are tested exactly.
//  * If f is identically zero (always coplanar), the earliest contact is at t = 0 or at a time
//    when an end point of one edge reaches the other edge (a transversal crossing of interior
//    points persists backwards in time), so the four point-segment contact times are the
//    candidates.
//  * Parallel or zero-length edges at the root: two such segments meet iff an end point of one
//    lies on the other.
// Touching counts as contact, at t = 0 or t = 1 included.
#pragma once

#include "core/types.hpp"
#include "oracle/continuous/certified_filter.hpp"
#include "oracle/continuous/rational_point.hpp"

#include <optional>

namespace fixdec::oracle {

// Arguments in the order of a Sample-Queries edge-edge query.
bool edge_edge_ccd(const RationalPoint& ea0_t0, const RationalPoint& ea1_t0, const RationalPoint& eb0_t0,
                   const RationalPoint& eb1_t0, const RationalPoint& ea0_t1, const RationalPoint& ea1_t1,
                   const RationalPoint& eb0_t1, const RationalPoint& eb1_t1);

// The earliest contact time (a double within about 1e-16 of the exact algebraic time), or
// nullopt when the edges never meet.
std::optional<double> edge_edge_first_contact(const RationalPoint& ea0_t0, const RationalPoint& ea1_t0,
                                              const RationalPoint& eb0_t0, const RationalPoint& eb1_t0,
                                              const RationalPoint& ea0_t1, const RationalPoint& ea1_t1,
                                              const RationalPoint& eb0_t1, const RationalPoint& eb1_t1);

// Double input: the certified filter (certified_filter.hpp) first, then, when it cannot decide,
// the exact check on the doubles converted exactly (InputError on NaN or infinity). The answer
// is exact for the given doubles either way. These are the entry points every caller uses.
bool edge_edge_ccd(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0, const Vec3& ea0_t1,
                   const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1);
std::optional<double> edge_edge_first_contact(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                              const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                              const Vec3& eb0_t1, const Vec3& eb1_t1);

// The same answer, and whether the filter gave it (statistics for `fixdec queries`).
CcdDecision edge_edge_ccd_decision(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                                   const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1);

}  // namespace fixdec::oracle
