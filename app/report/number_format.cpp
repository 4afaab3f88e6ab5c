#include "app/report/number_format.hpp"

#include <cmath>
#include <cstdio>

namespace fixdec::app::report {

std::string fixed(double v, int decimals)
{
    if (!std::isfinite(v)) return "n/a";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

std::string sig3(double v)
{
    if (!std::isfinite(v)) return "n/a";
    if (v == 0.0) return "0";
    char b[64];
    const double a = std::fabs(v);
    if (a >= 1e-3 && a < 1e6)
        std::snprintf(b, sizeof b, "%.*f",
                      a >= 100    ? 0
                      : a >= 10   ? 1
                      : a >= 1    ? 2
                      : a >= 0.1  ? 3
                      : a >= 0.01 ? 4
                                  : 5,
                      v);
    else
        std::snprintf(b, sizeof b, "%.2e", v);
    return b;
}

std::string sig3(std::optional<double> v) { return v ? sig3(*v) : std::string("not measured"); }

std::string count(std::optional<std::uint64_t> v) { return v ? count(*v) : std::string("not measured"); }

std::string percent(double fraction, int decimals)
{
    if (!std::isfinite(fraction)) return "n/a";
    return fixed(100.0 * fraction, decimals) + "%";
}

}  // namespace fixdec::app::report
