// Oracle "continuous": judges the motion within every substep, not only where the frame ends.
// Between a substep's start and end positions every vertex and every edge moves linearly; each
// vertex that meets a non-incident triangle and each edge that meets a non-adjacent edge (no
// shared vertex) at some t in [0, 1] is a crossing, found exactly (crossing_finder.hpp: the same
// answer as find_crossings, crossings.hpp). Touching counts: for a cloth of thickness r > 0,
// primitives at distance 0 are already a failure.
//
// Each contact is counted in the substep where it begins. A pair whose first contact is at t = 0
// of a substep was touching at t = 1 of the substep before (its start positions are that one's
// end positions, exactly), which reported it; so t = 0 contacts are reported only by the first
// substep this oracle judges (contact already present where the run starts). A cloth pressed
// flat on a plane (crumple-squeeze: folded layers projected onto y = 0) would otherwise report
// the same resting contact again in every substep.
//
// check_substep adds one "crossing" record per crossing (crossings += 1): ids the 4 vertex ids
// (vertex_face: v, f0, f1, f2; edge_edge: ea0, ea1, eb0, eb1), coordinates those 4 vertices at the
// substep's start then at its end, time_of_impact the first contact time in [0, 1], substep, and
// detail the kind. The end-of-frame check() counts nothing.
#pragma once

#include "oracle/continuous/crossing_finder.hpp"
#include "oracle/oracle.hpp"

#include <memory>

namespace fixdec::oracle {

std::unique_ptr<Oracle> make_continuous_oracle();

// The work counters of a continuous oracle (calls, candidate rebuilds, exact checks); nullptr
// for any other oracle. For benchmarks.
const CrossingFinderStats* continuous_oracle_stats(const Oracle& oracle);

}  // namespace fixdec::oracle
