// The pairs an inexact cross-check (fcl, ccd) is compared on: the broad-phase candidates of the
// cgal oracle that share no vertex and are both non-degenerate, with CGAL's exact verdict.
// Pairs that share a vertex always touch there, so a plain "do they intersect" library test
// cannot judge them; the exact oracle alone applies the adjacency rule to those.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <vector>

namespace fixdec::oracle {

struct CrossCheckPair {
    std::uint32_t a = 0;
    std::uint32_t b = 0;
    bool cgal_intersect = false;
};

// Sorted by (a, b), a < b. Throws InputError for an invalid mesh.
std::vector<CrossCheckPair> cross_check_pairs(const Positions& V, const std::vector<Triangle>& F);

}  // namespace fixdec::oracle
