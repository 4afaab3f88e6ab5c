// The lower-dimensional building block of both continuous checks: a moving point p(t) on a moving
// closed segment [a(t), b(t)]. Zero-length segments (a = b) are handled as "p = a".
#pragma once

#include "oracle/continuous/polynomial.hpp"
#include "oracle/continuous/real_root.hpp"

#include <vector>

namespace fixdec::oracle {

class PointSegment {
public:
    PointSegment(const PolyVec3& p, const PolyVec3& a, const PolyVec3& b);

    // Exact: p(r) lies on the closed segment [a(r), b(r)] (refines r as needed).
    bool contains_at(RealRoot& r) const;

    // Appends non-zero polynomials whose roots in [0, 1] include the EARLIEST t at which p lies on
    // [a, b], when there is one. Why this suffices: if p, a, b are not collinear for all t, every
    // contact is a root of gcd((p-a) x (b-a)); if they are always collinear, the earliest contact
    // is t = 0 or a time when p meets an end point (p slides within the line, so it can only
    // enter the segment through an end).
    void append_candidates(std::vector<Polynomial>& out) const;

private:
    PolyVec3 pa_;       // p - a
    PolyVec3 pb_;       // p - b
    PolyVec3 ba_;       // b - a
    PolyVec3 c_;        // (p - a) x (b - a): zero iff p is on the line (or a = b)
    Polynomial len2_;   // |b - a|^2
    Polynomial along_;  // (p - a) . (b - a)
};

// Appends candidate polynomials for the earliest t at which the linear vector d(t) is zero
// (nothing when it never is).
void append_zero_candidates(const PolyVec3& d, std::vector<Polynomial>& out);

}  // namespace fixdec::oracle
