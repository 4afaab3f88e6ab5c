#include "app/run_metrics.hpp"

#include "core/types.hpp"

#include <nlohmann/json.hpp>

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

MetricCounts measured_counts(const oracle::FrameVerdict& v, const MeasuredSet& measured)
{
    MetricCounts c{};
    for (const MetricInfo& m : kMetrics)
        if (measured.has(m.metric)) c[static_cast<std::size_t>(m.metric)] = count_of(v, m.metric);
    return c;
}

void metrics_to_json(nlohmann::json& obj, const MetricCounts& c)
{
    for (const MetricInfo& m : kMetrics) {
        const auto& v = c[static_cast<std::size_t>(m.metric)];
        obj[std::string(m.name)] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    }
}

nlohmann::json counts_to_json(const RunCounts& c)
{
    nlohmann::json j = nlohmann::json::object();
    metrics_to_json(j, c.metrics);
    j["bound_violations"] = c.bound_violations;
    j["pairs_candidate"] = c.pairs_candidate;
    j["pairs_brute_force"] = c.pairs_brute_force;
    j["pairs_contact"] = c.pairs_contact;
    j["non_finite"] = c.non_finite;
    return j;
}

namespace {
const nlohmann::json& key_of(const nlohmann::json& j, const std::string& key, const std::string& where)
{
    if (!j.is_object()) throw InputError(where + ": counts: expected an object, got " + std::string(j.type_name()));
    const auto it = j.find(key);
    if (it == j.end()) throw InputError(where + ": counts: no key '" + key + "'");
    return *it;
}

std::uint64_t count_from(const nlohmann::json& v, const std::string& key, const std::string& where)
{
    if (!v.is_number_unsigned())
        throw InputError(where + ": counts: '" + key + "': expected a count (an integer >= 0), got " + v.dump());
    return v.get<std::uint64_t>();
}
}  // namespace

RunCounts counts_from_json(const nlohmann::json& j, const std::string& where)
{
    RunCounts c;
    for (const MetricInfo& m : kMetrics) {
        const std::string key(m.name);
        const auto& v = key_of(j, key, where);
        if (!v.is_null()) c[m.metric] = count_from(v, key, where);
    }
    c.bound_violations = count_from(key_of(j, "bound_violations", where), "bound_violations", where);
    c.pairs_candidate = count_from(key_of(j, "pairs_candidate", where), "pairs_candidate", where);
    c.pairs_brute_force = count_from(key_of(j, "pairs_brute_force", where), "pairs_brute_force", where);
    c.pairs_contact = count_from(key_of(j, "pairs_contact", where), "pairs_contact", where);
    const auto& nf = key_of(j, "non_finite", where);
    if (!nf.is_boolean()) throw InputError(where + ": counts: 'non_finite': expected true or false, got " + nf.dump());
    c.non_finite = nf.get<bool>();
    return c;
}

}  // namespace fixdec::app
