// The off-the-shelf peers of the primitive broad phase (core/collision/primitive_broadphase.hpp)
// on the same primitives, shared by primitive_broadphase_bench.cpp (the ccd rung's swept boxes)
// and proximity_broadphase_bench.cpp (the proximity rung's): CGAL's box_intersection_d and FCL's
// DynamicAABBTreeCollisionManager. Both get the boxes the broad phase builds: each vertex's box
// of x0 and x1 grown by the margin plus the 4e-16 |x| rounding allowance (the same expression,
// fp-contract off), edges' and triangles' boxes the unions of their vertices'; vertex boxes are
// intersected with triangle boxes, edge boxes with each other (closed boxes), with the broad
// phase's exclusions (a vertex in its own face, edges sharing a vertex). Including files need
// -frounding-math (CGAL).
#pragma once

#include "core/collision/primitive_broadphase.hpp"

#include <CGAL/box_intersection_d.h>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace fixdec::bench {

// The peer: CGAL's box intersection on the same boxes, with the same exclusions.
class CgalPeer {
public:
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;

    CgalPeer(const std::vector<Triangle>& triangles, std::uint32_t vertices)
        : m_tris(triangles), m_edges(mesh_edges(triangles)), m_vlo(vertices), m_vhi(vertices)
    {}

    void find(const Positions& x0, const Positions& x1, double margin)
    {
        const auto n = static_cast<std::uint32_t>(m_vlo.size());
        m_vboxes.clear();
        for (std::uint32_t p = 0; p < n; ++p) {
            const Vec3 lo = x0.col(p).cwiseMin(x1.col(p)), hi = x0.col(p).cwiseMax(x1.col(p));
            m_vlo[p] = lo.array() - margin - 4e-16 * lo.array().abs();
            m_vhi[p] = hi.array() + margin + 4e-16 * hi.array().abs();
            m_vboxes.push_back(box(m_vlo[p], m_vhi[p], p));
        }
        m_tboxes.clear();
        for (std::uint32_t t = 0; t < m_tris.size(); ++t) {
            const Triangle& tri = m_tris[t];
            const Vec3 lo = m_vlo[tri[0]].cwiseMin(m_vlo[tri[1]]).cwiseMin(m_vlo[tri[2]]);
            const Vec3 hi = m_vhi[tri[0]].cwiseMax(m_vhi[tri[1]]).cwiseMax(m_vhi[tri[2]]);
            m_tboxes.push_back(box(lo, hi, t));
        }
        m_eboxes.clear();
        for (std::uint32_t e = 0; e < m_edges.size(); ++e) {
            const Edge& ed = m_edges[e];
            m_eboxes.push_back(box(m_vlo[ed.a].cwiseMin(m_vlo[ed.b]), m_vhi[ed.a].cwiseMax(m_vhi[ed.b]), e));
        }
        m_vf.clear();
        m_ee.clear();
        CGAL::box_intersection_d(m_vboxes.begin(), m_vboxes.end(), m_tboxes.begin(), m_tboxes.end(),
                                 [&](const Box& v, const Box& f) {
                                     const Triangle& t = m_tris[f.info()];
                                     const std::uint32_t id = v.info();
                                     if (t[0] != id && t[1] != id && t[2] != id) m_vf.push_back({id, f.info()});
                                 });
        CGAL::box_self_intersection_d(m_eboxes.begin(), m_eboxes.end(), [&](const Box& x, const Box& y) {
            const Edge& p = m_edges[x.info()];
            const Edge& q = m_edges[y.info()];
            if (p.a != q.a && p.a != q.b && p.b != q.a && p.b != q.b)
                m_ee.push_back({std::min(x.info(), y.info()), std::max(x.info(), y.info())});
        });
    }
    const std::vector<VertexFaceCandidate>& vertex_face() const { return m_vf; }
    const std::vector<EdgeEdgeCandidate>& edge_edge() const { return m_ee; }

private:
    static Box box(const Vec3& lo, const Vec3& hi, std::uint32_t info)
    {
        return Box(CGAL::Bbox_3(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()), info);
    }

    std::vector<Triangle> m_tris;
    std::vector<Edge> m_edges;
    std::vector<Vec3> m_vlo, m_vhi;
    std::vector<Box> m_vboxes, m_tboxes, m_eboxes;
    std::vector<VertexFaceCandidate> m_vf;
    std::vector<EdgeEdgeCandidate> m_ee;
};

// The second peer: FCL's DynamicAABBTreeCollisionManager, one manager of vertex boxes, one of
// triangle boxes (their trees collided against each other) and one of edge boxes (self-collided),
// kept from one call to the next as FCL is used in a simulation: a call sets every object's box
// and update()s the managers (refit, then FCL's rebalancing). The objects' world boxes are set to
// the exact boxes (FCL would compute a box from a shape and a transform, rounded differently).
class FclPeer {
public:
    FclPeer(const std::vector<Triangle>& triangles, std::uint32_t vertices)
        : m_tris(triangles), m_edges(mesh_edges(triangles)), m_vlo(vertices), m_vhi(vertices)
    {
        const auto shape = std::make_shared<fcl::Sphered>(1.0);
        const auto make = [&](std::vector<std::unique_ptr<Object>>& objects, std::size_t count, int kind) {
            for (std::size_t i = 0; i < count; ++i)
                objects.push_back(std::make_unique<Object>(shape, kind, static_cast<std::uint32_t>(i)));
        };
        make(m_vobj, vertices, 0);
        make(m_tobj, m_tris.size(), 1);
        make(m_eobj, m_edges.size(), 2);
        for (auto& o : m_vobj) m_vman.registerObject(o.get());
        for (auto& o : m_tobj) m_tman.registerObject(o.get());
        for (auto& o : m_eobj) m_eman.registerObject(o.get());
        m_vman.setup();
        m_tman.setup();
        m_eman.setup();
    }

    void find(const Positions& x0, const Positions& x1, double margin)
    {
        const auto n = static_cast<std::uint32_t>(m_vlo.size());
        for (std::uint32_t p = 0; p < n; ++p) {
            const Vec3 lo = x0.col(p).cwiseMin(x1.col(p)), hi = x0.col(p).cwiseMax(x1.col(p));
            m_vlo[p] = lo.array() - margin - 4e-16 * lo.array().abs();
            m_vhi[p] = hi.array() + margin + 4e-16 * hi.array().abs();
            m_vobj[p]->set(m_vlo[p], m_vhi[p]);
        }
        for (std::size_t t = 0; t < m_tris.size(); ++t) {
            const Triangle& tri = m_tris[t];
            m_tobj[t]->set(m_vlo[tri[0]].cwiseMin(m_vlo[tri[1]]).cwiseMin(m_vlo[tri[2]]),
                           m_vhi[tri[0]].cwiseMax(m_vhi[tri[1]]).cwiseMax(m_vhi[tri[2]]));
        }
        for (std::size_t e = 0; e < m_edges.size(); ++e) {
            const Edge& ed = m_edges[e];
            m_eobj[e]->set(m_vlo[ed.a].cwiseMin(m_vlo[ed.b]), m_vhi[ed.a].cwiseMax(m_vhi[ed.b]));
        }
        m_vman.update();
        m_tman.update();
        m_eman.update();
        m_vf.clear();
        m_ee.clear();
        m_vman.collide(&m_tman, this, &FclPeer::on_pair);
        m_eman.collide(this, &FclPeer::on_pair);
    }
    const std::vector<VertexFaceCandidate>& vertex_face() const { return m_vf; }
    const std::vector<EdgeEdgeCandidate>& edge_edge() const { return m_ee; }

private:
    class Object : public fcl::CollisionObjectd {
    public:
        Object(const std::shared_ptr<fcl::CollisionGeometryd>& shape, int kind, std::uint32_t id)
            : fcl::CollisionObjectd(shape), kind(kind), id(id)
        {}
        void set(const Vec3& lo, const Vec3& hi)
        {
            aabb.min_ = lo;
            aabb.max_ = hi;
        }
        int kind;  // 0 vertex, 1 triangle, 2 edge
        std::uint32_t id;
    };

    static bool on_pair(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* self)
    {
        auto& peer = *static_cast<FclPeer*>(self);
        const auto* p = static_cast<const Object*>(a);
        const auto* q = static_cast<const Object*>(b);
        if (p->kind == 2) {
            const Edge& x = peer.m_edges[p->id];
            const Edge& y = peer.m_edges[q->id];
            if (x.a != y.a && x.a != y.b && x.b != y.a && x.b != y.b)
                peer.m_ee.push_back({std::min(p->id, q->id), std::max(p->id, q->id)});
            return false;
        }
        if (p->kind == 1) std::swap(p, q);
        const Triangle& t = peer.m_tris[q->id];
        if (t[0] != p->id && t[1] != p->id && t[2] != p->id) peer.m_vf.push_back({p->id, q->id});
        return false;  // go on
    }

    std::vector<Triangle> m_tris;
    std::vector<Edge> m_edges;
    std::vector<Vec3> m_vlo, m_vhi;
    std::vector<std::unique_ptr<Object>> m_vobj, m_tobj, m_eobj;
    fcl::DynamicAABBTreeCollisionManagerd m_vman, m_tman, m_eman;
    std::vector<VertexFaceCandidate> m_vf;
    std::vector<EdgeEdgeCandidate> m_ee;
};

}  // namespace fixdec::bench
