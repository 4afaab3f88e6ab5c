// Exact real roots of rational polynomials in [0, 1]: isolation by a Sturm sequence, and the
// exact sign of any other rational polynomial at such a (possibly irrational) root. This is what
// lets the continuous checks decide "inside / outside at the moment of coplanarity" without
// rounding: a zero is detected through a gcd, a non-zero sign by refining the isolating
// interval until an exact rational interval evaluation excludes 0.
#pragma once

#include "oracle/continuous/polynomial.hpp"

#include <vector>

namespace fixdec::oracle {

// One real root of a squarefree polynomial g: either known exactly (a rational), or the only root
// of g in the open interval (lower, upper), with g(lower) and g(upper) non-zero and of opposite
// sign. Refinement halves the interval and keeps that invariant.
class RealRoot {
public:
    static RealRoot exact(const Rational& value);
    // Precondition (not checked): g squarefree, exactly one root in (lower, upper), g non-zero at
    // both ends.
    RealRoot(Polynomial g, Rational lower, Rational upper);

    bool is_rational() const { return exact_; }
    const Rational& lower() const { return lo_; }
    const Rational& upper() const { return hi_; }  // lower == upper == value once exact
    void refine();                                 // halves the isolating interval
    // The exact sign (-1, 0, +1) of h at this root; refines the interval as far as needed.
    int sign_of(const Polynomial& h);
    // A double within 2^-52 of the root (and in [lower, upper]).
    double approximate();

private:
    RealRoot() = default;
    Polynomial g_;
    Rational lo_, hi_;
    int sign_lo_ = 0;  // sign of g at lower
    bool exact_ = false;
};

// All distinct real roots of p in the closed interval [0, 1], sorted ascending, each isolated
// from the others. Precondition: p is not the zero polynomial (std::invalid_argument otherwise).
std::vector<RealRoot> roots_in_unit_interval(const Polynomial& p);

}  // namespace fixdec::oracle
