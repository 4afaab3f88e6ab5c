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

const Measurement& judged_run(const std::vector<Measurement>& all, const Measurement& m)
{
    if (m.counts[oracle::Metric::penetrations]) return m;
    for (const auto& o : all) {
        const auto &a = o.config, &c = m.config;
        if (o.counts[oracle::Metric::penetrations] && a.case_name == c.case_name && a.grid == c.grid &&
            a.response == c.response && a.substeps == c.substeps && a.frames == c.frames && !m.trajectory.empty() &&
            o.trajectory == m.trajectory)
            return o;
    }
    return m;
}

bool any_contact(const std::vector<const Measurement*>& ms)
{
    for (const auto* m : ms) {
        const auto truth = m->counts[oracle::Metric::contacts];
        if (m->counts.pairs_contact > 0 || (truth && *truth > 0)) return true;
    }
    return false;
}

std::vector<std::string> backends_in(const std::vector<const Measurement*>& ms)
{
    std::vector<std::string> out;
    for (const auto* m : ms)
        if (std::find(out.begin(), out.end(), m->config.backend) == out.end()) out.push_back(m->config.backend);
    return out;
}

}  // namespace fixdec::app::report
