// The first contact time of one moving pair, decided by the cheapest test that can decide it,
// with the exact rational check last: the narrow phase of CrossingFinder. Its answer is the exact
// check's (vertex_face_first_contact / edge_edge_first_contact on the doubles converted exactly):
// the same contact or none, always; the same time of impact bit for bit, except for a crossing
// certified by step 4 with its time bracketed in doubles (certified_crossing), within
// kCertifiedTimeError (2^-45) of the exact first contact time, so within 2^-44 of the exact
// check's double. A certified contact whose root doubles cannot bracket that finely (motion tiny
// against the coordinates) is timed by exact bisection (root_time.hpp: the exact check's double;
// certified_exact_time), and so is every contact of step 4b. In order:
//  1. the coplanarity cubic's enclosure (certified_filter.hpp, coplanarity_bound_*, ~8
//     determinants): certainly never zero on [0, 1], no contact. Most pairs whose swept boxes
//     overlap.
//  2. a separating axis (separation_filter.hpp: one fixed direction along which every point of
//     one primitive stays strictly on one side of the other's, at t = 0 and t = 1): no contact.
//     Cheap for the pairs of a sheet lying flat (coplanar neighbours), where step 1 cannot help.
//  3. touching at t = 0 (CGAL's filtered exact predicates; only when the cubic's enclosure
//     allows a zero at t = 0): first contact t = 0 exactly. The resting contact of a cloth
//     pressed flat.
//  4. the whole certified filter, walked from t = 0 (first_contact_filter_*): "apart" decides;
//     so does a certified first contact (a single coplanarity root inside a subinterval where
//     the primitives certainly meet when coplanar, all before it apart), its time bracketed in
//     doubles (certified_crossing) or timed exactly (certified_exact_time); "undecided" goes on.
//     Most real crossings within a substep.
//  4b. the plane-edge stage (plane_edge_first_contact_*): one primitive in an axis-aligned plane,
//     the other meeting it there only along an edge or at an endpoint (its other corner lifted):
//     a certified 2D point-segment first contact (a cloth on the floor with a vertex lifted, the
//     contact on a face's boundary, which step 4 cannot prove). Only "collides" decides.
//  4c. the planar filter (planar_first_contact_*: all eight points in one axis-aligned plane),
//     its contacts timed as in step 4.
//  5. contact at the end only: exactly coplanar at t = 1 (exact orientation predicate) and
//     certainly apart on [0, 1) (apart_before_end_*): contact iff the primitives touch at t = 1
//     (exact predicate), at t = 1 exactly. A vertex landing on a face in the floor plane.
//  6. the exact rational check (real_root.hpp), for the time of impact of every other contact.
// Steps 3 and 5 leave degenerate primitives (a zero-area triangle, a zero-length edge) to step 5.
// A hint (PairHint: what decided the pair in the previous substep) moves step 3 or step 2 (with
// its axis tried first) to the front; nothing else changes.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <optional>

namespace fixdec::oracle {

// Which step decided a pair (for counters).
enum class ContactPath {
    never_coplanar,
    separating_axis,
    touching_at_start,
    filter_apart,
    certified_crossing,
    certified_exact_time,
    contact_at_end,
    exact,
};

struct PairContact {
    std::optional<double> t;  // first contact time in [0, 1]; nullopt: never meet
    ContactPath path = ContactPath::exact;
    std::int8_t axis = -1;  // path separating_axis: which axis (separation_filter.hpp)
};

// What decided a pair in the caller's previous substep (its PairContact's path and axis), tried
// first: a separating axis, or touching at t = 0. Any hint gives the same answer (each shortcut
// is one of the certified steps, and touching at t = 0 is the first contact whatever follows);
// only the cost changes. The default hint is none.
struct PairHint {
    ContactPath path = ContactPath::exact;
    std::int8_t axis = -1;
};

// Arguments in the order of a Sample-Queries vertex-face / edge-edge query. Coordinates must be
// finite (InputError otherwise, from the exact check).
PairContact vertex_face_contact(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1,
                                PairHint hint = {});
PairContact edge_edge_contact(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                              const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1,
                              PairHint hint = {});

}  // namespace fixdec::oracle
