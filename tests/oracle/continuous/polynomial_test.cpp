// Exact rational polynomial algebra: results checked against hand-expanded products.
#include "oracle/continuous/polynomial.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace fixdec::oracle {
namespace {

Polynomial root_factor(const Rational& r) { return Polynomial::linear(-r, 1); }  // t - r

TEST(Polynomial, ArithmeticAndEvaluation)
{
    const Polynomial p({1, -3, 2});  // 2t^2 - 3t + 1 = (2t - 1)(t - 1)
    EXPECT_EQ(p.degree(), 2);
    EXPECT_EQ(p(Rational(1, 2)), 0);
    EXPECT_EQ(p(3), 10);
    EXPECT_EQ(p.sign_at(Rational(3, 4)), -1);
    EXPECT_EQ(Polynomial::linear(-1, 2) * Polynomial::linear(-1, 1), p);
    EXPECT_EQ(p - p, Polynomial());
    EXPECT_TRUE((p - p).is_zero());
    EXPECT_EQ((p - p).degree(), -1);
    EXPECT_EQ(p + (-p), Polynomial());
    EXPECT_EQ(p.derivative(), Polynomial({-3, 4}));
    EXPECT_EQ(Polynomial({0, 0, 0}), Polynomial());  // trailing zeros trimmed
}

TEST(Polynomial, DivisionGcdAndSquarefreePart)
{
    const Polynomial a = root_factor(Rational(1, 3)) * root_factor(2) * root_factor(-1);
    const Polynomial b = root_factor(Rational(1, 3)) * root_factor(5);
    Polynomial q, r;
    divide(a, b, q, r);
    EXPECT_LT(r.degree(), b.degree());
    EXPECT_EQ(q * b + r, a);
    EXPECT_EQ(gcd(a, b), root_factor(Rational(1, 3)));
    EXPECT_EQ(gcd(a, Polynomial::constant(7)), Polynomial::constant(1));
    EXPECT_EQ(gcd(Polynomial(), Polynomial()), Polynomial());
    const Polynomial h = root_factor(Rational(1, 2));
    const Polynomial sq = h * h * root_factor(Rational(1, 3)) * Polynomial::constant(6);
    EXPECT_EQ(squarefree_part(sq), h * root_factor(Rational(1, 3)));
    EXPECT_THROW(divide(a, Polynomial(), q, r), std::invalid_argument);
}

TEST(Polynomial, VectorTrajectories)
{
    const RationalPoint x0{1, 2, 3}, x1{2, 2, -1};
    const PolyVec3 x = linear_trajectory(x0, x1);
    EXPECT_EQ(x[0], Polynomial::linear(1, 1));
    EXPECT_EQ(x[1], Polynomial::constant(2));
    EXPECT_EQ(x[2], Polynomial::linear(3, -4));
    // e_x(t) x e_y = e_z for the constant unit vectors, and |x(t)|^2 by hand.
    const PolyVec3 ex{Polynomial::constant(1), Polynomial(), Polynomial()};
    const PolyVec3 ey{Polynomial(), Polynomial::constant(1), Polynomial()};
    const PolyVec3 ez = cross(ex, ey);
    EXPECT_TRUE(ez[0].is_zero() && ez[1].is_zero());
    EXPECT_EQ(ez[2], Polynomial::constant(1));
    EXPECT_EQ(dot(x, x), Polynomial({14, -22, 17}));  // (1+t)^2 + 4 + (3-4t)^2
    EXPECT_TRUE(is_zero(x - x));
}

}  // namespace
}  // namespace fixdec::oracle
