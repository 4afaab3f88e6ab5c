// The exact triangle-triangle oracle: every pair of triangles of a mesh that intersect (closed
// triangles: touching counts), decided with CGAL's exact predicates
// (Exact_predicates_inexact_constructions_kernel: filtered, exact for the given doubles).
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
// plane and no interior; they are counted and listed in `degenerate`, and tested as the segment
// or point they are, under the same rule (adjacency_rule.hpp, collapsed_pair_intersects): a
// collapsed triangle that pierces a sheet is a penetration like any other.
#pragma once

#include "core/types.hpp"
#include "oracle/aabb_grid.hpp"
#include "oracle/oracle.hpp"
#include "oracle/plane_filter.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fixdec::oracle {

enum class Adjacency { disjoint, shared_vertex, shared_edge };
const char* adjacency_name(Adjacency a);
// What a penetration record's detail says: "intersecting triangles; adjacency: no shared vertex"
// (shared vertex, shared edge).
std::string penetration_detail(Adjacency a);

// Topological relation of two triangles by their vertex indices.
Adjacency adjacency_of(const Triangle& a, const Triangle& b);

struct AdjacencyCounts {
    std::uint64_t disjoint = 0;
    std::uint64_t shared_vertex = 0;
    std::uint64_t shared_edge = 0;
};

struct TriTriResult {
    // Intersecting pairs (a < b), sorted ascending, and each pair's adjacency class.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<Adjacency> adjacency;
    AdjacencyCounts by_adjacency;
    std::uint64_t degenerate_triangles = 0;
    std::vector<std::uint32_t> degenerate;  // ids of the zero-area triangles, ascending
    std::uint64_t candidate_pairs = 0;      // pairs whose boxes overlap (broad-phase output)
};

// Buffers find_intersecting_triangles reuses from one call to the next (the cgal oracle keeps
// one); holds no result.
struct TriTriWorkspace {
    std::vector<FilteredPlane> planes;        // per triangle (unused for degenerate ones)
    std::vector<Aabb> boxes;                  // of the non-degenerate triangles
    std::vector<std::uint32_t> box_triangle;  // the triangle of each box
    std::vector<Aabb> degenerate_boxes;
    std::vector<IndexPair> candidates;
    OverlapFinder finder;
};

// Throws InputError when a triangle indexes past V. Every pair passes the semi-static plane
// filter of plane_filter.hpp first, which only ever certifies "does not count"; every other pair
// is decided by the rule above with CGAL's exact predicates.
TriTriResult find_intersecting_triangles(const Positions& V, const std::vector<Triangle>& F);
TriTriResult find_intersecting_triangles(const Positions& V, const std::vector<Triangle>& F, TriTriWorkspace& work);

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

// Pairs of triangles whose boxes overlap, (a < b): the broad phase shared by cgal, fcl and libccd.
std::vector<std::pair<std::uint32_t, std::uint32_t>> triangle_candidate_pairs(const Positions& V,
                                                                              const std::vector<Triangle>& F);

// Checks that every index of F is < V.cols() and every coordinate is finite (InputError).
void validate_mesh(const Positions& V, const std::vector<Triangle>& F);

// Oracle "cgal": penetrations += intersecting pairs; one "penetration" discrepancy per pair
// (ids {ta, tb}, coordinates = the 6 vertices, detail = penetration_detail) and one
// "degenerate_triangle" record per zero-area triangle (ids {t}, its 3 vertices), which is
// judged in the pair tests all the same.
std::unique_ptr<Oracle> make_cgal_oracle();

}  // namespace fixdec::oracle
