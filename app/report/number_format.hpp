// How the report prints numbers: fixed decimals for times, thousands untouched for counts,
// and a plain "n/a" instead of NaN or Inf.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace fixdec::app::report {

inline std::string fixed(double v, int decimals = 2)
{
    if (!std::isfinite(v)) return "n/a";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

// Three significant digits for values of any size (ratios, rates, per-frame counts).
inline std::string sig3(double v)
{
    if (!std::isfinite(v)) return "n/a";
    if (v == 0.0) return "0";
    char b[64];
    const double a = std::fabs(v);
    if (a >= 1e-3 && a < 1e6)
        std::snprintf(b, sizeof b, "%.*f", a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : a >= 0.1 ? 3 : a >= 0.01 ? 4 : 5, v);
    else
        std::snprintf(b, sizeof b, "%.2e", v);
    return b;
}

inline std::string count(std::uint64_t v) { return std::to_string(v); }

inline std::string percent(double fraction, int decimals = 1)
{
    if (!std::isfinite(fraction)) return "n/a";
    return fixed(100.0 * fraction, decimals) + "%";
}

} // namespace fixdec::app::report
