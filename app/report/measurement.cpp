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

} // namespace fixdec::app::report
