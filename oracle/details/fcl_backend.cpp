#include "oracle/details/fcl_backend.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>

#include <cmath>
#include <sstream>

namespace fixdec::oracle::details {

namespace {

std::string format(double d)
{
    std::ostringstream s;
    s.precision(17);
    s << d;
    return s.str();
}

}  // namespace

// FCL's own mesh model holds the geometry the distance queries read.
struct FclBackend::Model {
    fcl::BVHModel<fcl::OBBRSSd> bvh;
};

FclBackend::FclBackend() = default;
FclBackend::~FclBackend() = default;

void FclBackend::prepare(const Positions& V, const std::vector<Triangle>& F)
{
    m_model = std::make_unique<Model>();
    std::vector<fcl::Vector3d> points(static_cast<std::size_t>(V.cols()));
    for (Eigen::Index i = 0; i < V.cols(); ++i) points[static_cast<std::size_t>(i)] = V.col(i);
    std::vector<fcl::Triangle> tris;
    tris.reserve(F.size());
    for (const Triangle& t : F) tris.emplace_back(t[0], t[1], t[2]);
    m_model->bvh.beginModel(static_cast<int>(tris.size()), static_cast<int>(points.size()));
    m_model->bvh.addSubModel(points, tris);
    m_model->bvh.endModel();
}

void FclBackend::compare(const Positions&, const std::vector<Triangle>&, const CrossCheckPair& p,
                         std::vector<CrossCheckComparison>& out)
{
    const fcl::BVHModel<fcl::OBBRSSd>& model = m_model->bvh;
    const fcl::Triangle& ta = model.tri_indices[p.a];
    const fcl::Triangle& tb = model.tri_indices[p.b];
    const fcl::Vector3d s[3] = {model.vertices[ta[0]], model.vertices[ta[1]], model.vertices[ta[2]]};
    const fcl::Vector3d t[3] = {model.vertices[tb[0]], model.vertices[tb[1]], model.vertices[tb[2]]};
    fcl::Vector3d P, Q;
    const double d = fcl::detail::TriangleDistance<double>::triDistance(s, t, P, Q);
    const bool finite = std::isfinite(d);
    CrossCheckComparison& c = out.emplace_back();
    c.a = p.a;
    c.b = p.b;
    c.cgal_intersect = p.cgal_intersect;
    c.method = "fcl";
    c.finite = finite;
    c.distance = finite ? d : 0.0;
    c.library_intersect = c.distance <= 0.0;
}

std::string FclBackend::detail(const CrossCheckComparison& c) const
{
    if (!c.finite) return "fcl returned a non-finite distance";
    return c.cgal_intersect ? "fcl miss: distance " + format(c.distance) + " but CGAL says intersecting"
                            : "fcl false hit: distance 0 but CGAL says disjoint";
}

}  // namespace fixdec::oracle::details
