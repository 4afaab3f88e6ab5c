// Univariate polynomials in the time t with exact rational (GMP mpq) coefficients: the algebra
// behind the exact continuous collision checks. Every operation is exact; no floating point.
#pragma once

#include "oracle/continuous/rational_point.hpp"

#include <array>
#include <vector>

namespace fixdec::oracle {

class Polynomial {
public:
    Polynomial() = default;  // the zero polynomial
    // Coefficients from the constant term upwards; trailing zeros are dropped.
    explicit Polynomial(std::vector<Rational> coefficients);
    static Polynomial constant(const Rational& c);
    static Polynomial linear(const Rational& c0, const Rational& c1);  // c0 + c1 t
    static Polynomial identity();                                      // t

    bool is_zero() const { return c_.empty(); }
    int degree() const { return static_cast<int>(c_.size()) - 1; }  // -1 for the zero polynomial
    const std::vector<Rational>& coefficients() const { return c_; }
    const Rational& leading() const { return c_.back(); }  // precondition: not zero

    Rational operator()(const Rational& x) const;  // exact Horner evaluation
    int sign_at(const Rational& x) const;          // -1, 0 or +1
    Polynomial derivative() const;

    friend Polynomial operator+(const Polynomial& a, const Polynomial& b);
    friend Polynomial operator-(const Polynomial& a, const Polynomial& b);
    friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
    friend Polynomial operator-(const Polynomial& a);
    friend bool operator==(const Polynomial& a, const Polynomial& b) { return a.c_ == b.c_; }

private:
    void trim();
    std::vector<Rational> c_;
};

// Euclidean division a = q b + r with deg r < deg b. Precondition: b is not zero
// (std::invalid_argument otherwise).
void divide(const Polynomial& a, const Polynomial& b, Polynomial& quotient, Polynomial& remainder);
// Monic greatest common divisor; gcd(0, 0) = 0.
Polynomial gcd(const Polynomial& a, const Polynomial& b);
// a / gcd(a, a'), made monic: the same real roots, each simple. The zero polynomial stays zero.
Polynomial squarefree_part(const Polynomial& a);

// A point or vector whose coordinates are polynomials in t (for linear motion: degree <= 1).
using PolyVec3 = std::array<Polynomial, 3>;

// The straight trajectory (1 - t) x0 + t x1.
PolyVec3 linear_trajectory(const RationalPoint& x0, const RationalPoint& x1);
PolyVec3 operator-(const PolyVec3& a, const PolyVec3& b);
PolyVec3 cross(const PolyVec3& a, const PolyVec3& b);
Polynomial dot(const PolyVec3& a, const PolyVec3& b);
bool is_zero(const PolyVec3& a);

}  // namespace fixdec::oracle
