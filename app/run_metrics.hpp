// The counts a run reports, and which of them it measured. A metric is measured when an enabled
// oracle's measures() names it (oracle/oracle.hpp); an unmeasured count is null in summary.json,
// an empty cell in frames.csv and "not measured" on the console, never 0.
#pragma once

#include "oracle/oracle.hpp"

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
    std::string_view name;    // key in summary.json, column in frames.csv
    std::string_view words;   // on the console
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

} // namespace fixdec::app
