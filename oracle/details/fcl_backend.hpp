// The narrow test of the "fcl" cross-check (fcl_distance.hpp): the frame's mesh in an FCL
// BVHModel<OBBRSS>, and per pair FCL's triangle-triangle distance
// (TriangleDistance::triDistance, which returns 0 for intersecting triangles) on the model's
// vertices. FCL "intersects" when that distance is <= 0.
#pragma once

#include "oracle/cross_check.hpp"

#include <memory>

namespace fixdec::oracle::details {

class FclBackend final : public CrossCheckBackend {
public:
    FclBackend();
    ~FclBackend() override;
    FclBackend(const FclBackend&) = delete;
    FclBackend& operator=(const FclBackend&) = delete;

    // A fresh model per frame (FCL's beginModel on a built model warns and clears it).
    void prepare(const Positions& V, const std::vector<Triangle>& F) override;
    void compare(const Positions& V, const std::vector<Triangle>& F, const CrossCheckPair& p,
                 std::vector<CrossCheckComparison>& out) override;
    // "fcl miss: distance D but CGAL says intersecting", "fcl false hit: distance 0 but CGAL
    // says disjoint", "fcl returned a non-finite distance".
    std::string detail(const CrossCheckComparison& c) const override;

private:
    struct Model;
    std::unique_ptr<Model> m_model;
};

}  // namespace fixdec::oracle::details
