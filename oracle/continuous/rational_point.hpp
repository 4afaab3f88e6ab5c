// Exact rational coordinates (GMP mpq) for the continuous collision checks. A double converts to
// a rational without any rounding, so a check on converted doubles is exact for the doubles.
#pragma once

#include "core/types.hpp"

#include <gmpxx.h>

#include <array>

namespace fixdec::oracle {

using Rational = mpq_class;
using RationalPoint = std::array<Rational, 3>;

// Exact conversion; throws InputError when a coordinate is NaN or infinite.
RationalPoint to_rational(const Vec3& x);

// The 8 points of a continuous query, converted exactly (InputError on NaN or infinity).
using RationalQuery = std::array<RationalPoint, 8>;
RationalQuery to_rational_query(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3, const Vec3& x4,
                                const Vec3& x5, const Vec3& x6, const Vec3& x7);

// All three coordinates finite. Classification only, so it raises no floating-point exception
// (Eigen's allFinite computes x - x, which raises FE_INVALID on infinity).
bool all_finite(const Vec3& x);

}  // namespace fixdec::oracle
