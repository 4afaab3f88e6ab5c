#include "app/gate.hpp"

#include "core/types.hpp"

namespace fixdec::app {

namespace {
std::string needed_oracle(oracle::Metric m)
{
    const std::string names = oracles_measuring(m);
    return names.empty() ? "an oracle that measures " + std::string(metric_info(m).name) + " (none in this build)"
                         : "the " + names + " oracle";
}
}  // namespace

GatePlan plan_gate(const GateRequest& req, const std::optional<GateSpec>& scene_gate, const MeasuredSet& measured)
{
    GatePlan plan;
    plan.on = req.gate_flag || (scene_gate && scene_gate->enabled);
    if (!plan.on) {
        plan.why_off = scene_gate ? "ungated: the scene's [gate] has enabled = false and no --gate was given"
                                  : "ungated: no --gate and no [gate] table";
        return plan;
    }
    for (std::size_t k = 0; k < kGateMetrics.size(); ++k) {
        const GateMetricInfo& g = kGateMetrics[k];
        std::optional<std::int64_t> scene_max;
        if (scene_gate) {
            switch (g.metric) {
            case oracle::Metric::penetrations: scene_max = scene_gate->max_penetrations; break;
            case oracle::Metric::missed_contacts: scene_max = scene_gate->max_missed_contacts; break;
            case oracle::Metric::crossings: scene_max = scene_gate->max_crossings; break;
            default: break;
            }
        }
        const bool is_measured = measured.has(g.metric);
        if (!req.max[k] && !scene_max && !is_measured) continue;
        if (!is_measured) {
            const std::string where = req.max[k] ? std::string(g.option) : "[gate] " + std::string(g.key);
            throw InputError("gate: " + where + " gates " + std::string(metric_info(g.metric).name) +
                             " but no enabled oracle measures them: enable " + needed_oracle(g.metric) +
                             " (--oracle or the scene's oracles)");
        }
        GatedMetric gm{g.metric, 0, "default"};
        if (req.max[k]) {
            gm.max = *req.max[k];
            gm.source = "command line";
        } else if (scene_max) {
            gm.max = *scene_max;
            gm.source = "scene [gate]";
        }
        plan.metrics.push_back(std::move(gm));
    }
    if (plan.metrics.empty()) {
        std::string needs;
        for (const GateMetricInfo& g : kGateMetrics)
            needs +=
                (needs.empty() ? "" : "; ") + std::string(metric_info(g.metric).name) + ": " + needed_oracle(g.metric);
        throw InputError(std::string(req.gate_flag ? "--gate" : "the scene's [gate]") +
                         ": no enabled oracle measures a gated metric, so the gate could not fail (" + needs + ")");
    }
    return plan;
}

std::vector<std::string> gate_failures(const GatePlan& plan, const oracle::FrameVerdict& totals)
{
    std::vector<std::string> out;
    if (!plan.on) return out;
    for (const GatedMetric& g : plan.metrics) {
        const std::uint64_t n = count_of(totals, g.metric);
        if (n > static_cast<std::uint64_t>(g.max))
            out.push_back(std::to_string(n) + " " + std::string(metric_info(g.metric).words) + " (max " +
                          std::to_string(g.max) + ", " + g.source + ")");
    }
    return out;
}

std::string describe_gate(const GatePlan& plan)
{
    if (!plan.on) return plan.why_off;
    std::string s = "gated:";
    for (std::size_t k = 0; k < plan.metrics.size(); ++k)
        s += std::string(k ? "," : "") + " " + std::string(metric_info(plan.metrics[k].metric).words) +
             " <= " + std::to_string(plan.metrics[k].max) + " (" + plan.metrics[k].source + ")";
    return s;
}

}  // namespace fixdec::app
