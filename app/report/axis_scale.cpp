#include "app/report/axis_scale.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fixdec::app::report {

bool AxisMap::representable(double v) const
{
    if (!std::isfinite(v)) return false;
    if (scale == Scale::Log) return v > 0.0;
    if (scale == Scale::Log1p) return v >= 0.0;
    return true;
}

double AxisMap::transform(double v) const
{
    switch (scale) {
    case Scale::Log: return std::log10(v);
    case Scale::Log1p: return std::log10(1.0 + v);
    default: return v;
    }
}

double AxisMap::fraction(double v) const
{
    if (!representable(v)) return 0.0;
    const double t = (transform(v) - lo) / (hi - lo);
    if (!std::isfinite(t)) return 0.0;
    return std::clamp(t, 0.0, 1.0);
}

std::string tick_label(double v)
{
    if (v == 0.0) return "0";
    char b[48];
    const double a = std::fabs(v);
    if (a >= 1e-3 && a < 1e5)
        std::snprintf(b, sizeof b, "%.6g", v);
    else
        std::snprintf(b, sizeof b, "%.0e", v);
    return b;
}

double nice_step(double span, int target)
{
    if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
    const double raw = span / target;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

AxisMap fit_axis(Scale scale, const std::vector<double>& values, bool include_zero)
{
    AxisMap a;
    a.scale = scale;
    bool any = false;
    double vmin = 0.0, vmax = 0.0;
    for (double v : values)
        if (a.representable(v)) {
            const double t = a.transform(v);
            vmin = any ? std::min(vmin, t) : t;
            vmax = any ? std::max(vmax, t) : t;
            any = true;
        }
    if (scale == Scale::Linear) {
        if (!any) vmin = 0.0, vmax = 1.0;
        if (include_zero) vmin = std::min(vmin, 0.0), vmax = std::max(vmax, 0.0);
        if (vmax - vmin <= 0.0) {
            const double pad = vmin == 0.0 ? 1.0 : 0.1 * std::fabs(vmin);
            vmin -= pad;
            vmax += pad;
        }
        const double step = nice_step(vmax - vmin);
        const double first = std::floor(vmin / step), last = std::ceil(vmax / step);
        a.lo = first * step;
        a.hi = last * step;
        for (double i = first; i <= last + 0.5; i += 1.0) a.ticks.push_back({i * step, tick_label(i * step)});
        return a;
    }
    if (scale == Scale::Log) {
        if (!any) vmin = 0.0, vmax = 1.0;
        double d0 = std::floor(vmin), d1 = std::ceil(vmax);
        if (d1 <= d0) d1 = d0 + 1.0;
        a.lo = d0;
        a.hi = d1;
        const bool dense = d1 - d0 <= 2.0;
        for (double d = d0; d <= d1 + 0.5; d += 1.0) {
            const double p = std::pow(10.0, d);
            a.ticks.push_back({p, tick_label(p)});
            if (dense && d < d1)
                for (double m : {2.0, 5.0}) a.ticks.push_back({m * p, tick_label(m * p)});
        }
        return a;
    }
    // Log1p: 0, then 1, 10, 100, ... up to the first power of ten at or above the largest value.
    const double top = any ? std::pow(10.0, vmax) - 1.0 : 0.0;
    double p = 1.0;
    a.ticks.push_back({0.0, "0"});
    while (true) {
        a.ticks.push_back({p, tick_label(p)});
        if (p >= top || p >= 1e15) break;
        p *= 10.0;
    }
    a.lo = 0.0;
    a.hi = std::log10(1.0 + p);
    return a;
}

}  // namespace fixdec::app::report
