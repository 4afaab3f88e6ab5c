// The CI gate of `fixdec run`: which metrics it checks, against which maxima, and whether the run
// passed. Resolved before simulating, so a gate that could pass on a count nobody measured is a
// usage error (InputError, exit 2) instead of a green run.
//
// Rule: the gate is on with --gate or a [gate] table (unless `enabled = false`). When on, a metric
// is gated when its maximum is given (command line, else [gate]) or its oracle is enabled (maximum
// 0). A gated metric whose oracle is not enabled, or a gate with no gated metric, is an InputError
// naming the oracle needed.
#pragma once

#include "app/run_metrics.hpp"
#include "core/scene/scene.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::app {

struct GateMetricInfo {
    oracle::Metric metric;
    std::string_view option;  // command line
    std::string_view key;     // [gate] key
};

inline constexpr std::array<GateMetricInfo, 3> kGateMetrics{{
    {oracle::Metric::penetrations, "--max-penetrations", "max_penetrations"},
    {oracle::Metric::missed_contacts, "--max-missed-contacts", "max_missed_contacts"},
    {oracle::Metric::crossings, "--max-crossings", "max_crossings"},
}};

// What the command line asked for; maxima in kGateMetrics order (nullopt: not given).
struct GateRequest {
    bool gate_flag = false;
    std::array<std::optional<std::int64_t>, kGateMetrics.size()> max{};
};

struct GatedMetric {
    oracle::Metric metric;
    std::int64_t max = 0;
    std::string source;  // "command line", "scene [gate]" or "default"
};

struct GatePlan {
    bool on = false;
    std::string why_off;               // when off: why ("no --gate and no [gate] table", ...)
    std::vector<GatedMetric> metrics;  // when on: at least one
};

// Throws InputError when the gate is on and a gated metric is not measured, or nothing is gated.
GatePlan plan_gate(const GateRequest& request, const std::optional<GateSpec>& scene_gate, const MeasuredSet& measured);

// One line per gated metric over its maximum ("12 penetrations (max 0, scene [gate])").
std::vector<std::string> gate_failures(const GatePlan& plan, const oracle::FrameVerdict& totals);

// "gated: penetrations <= 0 (default), ..." or "ungated: no --gate and no [gate] table".
std::string describe_gate(const GatePlan& plan);

}  // namespace fixdec::app
