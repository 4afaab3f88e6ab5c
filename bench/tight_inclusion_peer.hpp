// A peer for the continuous checks on Sample-Queries: Tight-Inclusion's algorithm (Wang,
// Ferguson, Schneider, Jiang, Attene and Panozzo 2021, "A Large Scale Benchmark and an
// Inclusion-Based Algorithm for Continuous Collision Detection"), written here from the paper's
// description (Tight-Inclusion itself is not packaged for Debian and the build has no network).
// Bench code: it is timed beside the project's checks, never used by them.
//
// The collision function F(t, u, v) (vertex-face: p(t) - f0(t) - u (f1(t) - f0(t)) - v (f2(t) -
// f0(t)); edge-edge: ea0(t) + u (ea1(t) - ea0(t)) - eb0(t) - v (eb1(t) - eb0(t))) is zero where
// the primitives meet. Each coordinate of F has degree at most 1 in each of t, u and v, so its
// range over a box of (t, u, v) is spanned by its values at the box's 8 corners: the inclusion is
// exact up to rounding. A box whose inclusion, widened by the rounding bound eps (and the minimum
// separation), misses 0 in some coordinate is discarded; the others are split, breadth first
// (level by level, earliest t first in a level), in the dimension whose width is largest relative
// to its domain tolerance (the codomain tolerance delta divided among t, u and v by the largest
// change of F along each), vertex-face boxes with u + v > 1 everywhere left out. The answer is
// "collides" at the first box of a level that contains 0 when every earlier 0-containing box of
// that level had a codomain width within delta; at a box whose domain is within tolerance; at the
// iteration cap (conservatively: the earliest root candidate of the current level); or, after
// the queue is empty, when some box was within delta or inside the eps box. Conservative: no
// false negatives (with a sound eps); false positives within delta (and at the cap).
//
// eps, per coordinate: every corner value is computed from the 8 positions with at most 11
// roundings of quantities bounded by 6 M (M: the largest |coordinate| of the query in that axis),
// so |error| <= 53 u M; 64 u M is used (u = 2^-53). Tight-Inclusion's own filter is an empirical
// constant times min(M, 1)^3; this bound is derived, not fitted.
#pragma once

#include "core/types.hpp"

#include <array>

namespace fixdec::bench {

struct TightInclusionParams {
    double tolerance = 1e-6;          // delta, the codomain tolerance (Tight-Inclusion's default)
    long max_iterations = 1'000'000;  // boxes examined before answering "collides" (its default)
    double min_separation = 0.0;      // in the L-infinity norm of F, as Tight-Inclusion's ms
};

struct TightInclusionResult {
    bool collides = false;
    double toi = 1.0;     // collides: the earliest t found
    long iterations = 0;  // boxes examined
    bool capped = false;  // stopped at max_iterations
};

// Corners in Sample-Queries row order: vertex-face v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1,
// f1_t1, f2_t1; edge-edge ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1.
TightInclusionResult tight_inclusion_vertex_face(const std::array<Vec3, 8>& x, const TightInclusionParams& p = {});
TightInclusionResult tight_inclusion_edge_edge(const std::array<Vec3, 8>& x, const TightInclusionParams& p = {});

}  // namespace fixdec::bench
