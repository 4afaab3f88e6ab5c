// Crossings between two frames of a triangle mesh moving linearly (x(t) = (1-t) x_t0 + t x_t1,
// t in [0,1]): every vertex that meets a non-incident triangle and every mesh edge that meets a
// non-adjacent edge (no shared vertex). A swept-AABB uniform-grid broad phase selects candidates;
// a certified floating-point separation filter (separation_filter.hpp) discards pairs that
// provably never meet, and the rest are decided by the exact rational continuous tests (doubles
// converted exactly). So the result is exact: no crossing is missed and none is invented.
//
// Semantics for cloth: contact is reported whenever the primitives touch at some t in [0,1],
// including a vertex that merely rests on (touches) a triangle at t = 0 and stays there: static
// touching is a crossing for this function. `t` is the FIRST contact time, so such a resting
// contact reports t = 0 even if the vertex later passes through the triangle.
#pragma once

#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fixdec::oracle {

struct Crossing {
    std::string kind;                   // "vertex_face" | "edge_edge"
    std::array<std::int64_t, 4> ids{};  // v,f0,f1,f2 vertex ids or ea0,ea1,eb0,eb1
    double t = 0.0;                     // time in [0,1] of first contact (within 2^-52 of exact; CrossingFinder: 2^-44)
};

// x_t0 and x_t1 must have the same number of columns, finite coordinates of magnitude at most
// 1e150, and every triangle must index into them (InputError otherwise). A triangle that
// repeats a vertex is tested as the degenerate triangle it is; its (i, i) "edge" is skipped.
// Results are sorted by (kind, ids). Each mesh edge is considered once and each unordered edge
// pair once (ids[0] < ids[1], ids[2] < ids[3], (ids[0], ids[1]) < (ids[2], ids[3])); a vertex-
// face crossing lists the face's corners in the triangle's own order. Vertices that no triangle
// uses are still tested against every triangle.
std::vector<Crossing> find_crossings(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F);

// The input checks of find_crossings (InputError naming the vertex or triangle at fault).
void check_crossing_input(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F);

}  // namespace fixdec::oracle
