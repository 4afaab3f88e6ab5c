#include "app/baseline.hpp"

#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace fixdec::app {

namespace {
std::string fmt(const char* f, double a, double b, double c)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return buf;
}

// A metric of the baseline, and what the run has in its place.
struct Pair {
    double run = 0.0, base = 0.0;
};

const nlohmann::json* find(const nlohmann::json& j, const char* group, const char* key)
{
    const nlohmann::json* g = &j;
    if (group) {
        if (!j.contains(group) || !j[group].is_object()) return nullptr;
        g = &j[group];
    }
    if (!g->contains(key)) return nullptr;
    return &(*g)[key];
}

// nullopt: nothing to compare (the baseline did not measure it). Otherwise the run's value, or a
// regression line pushed to `out` when the run lacks it (missing or null).
std::optional<Pair> compare_pair(const nlohmann::json& cur, const nlohmann::json& base, const char* group,
                                 const char* key, std::vector<std::string>& out)
{
    const nlohmann::json* b = find(base, group, key);
    if (!b || !b->is_number()) return std::nullopt;
    const std::string name = group ? std::string(group) + "." + key : std::string(key);
    const nlohmann::json* a = find(cur, group, key);
    if (!a) {
        out.push_back(name + ": in the baseline (" + b->dump() + ") but missing from this run");
        return std::nullopt;
    }
    if (a->is_null()) {
        out.push_back(name + ": in the baseline (" + b->dump() + ") but not measured in this run (null)");
        return std::nullopt;
    }
    if (!a->is_number()) {
        out.push_back(name + ": in the baseline (" + b->dump() + ") but not a number in this run");
        return std::nullopt;
    }
    return Pair{a->get<double>(), b->get<double>()};
}
}  // namespace

std::vector<std::string> compare_with_baseline(const nlohmann::json& cur, const nlohmann::json& base,
                                               const BaselineTolerance& tol)
{
    std::vector<std::string> out;
    if (!base.is_object() || !base.contains("frames"))
        throw InputError("baseline: not a fixdec summary.json (no 'frames')");
    if (const auto p = compare_pair(cur, base, nullptr, "pair_reduction", out);
        p && p->run < p->base - tol.pair_reduction)
        out.push_back(fmt("pair_reduction %.6f < baseline %.6f - %.4f", p->run, p->base, tol.pair_reduction));
    if (const auto p = compare_pair(cur, base, "self_collision", "pairs_contact", out);
        p && std::abs(p->run - p->base) > std::max(1.0, tol.counts * p->base))
        out.push_back(fmt("pairs_contact %.0f differs from baseline %.0f by more than %.0f%% (and 1)", p->run, p->base,
                          100 * tol.counts));
    for (const char* key : {"penetrations", "missed_contacts", "crossings"})
        if (const auto p = compare_pair(cur, base, nullptr, key, out); p && p->run > p->base + tol.counts * p->base)
            out.push_back(std::string(key) + fmt(" %.0f > baseline %.0f (+%.0f%%)", p->run, p->base, 100 * tol.counts));
    if (const auto p = compare_pair(cur, base, nullptr, "wall_ms", out); p && p->run > p->base * (1.0 + tol.time))
        out.push_back(fmt("wall_ms %.1f > baseline %.1f x (1 + %.2f)", p->run, p->base, tol.time));
    // Each effect of the baseline that took measurable time (> 1 ms) must be in the run, no slower.
    if (base.contains("effects") && base["effects"].is_array())
        for (const auto& f : base["effects"]) {
            if (!f.is_object() || !f.contains("time_ms") || !f["time_ms"].is_number()) continue;
            const std::string name = f.value("name", "");
            const double b = f["time_ms"].get<double>();
            if (b <= 1.0) continue;
            const nlohmann::json* e = nullptr;
            if (cur.contains("effects") && cur["effects"].is_array())
                for (const auto& c : cur["effects"])
                    if (c.is_object() && c.value("name", "") == name) e = &c;
            if (!e || !e->contains("time_ms") || !(*e)["time_ms"].is_number()) {
                out.push_back("effect " + name + ": in the baseline but missing from this run");
                continue;
            }
            const double a = (*e)["time_ms"].get<double>();
            if (a > b * (1.0 + tol.time))
                out.push_back(name + fmt(" time_ms %.1f > baseline %.1f x (1 + %.2f)", a, b, tol.time));
        }
    return out;
}

}  // namespace fixdec::app
