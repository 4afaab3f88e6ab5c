#include "app/report/measurement_lookup.hpp"

#include <algorithm>

namespace fixdec::app::report {

bool matches(const Measurement& m, const MeasurementQuery& q)
{
    const auto& c = m.config;
    return (q.group.empty() || c.group == q.group) && (q.case_name.empty() || c.case_name == q.case_name) &&
           (q.backend.empty() || c.backend == q.backend) && (q.response.empty() || c.response == q.response);
}

std::vector<const Measurement*> select(const std::vector<Measurement>& all, const MeasurementQuery& q)
{
    std::vector<const Measurement*> out;
    for (const auto& m : all)
        if (matches(m, q)) out.push_back(&m);
    return out;
}

const Measurement* find_one(const std::vector<Measurement>& all, const MeasurementQuery& q)
{
    for (const auto& m : all)
        if (matches(m, q)) return &m;
    return nullptr;
}

std::vector<std::string> backends_in(const std::vector<const Measurement*>& ms)
{
    std::vector<std::string> out;
    for (const auto* m : ms)
        if (std::find(out.begin(), out.end(), m->config.backend) == out.end()) out.push_back(m->config.backend);
    return out;
}

}  // namespace fixdec::app::report
