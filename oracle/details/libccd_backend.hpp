// The narrow test of the "libccd" cross-check (ccd_gjk.hpp): libccd's GJK (ccdGJKIntersect) and
// MPR (ccdMPRIntersect) on a pair of triangles, each triangle given to libccd by its support
// function (the vertex farthest along the direction) and its centroid, with libccd's default
// tolerances and an iteration bound.
#pragma once

#include "oracle/cross_check.hpp"

namespace fixdec::oracle::details {

enum class CcdMethod { gjk, mpr };

// libccd on one pair of triangles. Floating-point traps must be suspended by the caller.
bool libccd_intersect(CcdMethod method, const Vec3 ta[3], const Vec3 tb[3]);

class LibccdBackend final : public CrossCheckBackend {
public:
    void prepare(const Positions&, const std::vector<Triangle>&) override {}
    // Two comparisons per pair: "gjk", then "mpr".
    void compare(const Positions& V, const std::vector<Triangle>& F, const CrossCheckPair& p,
                 std::vector<CrossCheckComparison>& out) override;
    // "gjk miss" / "mpr miss" (CGAL: intersecting, libccd: not), "gjk false hit" / "mpr false hit".
    std::string detail(const CrossCheckComparison& c) const override;
};

}  // namespace fixdec::oracle::details
