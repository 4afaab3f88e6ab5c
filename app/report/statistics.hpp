// Statistics of repeated measurements (min / median / max / mean) and the least-squares slope
// used for scaling exponents.
#pragma once

#include <optional>
#include <vector>

namespace fixdec::app::report {

struct Spread {
    double min = 0.0;
    double median = 0.0;
    double max = 0.0;
    double mean = 0.0;
    int count = 0;
};

// Non-finite samples are dropped, so no NaN or Inf leaves; an empty (or all non-finite) sample
// gives a zero Spread with count 0.
Spread spread_of(const std::vector<double>& samples);

double mean_of(const std::vector<double>& samples);

// Ordinary least-squares slope of y on x. Empty when fewer than two finite points or when every
// x is the same (the slope is undefined, not infinite).
std::optional<double> least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

// The exponent b of y = a x^b fitted by least squares on log y against log x, over the points
// with x > 0 and y > 0 (a log-log plot cannot show the others).
std::optional<double> power_law_exponent(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace fixdec::app::report
