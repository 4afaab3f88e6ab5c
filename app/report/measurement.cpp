#include "app/report/measurement.hpp"

namespace fixdec::app::report {

std::vector<std::string> Measurement::oracle_names() const
{
    std::vector<std::string> n;
    if (!repeats.empty())
        for (const auto& [name, ms] : repeats.front().oracle_ms) n.push_back(name);
    return n;
}

Spread Measurement::oracle(const std::string& name) const
{
    return spread([&](const RepeatTiming& r) {
        for (const auto& [n, ms] : r.oracle_ms)
            if (n == name) return ms;
        return 0.0;
    });
}

std::optional<double> Measurement::per_frame(std::optional<std::uint64_t> count) const
{
    if (!count) return std::nullopt;
    return frames_run > 0 ? static_cast<double>(*count) / frames_run : 0.0;
}

std::optional<double> Measurement::errors_per_frame() const
{
    const auto pen = counts[oracle::Metric::penetrations], missed = counts[oracle::Metric::missed_contacts];
    if (!pen || !missed) return std::nullopt;
    return per_frame(*pen + *missed);
}

double Measurement::counter(const std::string& name) const
{
    for (const auto& [n, v] : counters)
        if (n == name) return v;
    return 0.0;
}

Spread Measurement::stage(const std::string& name) const
{
    return spread([&](const RepeatTiming& r) {
        for (const auto& [n, ms] : r.stage_ms)
            if (n == name) return ms;
        return 0.0;
    });
}

}  // namespace fixdec::app::report
