#include "oracle/continuous/rational_point.hpp"

#include <cmath>
#include <sstream>

namespace fixdec::oracle {

bool all_finite(const Vec3& x) { return std::isfinite(x.x()) && std::isfinite(x.y()) && std::isfinite(x.z()); }

RationalPoint to_rational(const Vec3& x)
{
    if (!all_finite(x)) {
        std::ostringstream msg;
        msg.precision(17);
        msg << "non-finite coordinate (" << x.x() << ", " << x.y() << ", " << x.z()
            << ") in a continuous collision query";
        throw InputError(msg.str());
    }
    // mpq_set_d is exact for every finite double.
    return {Rational(x.x()), Rational(x.y()), Rational(x.z())};
}

RationalQuery to_rational_query(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3, const Vec3& x4,
                                const Vec3& x5, const Vec3& x6, const Vec3& x7)
{
    return {to_rational(x0), to_rational(x1), to_rational(x2), to_rational(x3),
            to_rational(x4), to_rational(x5), to_rational(x6), to_rational(x7)};
}

}  // namespace fixdec::oracle
