// The first contact time of one moving pair, decided by the cheapest test that can decide it,
// with the exact rational check last: the narrow phase of CrossingFinder. Its answer is the exact
// check's (vertex_face_first_contact / edge_edge_first_contact on the doubles converted exactly),
// bit for bit, time of impact included; only the path to it differs. In order:
//  1. the coplanarity cubic's enclosure (certified_filter.hpp, coplanarity_bound_*, ~8
//     determinants): certainly never zero on [0, 1], no contact. Most pairs whose swept boxes
//     overlap.
//  2. a separating axis (separation_filter.hpp: one fixed direction along which every point of
//     one primitive stays strictly on one side of the other's, at t = 0 and t = 1): no contact.
//     Cheap for the pairs of a sheet lying flat (coplanar neighbours), where step 1 cannot help.
//  3. touching at t = 0 (CGAL's filtered exact predicates; only when the cubic's enclosure
//     allows a zero at t = 0): first contact t = 0 exactly. The resting contact of a cloth
//     pressed flat.
//  4. the whole certified filter: "apart" decides; "collides" and "undecided" go on.
//  5. contact at the end only: exactly coplanar at t = 1 (exact orientation predicate) and
//     certainly apart on [0, 1) (apart_before_end_*): contact iff the primitives touch at t = 1
//     (exact predicate), at t = 1 exactly. A vertex landing on a face in the floor plane.
//  6. the exact rational check (real_root.hpp), for the time of impact of every other contact.
// Steps 3 and 5 leave degenerate primitives (a zero-area triangle, a zero-length edge) to step 5.
#pragma once

#include "core/types.hpp"

#include <optional>

namespace fixdec::oracle {

// Which step decided a pair (for counters).
enum class ContactPath {
    never_coplanar,
    separating_axis,
    touching_at_start,
    filter_apart,
    contact_at_end,
    exact,
};

struct PairContact {
    std::optional<double> t;  // first contact time in [0, 1]; nullopt: never meet
    ContactPath path = ContactPath::exact;
};

// Arguments in the order of a Sample-Queries vertex-face / edge-edge query. Coordinates must be
// finite (InputError otherwise, from the exact check).
PairContact vertex_face_contact(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1);
PairContact edge_edge_contact(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                              const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1);

}  // namespace fixdec::oracle
