// The counts a run reports, and which of them it measured. A metric is measured when an enabled
// oracle's measures() names it (oracle/oracle.hpp); an unmeasured count is null in summary.json,
// an empty cell in frames.csv and "not measured" on the console, never 0.
#pragma once

#include "oracle/oracle.hpp"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::app {

struct MetricInfo {
    oracle::Metric metric;
    std::string_view name;   // key in summary.json, column in frames.csv
    std::string_view words;  // on the console
};

// One entry per oracle::Metric, in enum order.
inline constexpr std::array<MetricInfo, 8> kMetrics{{
    {oracle::Metric::penetrations, "penetrations", "penetrations"},
    {oracle::Metric::contacts, "contacts_truth", "ground-truth contacts"},
    {oracle::Metric::missed_contacts, "missed_contacts", "missed contacts"},
    {oracle::Metric::extra_contacts, "extra_contacts", "extra contacts"},
    {oracle::Metric::duplicate_contacts, "duplicate_contacts", "duplicate contacts"},
    {oracle::Metric::proximity_pairs, "proximity_pairs", "proximity pairs"},
    {oracle::Metric::crossings, "crossings", "crossings"},
    {oracle::Metric::oracle_disagreements, "oracle_disagreements", "oracle disagreements"},
}};

constexpr bool metrics_in_enum_order()
{
    for (std::size_t k = 0; k < kMetrics.size(); ++k)
        if (static_cast<std::size_t>(kMetrics[k].metric) != k) return false;
    return true;
}
static_assert(metrics_in_enum_order(), "kMetrics must list oracle::Metric in enum order");

constexpr const MetricInfo& metric_info(oracle::Metric m) { return kMetrics[static_cast<std::size_t>(m)]; }

// Which metrics the enabled oracles measure.
class MeasuredSet {
public:
    MeasuredSet() = default;
    explicit MeasuredSet(const std::vector<std::unique_ptr<oracle::Oracle>>& oracles);
    // Builds the named oracles (oracle::make_oracle; InputError for an unknown name) to ask them.
    static MeasuredSet of_names(const std::vector<std::string>& oracle_names);

    bool has(oracle::Metric m) const { return m_has[static_cast<std::size_t>(m)]; }
    void add(oracle::Metric m) { m_has[static_cast<std::size_t>(m)] = true; }
    bool any() const;

private:
    std::array<bool, kMetrics.size()> m_has{};
};

// The registered oracles (oracle::oracle_names) whose measures() names `m`, comma-separated;
// empty when this build has none.
std::string oracles_measuring(oracle::Metric m);

// The count of metric `m` in a verdict.
std::uint64_t count_of(const oracle::FrameVerdict& v, oracle::Metric m);
void add_counts(oracle::FrameVerdict& total, const oracle::FrameVerdict& frame);

// One count per metric, in kMetrics order; nullopt: not measured.
using MetricCounts = std::array<std::optional<std::uint64_t>, kMetrics.size()>;

// The counts of a verdict, the metrics `measured` lacks left unmeasured.
MetricCounts measured_counts(const oracle::FrameVerdict& v, const MeasuredSet& measured);

// Every count a run reports: the oracles' metrics (which may be unmeasured) and the engine's own
// counts, which every run measures.
struct RunCounts {
    MetricCounts metrics{};
    std::uint64_t bound_violations = 0;  // FixDeC's distance bound
    std::uint64_t pairs_candidate = 0;
    std::uint64_t pairs_brute_force = 0;
    std::uint64_t pairs_contact = 0;
    bool non_finite = false;  // a NaN or Inf appeared in the state

    std::optional<std::uint64_t> operator[](oracle::Metric m) const { return metrics[static_cast<std::size_t>(m)]; }
    std::optional<std::uint64_t>& operator[](oracle::Metric m) { return metrics[static_cast<std::size_t>(m)]; }
    friend bool operator==(const RunCounts&, const RunCounts&) = default;
};

// Writes each metric into `obj` under its kMetrics name, null when not measured.
void metrics_to_json(nlohmann::json& obj, const MetricCounts& c);
// The counts as one JSON object: every metric (null: not measured) and the engine's counts.
nlohmann::json counts_to_json(const RunCounts& c);
// Reads counts_to_json's object back (null: not measured). InputError naming `where` and the key
// when a key is missing or is not a count.
RunCounts counts_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace fixdec::app
