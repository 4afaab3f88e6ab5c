#include "oracle/continuous/edge_edge_ccd.hpp"

#include "oracle/continuous/first_contact.hpp"
#include "oracle/continuous/point_segment.hpp"
#include "oracle/continuous/polynomial.hpp"

#include <optional>

namespace fixdec::oracle {
namespace {

class EdgeEdge {
public:
    EdgeEdge(const RationalPoint& a0_0, const RationalPoint& a1_0, const RationalPoint& b0_0, const RationalPoint& b1_0,
             const RationalPoint& a0_1, const RationalPoint& a1_1, const RationalPoint& b0_1, const RationalPoint& b1_1)
        : a0_(linear_trajectory(a0_0, a0_1)),
          a1_(linear_trajectory(a1_0, a1_1)),
          b0_(linear_trajectory(b0_0, b0_1)),
          b1_(linear_trajectory(b1_0, b1_1))
    {
        da_ = a1_ - a0_;
        db_ = b1_ - b0_;
        m_ = cross(da_, db_);
        coplanar_ = dot(m_, b0_ - a0_);
    }

    std::vector<Polynomial> candidates() const
    {
        if (!coplanar_.is_zero()) return {coplanar_};
        std::vector<Polynomial> out{Polynomial::identity()};
        PointSegment(a0_, b0_, b1_).append_candidates(out);
        PointSegment(a1_, b0_, b1_).append_candidates(out);
        PointSegment(b0_, a0_, a1_).append_candidates(out);
        PointSegment(b1_, a0_, a1_).append_candidates(out);
        return out;
    }

    // Precondition: the four end points are coplanar at r.
    bool intersect_at(RealRoot& r)
    {
        if (!params_) {
            // a0 + u da = b0 + w db  =>  u |m|^2 = ((b0-a0) x db) . m,  w |m|^2 = ((b0-a0) x da) . m
            const PolyVec3 e = b0_ - a0_;
            params_ = Params{dot(m_, m_), dot(cross(e, db_), m_), dot(cross(e, da_), m_)};
        }
        const Params& q = *params_;
        if (r.sign_of(q.m2) > 0)
            return r.sign_of(q.u) >= 0 && r.sign_of(q.m2 - q.u) >= 0 && r.sign_of(q.w) >= 0 &&
                   r.sign_of(q.m2 - q.w) >= 0;
        // Parallel or zero-length: they meet iff an end point of one lies on the other.
        return PointSegment(a0_, b0_, b1_).contains_at(r) || PointSegment(a1_, b0_, b1_).contains_at(r) ||
               PointSegment(b0_, a0_, a1_).contains_at(r) || PointSegment(b1_, a0_, a1_).contains_at(r);
    }

private:
    struct Params {
        Polynomial m2, u, w;  // |m|^2 and the scaled segment parameters
    };
    PolyVec3 a0_, a1_, b0_, b1_, da_, db_, m_;
    Polynomial coplanar_;
    std::optional<Params> params_;
};

std::optional<double> run(const RationalPoint& a0_0, const RationalPoint& a1_0, const RationalPoint& b0_0,
                          const RationalPoint& b1_0, const RationalPoint& a0_1, const RationalPoint& a1_1,
                          const RationalPoint& b0_1, const RationalPoint& b1_1, ContactSearch mode)
{
    EdgeEdge q(a0_0, a1_0, b0_0, b1_0, a0_1, a1_1, b0_1, b1_1);
    return first_contact(
        q.candidates(), [&q](RealRoot& r) { return q.intersect_at(r); }, mode);
}

}  // namespace

bool edge_edge_ccd(const RationalPoint& ea0_t0, const RationalPoint& ea1_t0, const RationalPoint& eb0_t0,
                   const RationalPoint& eb1_t0, const RationalPoint& ea0_t1, const RationalPoint& ea1_t1,
                   const RationalPoint& eb0_t1, const RationalPoint& eb1_t1)
{
    return run(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1, ContactSearch::any).has_value();
}

std::optional<double> edge_edge_first_contact(const RationalPoint& ea0_t0, const RationalPoint& ea1_t0,
                                              const RationalPoint& eb0_t0, const RationalPoint& eb1_t0,
                                              const RationalPoint& ea0_t1, const RationalPoint& ea1_t1,
                                              const RationalPoint& eb0_t1, const RationalPoint& eb1_t1)
{
    return run(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1, ContactSearch::earliest);
}

CcdDecision edge_edge_ccd_decision(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                                   const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    switch (filter_edge_edge(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1)) {
    case FilterVerdict::apart: return {false, true};
    case FilterVerdict::collides: return {true, true};
    case FilterVerdict::undecided: break;
    }
    const RationalQuery q = to_rational_query(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1);
    return {edge_edge_ccd(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]), false};
}

bool edge_edge_ccd(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0, const Vec3& ea0_t1,
                   const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    return edge_edge_ccd_decision(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1).collides;
}

std::optional<double> edge_edge_first_contact(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0,
                                              const Vec3& eb1_t0, const Vec3& ea0_t1, const Vec3& ea1_t1,
                                              const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    // Only "apart" helps here: "collides" carries no time.
    if (filter_edge_edge(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1) == FilterVerdict::apart)
        return std::nullopt;
    const RationalQuery q = to_rational_query(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1);
    return edge_edge_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
}

}  // namespace fixdec::oracle
