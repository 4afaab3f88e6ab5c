// Plot axes: the mapping of data values to pixels and the tick marks, for a linear axis, a
// logarithmic one (decades) and a log(1 + v) one, which shows 0 together with values spanning
// several decades (penetrations per frame are 0 for some configurations and hundreds for others).
#pragma once

#include <string>
#include <vector>

namespace fixdec::app::report {

enum class Scale { Linear, Log, Log1p };

struct AxisTick {
    double value = 0.0;  // data value
    std::string label;
};

// The range is held in transformed units (v, log10 v or log10(1 + v)).
struct AxisMap {
    Scale scale = Scale::Linear;
    double lo = 0.0, hi = 1.0;
    std::vector<AxisTick> ticks;

    // Whether v can be drawn at its true place (a log axis cannot draw v <= 0).
    bool representable(double v) const;
    double transform(double v) const;
    // Fraction 0..1 along the axis; values outside the range or not representable are clamped to
    // the nearest end, so no pixel is ever NaN or Inf.
    double fraction(double v) const;
};

// A tick's text: "0", up to six significant digits, or a power of ten.
std::string tick_label(double v);

// A "nice" step (1, 2 or 5 times a power of ten) giving about `target` intervals over `span`.
double nice_step(double span, int target = 5);

// Fits an axis to the values (non-representable and non-finite ones are ignored). A linear axis
// always includes 0 when `include_zero`; a log axis spans whole decades; a log(1 + v) axis
// starts at 0.
AxisMap fit_axis(Scale scale, const std::vector<double>& values, bool include_zero = false);

}  // namespace fixdec::app::report
