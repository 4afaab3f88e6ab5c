// How the report prints numbers: fixed decimals for times, thousands untouched for counts,
// and a plain "n/a" instead of NaN or Inf.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace fixdec::app::report {

std::string fixed(double v, int decimals = 2);

// Three significant digits for values of any size (ratios, rates, per-frame counts).
std::string sig3(double v);

inline std::string count(std::uint64_t v) { return std::to_string(v); }

// sig3 and count of what may not have been measured: "not measured" then, never 0.
std::string sig3(std::optional<double> v);
std::string count(std::optional<std::uint64_t> v);

std::string percent(double fraction, int decimals = 1);

}  // namespace fixdec::app::report
