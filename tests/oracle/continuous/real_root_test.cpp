// Exact root isolation in [0, 1] and the sign of a polynomial at an algebraic root.
#include "oracle/continuous/real_root.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace fixdec::oracle {
namespace {

Polynomial root_factor(const Rational& r) { return Polynomial::linear(-r, 1); }  // t - r

TEST(RealRoot, IsolatesRationalAndIrrationalRootsInOrder)
{
    // (t - 1/2)(t^2 - 2/9): roots 1/2 and sqrt(2)/3 = 0.4714 in [0, 1]; -sqrt(2)/3 is outside.
    const Polynomial q = Polynomial({Rational(-2, 9), 0, 1});
    auto roots = roots_in_unit_interval(root_factor(Rational(1, 2)) * q);
    ASSERT_EQ(roots.size(), 2u);
    EXPECT_NEAR(roots[0].approximate(), std::sqrt(2.0) / 3.0, 1e-15);
    EXPECT_FALSE(roots[0].is_rational());
    EXPECT_TRUE(roots[1].is_rational());
    EXPECT_EQ(roots[1].lower(), Rational(1, 2));
    // Signs at sqrt(2)/3: q vanishes there (found through the gcd, not by refinement).
    EXPECT_EQ(roots[0].sign_of(q), 0);
    EXPECT_EQ(roots[0].sign_of(q * Polynomial::linear(3, 1)), 0);
    EXPECT_EQ(roots[0].sign_of(root_factor(Rational(47, 100))), 1);
    EXPECT_EQ(roots[0].sign_of(root_factor(Rational(472, 1000))), -1);
    EXPECT_EQ(roots[0].sign_of(Polynomial()), 0);
    EXPECT_EQ(roots[0].sign_of(Polynomial::constant(-3)), -1);
    EXPECT_EQ(roots[1].sign_of(q), 1);  // 1/4 - 2/9 > 0
}

TEST(RealRoot, EndPointsMultipleRootsAndClusters)
{
    auto ends = roots_in_unit_interval(Polynomial::identity() * root_factor(1));
    ASSERT_EQ(ends.size(), 2u);
    EXPECT_EQ(ends[0].lower(), 0);
    EXPECT_EQ(ends[1].lower(), 1);
    const Polynomial d = root_factor(Rational(1, 3));
    auto triple = roots_in_unit_interval(d * d * d);
    ASSERT_EQ(triple.size(), 1u);
    EXPECT_NEAR(triple[0].approximate(), 1.0 / 3.0, 1e-16);
    // Two roots 2^-60 apart stay separate.
    const Rational eps(1, mpz_class(1) << 60);
    auto pair = roots_in_unit_interval(root_factor(Rational(1, 3)) * root_factor(Rational(1, 3) + eps));
    ASSERT_EQ(pair.size(), 2u);
    EXPECT_LE(pair[0].upper(), pair[1].lower());
    const Polynomial between = root_factor(Rational(1, 3) + eps / 2);
    EXPECT_EQ(pair[0].sign_of(between), -1);
    EXPECT_EQ(pair[1].sign_of(between), 1);
    EXPECT_TRUE(roots_in_unit_interval(Polynomial({1, 0, 1})).empty());  // t^2 + 1
    EXPECT_TRUE(roots_in_unit_interval(root_factor(2)).empty());         // outside [0, 1]
    EXPECT_TRUE(roots_in_unit_interval(Polynomial::constant(5)).empty());
    EXPECT_THROW(roots_in_unit_interval(Polynomial()), std::invalid_argument);
}

TEST(RealRoot, SignsOfNearlyVanishingPolynomials)
{
    // At r = sqrt(2)/3, h = t^2 - 2/9 + 2^-100 is positive but tiny: the refinement has to go
    // deep, and must not give up or report 0.
    auto roots = roots_in_unit_interval(Polynomial({Rational(-2, 9), 0, 1}));
    ASSERT_EQ(roots.size(), 1u);
    const Rational eps(1, mpz_class(1) << 100);
    EXPECT_EQ(roots[0].sign_of(Polynomial({Rational(-2, 9) + eps, 0, 1})), 1);
    EXPECT_EQ(roots[0].sign_of(Polynomial({Rational(-2, 9) - eps, 0, 1})), -1);
    EXPECT_LE(roots[0].upper() - roots[0].lower(), Rational(1, 1u << 20));
}

}  // namespace
}  // namespace fixdec::oracle
