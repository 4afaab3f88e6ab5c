#include "app/run_metrics.hpp"

namespace fixdec::app {

MeasuredSet::MeasuredSet(const std::vector<std::unique_ptr<oracle::Oracle>>& oracles)
{
    for (const auto& o : oracles)
        for (oracle::Metric m : o->measures()) add(m);
}

MeasuredSet MeasuredSet::of_names(const std::vector<std::string>& oracle_names)
{
    std::vector<std::unique_ptr<oracle::Oracle>> oracles;
    for (const auto& name : oracle_names) oracles.push_back(oracle::make_oracle(name));
    return MeasuredSet(oracles);
}

bool MeasuredSet::any() const
{
    for (bool b : m_has)
        if (b) return true;
    return false;
}

std::string oracles_measuring(oracle::Metric m)
{
    std::string out;
    for (const std::string& name : oracle::oracle_names()) {
        const auto o = oracle::make_oracle(name);
        for (oracle::Metric k : o->measures())
            if (k == m) {
                out += (out.empty() ? "" : ", ") + name;
                break;
            }
    }
    return out;
}

std::uint64_t count_of(const oracle::FrameVerdict& v, oracle::Metric m)
{
    switch (m) {
    case oracle::Metric::penetrations: return v.penetrations;
    case oracle::Metric::contacts: return v.contacts;
    case oracle::Metric::missed_contacts: return v.missed_contacts;
    case oracle::Metric::extra_contacts: return v.extra_contacts;
    case oracle::Metric::duplicate_contacts: return v.duplicate_contacts;
    case oracle::Metric::proximity_pairs: return v.proximity_pairs;
    case oracle::Metric::crossings: return v.crossings;
    case oracle::Metric::oracle_disagreements: return v.oracle_disagreements;
    }
    return 0;
}

void add_counts(oracle::FrameVerdict& t, const oracle::FrameVerdict& f)
{
    t.penetrations += f.penetrations;
    t.contacts += f.contacts;
    t.missed_contacts += f.missed_contacts;
    t.extra_contacts += f.extra_contacts;
    t.duplicate_contacts += f.duplicate_contacts;
    t.detections_judged += f.detections_judged;
    t.proximity_pairs += f.proximity_pairs;
    t.crossings += f.crossings;
    t.oracle_disagreements += f.oracle_disagreements;
}

} // namespace fixdec::app
