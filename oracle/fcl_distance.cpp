#include "oracle/fcl_distance.hpp"

#include "oracle/cgal_triangle_triangle.hpp"
#include "oracle/cross_check_pairs.hpp"
#include "oracle/fp_traps_suspended.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>

#include <cmath>
#include <sstream>
#include <string>

namespace fixdec::oracle {

namespace {

std::string format(double d)
{
    std::ostringstream s;
    s.precision(17);
    s << d;
    return s.str();
}

class FclOracle final : public Oracle {
public:
    std::string_view name() const override { return "fcl"; }
    std::vector<Metric> measures() const override { return {Metric::oracle_disagreements}; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        if (!in.x || !in.triangles) throw InputError("oracle fcl: the frame has no positions or no triangles");
        const Positions& V = *in.x;
        const std::vector<Triangle>& F = *in.triangles;
        for (const FclComparison& c : compare_fcl_with_cgal(V, F)) {
            const bool fcl_hit = c.fcl_distance <= 0.0;
            if (c.fcl_finite && fcl_hit == c.cgal_intersect) continue;
            ++verdict.oracle_disagreements;
            Discrepancy d;
            d.frame = in.frame;
            d.kind = DiscrepancyKind::oracle_disagreement;
            d.oracle = "fcl";
            d.ids = {c.a, c.b};
            for (std::uint32_t t : {c.a, c.b})
                for (int k = 0; k < 3; ++k) d.coordinates.push_back(V.col(F[t][k]));
            d.distance = c.fcl_distance;
            d.detail = !c.fcl_finite ? std::string("fcl returned a non-finite distance")
                       : c.cgal_intersect
                           ? "fcl miss: distance " + format(c.fcl_distance) + " but CGAL says intersecting"
                           : "fcl false hit: distance 0 but CGAL says disjoint";
            verdict.discrepancies.push_back(std::move(d));
        }
    }
};

}  // namespace

std::vector<FclComparison> compare_fcl_with_cgal(const Positions& V, const std::vector<Triangle>& F)
{
    const std::vector<CrossCheckPair> pairs = cross_check_pairs(V, F);
    std::vector<FclComparison> out;
    if (pairs.empty()) return out;

    const FpTrapsSuspended fcl_arithmetic;
    // FCL's own mesh model holds the geometry the distance queries read.
    fcl::BVHModel<fcl::OBBRSSd> model;
    std::vector<fcl::Vector3d> points(static_cast<std::size_t>(V.cols()));
    for (Eigen::Index i = 0; i < V.cols(); ++i) points[static_cast<std::size_t>(i)] = V.col(i);
    std::vector<fcl::Triangle> tris;
    tris.reserve(F.size());
    for (const Triangle& t : F) tris.emplace_back(t[0], t[1], t[2]);
    model.beginModel(static_cast<int>(tris.size()), static_cast<int>(points.size()));
    model.addSubModel(points, tris);
    model.endModel();

    out.reserve(pairs.size());
    for (const CrossCheckPair& p : pairs) {
        const fcl::Triangle& ta = model.tri_indices[p.a];
        const fcl::Triangle& tb = model.tri_indices[p.b];
        const fcl::Vector3d s[3] = {model.vertices[ta[0]], model.vertices[ta[1]], model.vertices[ta[2]]};
        const fcl::Vector3d t[3] = {model.vertices[tb[0]], model.vertices[tb[1]], model.vertices[tb[2]]};
        fcl::Vector3d P, Q;
        const double d = fcl::detail::TriangleDistance<double>::triDistance(s, t, P, Q);
        const bool finite = std::isfinite(d);
        out.push_back(FclComparison{p.a, p.b, p.cgal_intersect, finite ? d : 0.0, finite});
    }
    return out;
}

std::unique_ptr<Oracle> make_fcl_oracle() { return std::make_unique<FclOracle>(); }

}  // namespace fixdec::oracle
