// A cheap, CERTIFIED floating-point filter in front of the exact continuous checks: it answers
// "certainly no contact" or "don't know", never wrongly "no contact", so putting it first keeps
// find_crossings exact (no false negatives, no false positives).
//
// Test: a fixed axis u separates two linearly moving point sets over all of [0, 1] if every
// difference (b_j(t) - a_i(t)) . u has the same strict sign at t = 0 and at t = 1 (each is linear
// in t, so it keeps that sign in between). Each dot product is accepted only when it exceeds a
// rigorous bound on its floating-point rounding error. Coordinates beyond 1e75 in magnitude
// (or non-finite) are never certified, so the arithmetic cannot overflow. The axes
// are guesses (face normals, in-plane edge normals, edge directions...) that need not be accurate.
#pragma once

#include "core/types.hpp"

namespace fixdec::oracle {

// True only if the vertex and the face provably never meet on [0, 1].
bool certainly_separated_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                     const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1);

// True only if the two edges provably never meet on [0, 1].
bool certainly_separated_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                                   const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1);

// The same tests, saying which guessed axis separated (0 .. kVertexFaceAxes - 1, resp.
// kEdgeEdgeAxes - 1; -1: none), trying the axis `first` before the others (a hint: the axis that
// separated the pair in the caller's previous substep; any value, -1 for none).
constexpr int kVertexFaceAxes = 9;
constexpr int kEdgeEdgeAxes = 12;
// The face's normal at t = 1, the edges' common normal at t = 1.
constexpr int kVertexFaceNormalAtEnd = 4;
constexpr int kEdgeEdgeNormalAtEnd = 6;
int separating_axis_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1, int first);
int separating_axis_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                              const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1,
                              int first);

// A certified lower bound on the gap at t = 1 along the guessed axis `axis` (the index of the
// functions above; it need only separate the points at t = 1): the least distance, along its unit
// direction, between the two point sets at t = 1 (the vertex and the face's corners, resp. the
// two edges' endpoints), with every rounding error bounded; 0 when no positive bound is certain
// (axis out of range or not separating at t = 1, coordinates beyond 1e75, an axis too long or
// too short to normalize safely). Whatever the primitives do after t = 1, they stay apart while
// the sum of the four vertices' displacements since t = 1 stays below it (the convex hulls'
// projections on the axis each move by at most their vertices' largest displacement).
double separation_margin_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                     const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1,
                                     int axis);
double separation_margin_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                                   const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1,
                                   int axis);

}  // namespace fixdec::oracle
