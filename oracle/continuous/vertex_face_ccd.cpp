#include "oracle/continuous/vertex_face_ccd.hpp"

#include "oracle/continuous/first_contact.hpp"
#include "oracle/continuous/point_segment.hpp"
#include "oracle/continuous/polynomial.hpp"

#include <optional>

namespace fixdec::oracle {
namespace {

class VertexFace {
public:
    VertexFace(const RationalPoint& v0, const RationalPoint& a0, const RationalPoint& b0, const RationalPoint& c0,
               const RationalPoint& v1, const RationalPoint& a1, const RationalPoint& b1, const RationalPoint& c1)
        : p_(linear_trajectory(v0, v1)),
          a_(linear_trajectory(a0, a1)),
          b_(linear_trajectory(b0, b1)),
          c_(linear_trajectory(c0, c1))
    {
        n_ = cross(b_ - a_, c_ - a_);
        coplanar_ = dot(n_, p_ - a_);
    }

    std::vector<Polynomial> candidates() const
    {
        if (!coplanar_.is_zero()) return {coplanar_};
        std::vector<Polynomial> out{Polynomial::identity()};
        PointSegment(p_, a_, b_).append_candidates(out);
        PointSegment(p_, b_, c_).append_candidates(out);
        PointSegment(p_, c_, a_).append_candidates(out);
        return out;
    }

    // Precondition: the four points are coplanar at r.
    bool inside_at(RealRoot& r)
    {
        if (!sides_) {
            // s_k >= 0 iff p is on the inner side of edge k, measured against the triangle's own
            // normal, so either winding works.
            sides_ = Sides{dot(n_, n_), dot(cross(b_ - a_, p_ - a_), n_), dot(cross(c_ - b_, p_ - b_), n_),
                           dot(cross(a_ - c_, p_ - c_), n_)};
        }
        if (r.sign_of(sides_->area2) > 0)
            return r.sign_of(sides_->s_a) >= 0 && r.sign_of(sides_->s_b) >= 0 && r.sign_of(sides_->s_c) >= 0;
        // Zero area: the triangle is the union of its edges.
        return PointSegment(p_, a_, b_).contains_at(r) || PointSegment(p_, b_, c_).contains_at(r) ||
               PointSegment(p_, c_, a_).contains_at(r);
    }

private:
    struct Sides {
        Polynomial area2, s_a, s_b, s_c;
    };
    PolyVec3 p_, a_, b_, c_, n_;
    Polynomial coplanar_;
    std::optional<Sides> sides_;
};

std::optional<double> run(const RationalPoint& v0, const RationalPoint& a0, const RationalPoint& b0,
                          const RationalPoint& c0, const RationalPoint& v1, const RationalPoint& a1,
                          const RationalPoint& b1, const RationalPoint& c1, ContactSearch mode)
{
    VertexFace q(v0, a0, b0, c0, v1, a1, b1, c1);
    return first_contact(
        q.candidates(), [&q](RealRoot& r) { return q.inside_at(r); }, mode);
}

}  // namespace

bool vertex_face_ccd(const RationalPoint& v_t0, const RationalPoint& f0_t0, const RationalPoint& f1_t0,
                     const RationalPoint& f2_t0, const RationalPoint& v_t1, const RationalPoint& f0_t1,
                     const RationalPoint& f1_t1, const RationalPoint& f2_t1)
{
    return run(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1, ContactSearch::any).has_value();
}

std::optional<double> vertex_face_first_contact(const RationalPoint& v_t0, const RationalPoint& f0_t0,
                                                const RationalPoint& f1_t0, const RationalPoint& f2_t0,
                                                const RationalPoint& v_t1, const RationalPoint& f0_t1,
                                                const RationalPoint& f1_t1, const RationalPoint& f2_t1)
{
    return run(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1, ContactSearch::earliest);
}

CcdDecision vertex_face_ccd_decision(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                     const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1)
{
    switch (filter_vertex_face(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1)) {
    case FilterVerdict::apart: return {false, true};
    case FilterVerdict::collides: return {true, true};
    case FilterVerdict::undecided: break;
    }
    const RationalQuery q = to_rational_query(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1);
    return {vertex_face_ccd(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]), false};
}

bool vertex_face_ccd(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0, const Vec3& v_t1,
                     const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1)
{
    return vertex_face_ccd_decision(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1).collides;
}

std::optional<double> vertex_face_first_contact(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0,
                                                const Vec3& f2_t0, const Vec3& v_t1, const Vec3& f0_t1,
                                                const Vec3& f1_t1, const Vec3& f2_t1)
{
    // Only "apart" helps here: "collides" carries no time.
    if (filter_vertex_face(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1) == FilterVerdict::apart)
        return std::nullopt;
    const RationalQuery q = to_rational_query(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1);
    return vertex_face_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
}

}  // namespace fixdec::oracle
