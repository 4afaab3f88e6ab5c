// The exact contact ground truth: every particle pair that is not a topological neighbour and
// whose exact distance is strictly less than the thickness r. Neighbours follow the engine's
// rule: on a grid cloth (grid.nx > 0) the Chebyshev grid distance is at most neighbour_rings; on
// a mesh (grid.nx == 0) the two vertices share a triangle. Candidates come from the oracle's own
// point grid (details/point_grid.hpp: cells a little wider than r, so no pair closer than r is
// lost, each cell against its 13 forward neighbours); every candidate is decided by
// point_point_closer (exact_closer_than.hpp), never by the engine's core/geometry code.
#pragma once

#include "oracle/oracle.hpp"

#include <memory>
#include <vector>

namespace fixdec::oracle {

// Sorted ascending by (i, j). Throws InputError for a negative or non-finite thickness, a grid
// whose size is not the particle count, or a mesh frame without triangles.
std::vector<ParticlePair> ground_truth_contacts(const FrameInput& in);

// Oracle "contacts". check() (the end-of-frame configuration, substep -1): contacts += ground-truth
// pairs, and detections_judged += 1 when the engine's pairs are given. check_detection() judges one
// broad-phase call inside a substep (in.substep >= 0) and adds detections_judged += 1, never contacts. Both compare the engine's pairs when given, as returned
// (any order, (i, j) or (j, i), copies): every ground-truth pair the engine lacks is a
// "missed_contact" (ids {i, j}, both positions, distance; missed_contacts += 1); every engine pair
// that is not a ground-truth contact an "extra_contact" (detail says why: neighbours, not closer
// than r, or an invalid pair; extra_contacts += 1); every copy of a pair beyond its first a
// "duplicate_contact" (duplicate_contacts += 1). Each record carries in.substep. The search and
// the sorts run on options.threads threads (the same verdict, records in the same order, for
// every count).
std::unique_ptr<Oracle> make_contacts_oracle(const OracleOptions& options = {});

}  // namespace fixdec::oracle
