// The exact proximity oracle (the accuracy ladder's rung 5): vertex-triangle pairs (the vertex
// not a corner of the triangle) and edge-edge pairs (no shared vertex) whose exact distance is
// strictly less than the thickness r. Candidates come from the oracle's box grid with one side's
// boxes inflated by r (edge boxes each by r / 2, one self search; all rounded outward); a pair
// with a corner of each primitive closer than r is decided in double with a proven margin, the
// rest by point_triangle_closer or segment_segment_closer (exact_closer_than.hpp). Only vertices
// used by a triangle take part.
// Zero-area triangles take part as their three edges; zero-length edges as points.
#pragma once

#include "core/types.hpp"
#include "oracle/oracle.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace fixdec::oracle {

struct ProximityRecord {
    bool edge_edge = false;
    // vertex_triangle: {v, f0, f1, f2}; edge_edge: {ea0, ea1, eb0, eb1} (vertex ids).
    std::array<std::uint32_t, 4> vertices{};
    std::uint32_t triangle = 0;  // vertex_triangle only: the triangle id
    double distance = 0.0;       // double approximation of the exact distance, for the log
};

struct ProximityResult {
    std::uint64_t vertex_triangle = 0;
    std::uint64_t edge_edge = 0;
    std::uint64_t total() const { return vertex_triangle + edge_edge; }
    // The first `keep` pairs: vertex-triangle pairs by (v, triangle), then edge-edge pairs by ids.
    std::vector<ProximityRecord> first;
};

// Throws InputError for a bad thickness, an index past V, or a non-finite coordinate.
ProximityResult find_proximity_pairs(const Positions& V, const std::vector<Triangle>& F, double r,
                                     std::size_t keep = 100);

// Oracle "proximity": proximity_pairs += count; the first 100 pairs of the frame are logged as
// "proximity" (detail "vertex_triangle" with ids {v, f0, f1, f2, triangle}, or "edge_edge" with
// ids {ea0, ea1, eb0, eb1}).
std::unique_ptr<Oracle> make_proximity_oracle();

}  // namespace fixdec::oracle
