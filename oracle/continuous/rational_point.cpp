#include "oracle/continuous/rational_point.hpp"

#include <cmath>
#include <sstream>

namespace fixdec::oracle {

bool all_finite(const Vec3& x)
{
    return std::isfinite(x.x()) && std::isfinite(x.y()) && std::isfinite(x.z());
}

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

} // namespace fixdec::oracle
