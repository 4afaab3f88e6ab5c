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

// All three coordinates finite. Classification only, so it raises no floating-point exception
// (Eigen's allFinite computes x - x, which raises FE_INVALID on infinity).
bool all_finite(const Vec3& x);

} // namespace fixdec::oracle
