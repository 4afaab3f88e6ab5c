// The inexact cross-checks (fcl, libccd) and the one check loop they share. A cross-check is
// compared with CGAL on the cross-check pairs: the candidates of the shared triangle broad phase
// (triangle_broad_phase.hpp) that are both non-degenerate and share no vertex, each with CGAL's
// exact verdict (triangles_touch_exact). Pairs that share a vertex always touch there, so a
// plain "do they intersect" library test cannot judge them; the exact oracle alone applies the
// adjacency rule to those.
//
// The loop: cross-check pairs -> the library's narrow test (a CrossCheckBackend, with one or more
// methods: libccd's GJK and MPR, FCL's triangle distance) -> one comparison per method and pair ->
// each comparison that disagrees with CGAL (or where the library returned a non-finite value) is
// one "oracle_disagreement" record (ids {ta, tb}, the 6 vertices, distance = the library's
// distance where it measures one, else 0; detail from the backend), counted in
// oracle_disagreements: a fault of the inexact library, never an engine error.
#pragma once

#include "oracle/oracle.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::oracle {

struct CrossCheckPair {
    std::uint32_t a = 0;
    std::uint32_t b = 0;
    bool cgal_intersect = false;
};

// Sorted by (a, b), a < b. Throws InputError for an invalid mesh.
std::vector<CrossCheckPair> cross_check_pairs(const Positions& V, const std::vector<Triangle>& F);

// One method's verdict on one cross-check pair, beside CGAL's.
struct CrossCheckComparison {
    std::uint32_t a = 0, b = 0;
    bool cgal_intersect = false;
    std::string_view method;  // the library's test: "fcl", "gjk", "mpr" (a static string)
    bool library_intersect = false;
    bool finite = true;     // false: the library returned a non-finite value (always a disagreement)
    double distance = 0.0;  // the library's distance (0 when it measures none or it was not finite)
    bool disagrees() const { return !finite || library_intersect != cgal_intersect; }
};

// The narrow test of a cross-check library. The loop calls prepare once per frame that has
// cross-check pairs, then compare on each pair in order, all with floating-point traps suspended
// (fp_traps_suspended.hpp: the libraries divide by zero by design).
class CrossCheckBackend {
public:
    virtual ~CrossCheckBackend() = default;
    virtual void prepare(const Positions& V, const std::vector<Triangle>& F) = 0;
    // Appends one comparison per method of the library (a, b and cgal_intersect from p).
    virtual void compare(const Positions& V, const std::vector<Triangle>& F, const CrossCheckPair& p,
                         std::vector<CrossCheckComparison>& out) = 0;
    // The detail of the record of a comparison that disagrees.
    virtual std::string detail(const CrossCheckComparison& c) const = 0;
};

// Every cross-check pair's comparisons, in pair order (for the oracles, tests and benchmarks).
std::vector<CrossCheckComparison> compare_with_cgal(const Positions& V, const std::vector<Triangle>& F,
                                                    CrossCheckBackend& backend);

// The check of a cross-check oracle named `oracle` on one frame: the records and the count above
// added to `verdict`.
void check_cross_check(std::string_view oracle, const FrameInput& in, CrossCheckBackend& backend,
                       FrameVerdict& verdict);

}  // namespace fixdec::oracle
