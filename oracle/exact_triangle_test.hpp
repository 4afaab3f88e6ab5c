// The exact verdict on one pair of triangles of a mesh (closed triangles: touching counts),
// decided with CGAL's exact predicates (Exact_predicates_inexact_constructions_kernel: filtered,
// exact for the given doubles).
//
// Adjacency rule (pairs sharing vertex indices always touch, so sharing alone is no violation):
//  - no shared vertex: the pair counts when the triangles intersect at all;
//  - one shared vertex s: it counts when the triangles meet anywhere beyond s, which (for
//    non-degenerate triangles) is exactly when the edge opposite s of one triangle meets the
//    other triangle, tested in both directions;
//  - a shared edge (or all three vertices: a duplicated face): it counts only when the two
//    triangles are coplanar and lie on the same side of the shared edge, i.e. their interiors
//    overlap beyond the edge (two coplanar triangles on opposite sides, a flat sheet, do not).
// Zero-area triangles (collinear or coincident vertices, repeated indices included) have no
// plane and no interior; they are tested as the segment or point they are, under the same rule
// (details/adjacency_rule.hpp, collapsed_pair_intersects): a collapsed triangle that pierces a
// sheet is a penetration like any other.
#pragma once

#include "core/types.hpp"

namespace fixdec::oracle {

// The exact verdict of one pair under the adjacency rule above. Both must be non-degenerate
// (triangle_is_degenerate false).
bool triangles_intersect(const Positions& V, const Triangle& a, const Triangle& b);
// The same for a pair of which at least one has zero area (the flags say which).
bool collapsed_pair_intersects(const Positions& V, const Triangle& a, bool a_degenerate, const Triangle& b,
                               bool b_degenerate);
// Exact: the three vertices are collinear (or coincide), or an index repeats.
bool triangle_is_degenerate(const Positions& V, const Triangle& t);
// The plain exact closed-triangle intersection test, ignoring shared indices (for the
// cross-check oracles, which only compare vertex-disjoint pairs). Non-degenerate input only.
bool triangles_touch_exact(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0, const Vec3& b1,
                           const Vec3& b2);

}  // namespace fixdec::oracle
