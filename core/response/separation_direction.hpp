// The direction that separates particle i from particle j. For coincident (or numerically
// coincident) particles, D = 0 has no direction, so a deterministic one is taken from the rest
// configuration (grid particles never coincide at rest); no NaN or Inf can come out.
#pragma once

#include "core/types.hpp"

namespace fixdec {

// The unit vector of d = xj - xi whose length dist = |d| the caller has computed.
inline Vec3 separation_direction_of(const Vec3& d, double dist, const Vec3& rest_i, const Vec3& rest_j, double scale)
{
    if (dist > 1e-12 * scale) return d / dist;
    const Vec3 r = rest_j - rest_i;
    const double rn = r.norm();
    if (rn > 0.0) return r / rn;
    return Vec3(1.0, 0.0, 0.0);
}

// Returns the unit vector from xi toward xj and writes the distance to `dist`.
inline Vec3 separation_direction(const Vec3& xi, const Vec3& xj, const Vec3& rest_i, const Vec3& rest_j, double scale,
                                 double& dist)
{
    const Vec3 d = xj - xi;
    dist = d.norm();
    return separation_direction_of(d, dist, rest_i, rest_j, scale);
}

}  // namespace fixdec
