#include "app/report/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace fixdec::app::report {

Spread spread_of(const std::vector<double>& samples)
{
    std::vector<double> v;
    v.reserve(samples.size());
    for (double s : samples)
        if (std::isfinite(s)) v.push_back(s);
    Spread r;
    if (v.empty()) return r;
    std::sort(v.begin(), v.end());
    r.count = static_cast<int>(v.size());
    r.min = v.front();
    r.max = v.back();
    const std::size_t n = v.size();
    r.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    double sum = 0.0;
    for (double s : v) sum += s;
    r.mean = sum / static_cast<double>(n);
    return r;
}

double mean_of(const std::vector<double>& samples) { return spread_of(samples).mean; }

std::optional<double> least_squares_slope(const std::vector<double>& x, const std::vector<double>& y)
{
    const std::size_t n = std::min(x.size(), y.size());
    double sx = 0.0, sy = 0.0;
    int m = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(x[i]) && std::isfinite(y[i])) {
            sx += x[i];
            sy += y[i];
            ++m;
        }
    if (m < 2) return std::nullopt;
    const double mx = sx / m, my = sy / m;
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(x[i]) && std::isfinite(y[i])) {
            sxx += (x[i] - mx) * (x[i] - mx);
            sxy += (x[i] - mx) * (y[i] - my);
        }
    if (!(sxx > 0.0)) return std::nullopt;
    const double slope = sxy / sxx;
    if (!std::isfinite(slope)) return std::nullopt;
    return slope;
}

std::optional<double> power_law_exponent(const std::vector<double>& x, const std::vector<double>& y)
{
    std::vector<double> lx, ly;
    const std::size_t n = std::min(x.size(), y.size());
    for (std::size_t i = 0; i < n; ++i)
        if (x[i] > 0.0 && y[i] > 0.0 && std::isfinite(x[i]) && std::isfinite(y[i])) {
            lx.push_back(std::log(x[i]));
            ly.push_back(std::log(y[i]));
        }
    return least_squares_slope(lx, ly);
}

}  // namespace fixdec::app::report
