// The engine's continuous check for the ccd response: does a vertex-face or edge-edge pair,
// moving linearly from x0 (t = 0) to x1 (t = 1), come within a separation `sep` of itself at
// some t in [0, 1]? CONSERVATIVE: "apart" is answered only when it is proven (the pair stays
// farther than the separation throughout, with every rounding error bounded); anything else,
// including NaN/Inf input, degenerate primitives and pairs that need more work than the budget,
// is answered "close". So it has no false negatives; it may have false positives near the
// separation distance.
//
// Method: time subdivision with separating axes. On a time interval [ta, tb] every point of a
// moving primitive lies in the convex hull of its corners' positions at ta and tb (each corner
// moves on a segment, and a primitive's point is a fixed convex combination of its corners). For
// any direction n, dist >= (min over A's hull of n.x - max over B's hull of n.y) / |n|. The axes
// tried are the three coordinate axes (on the whole motion, first), then on each interval the
// closest-point direction at its middle time, the triangle normal (edge-edge: the edges' cross
// product) and a moving axis: the closest-point directions at the interval's ends, interpolated
// linearly in time, whose separation of every corner pair is a quadratic in t bounded below by
// its Bernstein coefficients (it proves shearing slivers and turning pairs, whose fixed axes
// would need the normal to turn by less than distance / size per interval). An interval no axis
// proves apart is halved, earliest half first, down to depth kMaxDepth; the start of the first
// interval left unproven is the reported time.
//
// Separation used: min(sep, dist0 / 2), dist0 the pair's distance at t = 0 (floating point): a
// pair that starts closer than sep and does not approach is not "close", and a rigid or still
// motion of a touch-free pair is always proven apart (response/ccd.hpp relies on it).
//
// Rounding: the corners are translated by the first corner's t = 0 position (error <= u of each
// result), so M below is the pair's local extent, not its distance from the origin. Each corner
// position at a dyadic t is within 10 u M of exact per coordinate, a projection adds 3.2 u M |n|_1,
// the difference u 2 M |n|_1: 40 u M |n|_1 + 1e-300 bounds the error of a computed gap.
#pragma once

#include "core/collision/primitive_candidates.hpp"
#include "core/types.hpp"

#include <array>
#include <cstdint>

namespace fixdec {

// Corners: vertex-face (p, a, b, c); edge-edge (a0, a1, b0, b1).
using PairCorners = std::array<Vec3, 4>;

// Closest points of the primitives: d = sum_k w[k] corner[k] is the vector from the second
// primitive's closest point to the first's (vertex-face: w = {1, -alpha, -beta, -gamma}; edge-edge:
// w = {1 - s, s, -(1 - t), -t}), dist = |d|. Zero-length edges and zero-area triangles are handled
// (a degenerate triangle is tested by its edges); the weights are always finite and sum to 0.
struct ClosestPoints {
    std::array<double, 4> w{};
    Vec3 d = Vec3::Zero();
    double dist = 0.0;
};
ClosestPoints closest_points(PrimitivePair kind, const PairCorners& x);

struct SweptCheck {
    bool close = false;
    double t = 0.0;  // close: start of the first time interval not proven apart
    int nodes = 0;   // intervals examined
    // Apart and proven on the whole motion at once by one plane (the coordinate axes, or the
    // first interval's fixed or moving axis, at the full separation): a certified lower bound on
    // (distance - sep) at every t in [0, 1], rounding included. 0 otherwise (no bound). Every
    // corner may move by up to `slack` in total (each of the two primitives' corners together
    // by at most slack) and the pair is still farther apart than sep: the ccd response keeps it
    // as a certificate across detections (response/ccd.hpp).
    double slack = 0.0;
    // With a slack: the plane's normal (the axis that proved it, oriented from the second
    // primitive towards the first), for plane_slack on a later motion of the same pair.
    Vec3 axis = Vec3::Zero();
};

inline constexpr int kSweptMaxDepth = 14;
inline constexpr int kSweptNodeBudget = 256;

SweptCheck swept_check(PrimitivePair kind, const PairCorners& x0, const PairCorners& x1, double sep);

// The slack of the pair's motion against one given plane: min over the first primitive's corners
// at t = 0 and 1 of n.x, less max over the second's, is a certified bound on the distance over
// the whole motion (every point at every t is in the hull of those corners, as in swept_check);
// its excess over sep with every rounding bounded, when positive (the pair is then farther than
// sep apart at every t), else 0. Any n gives a valid plane: the ccd response keeps the axis that
// proved a pair (SweptCheck::axis) and tries it first on the pair's next motion, which a cloth
// moving coherently keeps separated by the same plane, at the cost of the coordinate-axes test
// instead of closest points and subdivision.
double plane_slack(PrimitivePair kind, const PairCorners& x0, const PairCorners& x1, double sep, const Vec3& axis);

// The separation swept_check proves: min(sep, dist0 / 2), dist0 the pair's distance at t = 0
// computed on the corners translated by x0[0] (the same numbers swept_check uses).
double swept_separation(PrimitivePair kind, const PairCorners& x0, double sep);

}  // namespace fixdec
