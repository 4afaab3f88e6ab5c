#include "oracle/continuous/point_segment.hpp"

namespace fixdec::oracle {

PointSegment::PointSegment(const PolyVec3& p, const PolyVec3& a, const PolyVec3& b) : pa_(p - a), pb_(p - b), ba_(b - a)
{
    c_ = cross(pa_, ba_);
    len2_ = dot(ba_, ba_);
    along_ = dot(pa_, ba_);
}

bool PointSegment::contains_at(RealRoot& r) const
{
    if (r.sign_of(len2_) > 0) {
        for (const auto& ck : c_)
            if (r.sign_of(ck) != 0) return false;
        return r.sign_of(along_) >= 0 && r.sign_of(len2_ - along_) >= 0;
    }
    // a = b at r: the segment is the single point a.
    for (const auto& dk : pa_)
        if (r.sign_of(dk) != 0) return false;
    return true;
}

void PointSegment::append_candidates(std::vector<Polynomial>& out) const
{
    if (!is_zero(c_)) {
        const Polynomial g = gcd(c_[0], gcd(c_[1], c_[2]));
        if (g.degree() >= 1) out.push_back(g);
        return;
    }
    out.push_back(Polynomial::identity());
    append_zero_candidates(pa_, out);
    append_zero_candidates(pb_, out);
}

void append_zero_candidates(const PolyVec3& d, std::vector<Polynomial>& out)
{
    if (is_zero(d)) {
        out.push_back(Polynomial::identity());
        return;
    }
    // Any non-zero coordinate vanishes whenever d does.
    for (const auto& dk : d) {
        if (dk.is_zero()) continue;
        if (dk.degree() >= 1) out.push_back(dk);
        return;
    }
}

}  // namespace fixdec::oracle
