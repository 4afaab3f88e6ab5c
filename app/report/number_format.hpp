// How the report prints numbers: fixed decimals for times, thousands untouched for counts,
// and a plain "n/a" instead of NaN or Inf.
#pragma once

#include <cstdint>
#include <string>

namespace fixdec::app::report {

std::string fixed(double v, int decimals = 2);

// Three significant digits for values of any size (ratios, rates, per-frame counts).
std::string sig3(double v);

inline std::string count(std::uint64_t v) { return std::to_string(v); }

std::string percent(double fraction, int decimals = 1);

} // namespace fixdec::app::report
