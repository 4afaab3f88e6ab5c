#include "app/baseline.hpp"

#include "core/types.hpp"

#include <cmath>
#include <cstdio>

namespace fixdec::app {

namespace {
std::string fmt(const char* f, double a, double b, double c)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return buf;
}
} // namespace

std::vector<std::string> compare_with_baseline(const nlohmann::json& cur, const nlohmann::json& base,
                                               const BaselineTolerance& tol)
{
    std::vector<std::string> out;
    if (!base.is_object() || !base.contains("frames"))
        throw InputError("baseline: not a fixdec summary.json (no 'frames')");
    auto num = [](const nlohmann::json& j, const char* key, double& v) {
        if (!j.contains(key) || !j[key].is_number()) return false;
        v = j[key].get<double>();
        return true;
    };
    double a = 0, b = 0;
    if (num(cur, "pair_reduction", a) && num(base, "pair_reduction", b) && a < b - tol.pair_reduction)
        out.push_back(fmt("pair_reduction %.6f < baseline %.6f - %.4f", a, b, tol.pair_reduction));
    if (cur.contains("self_collision") && base.contains("self_collision")) {
        const auto &sc = cur["self_collision"], &sb = base["self_collision"];
        if (num(sc, "pairs_contact", a) && num(sb, "pairs_contact", b) &&
            std::abs(a - b) > std::max(1.0, tol.counts * b))
            out.push_back(fmt("pairs_contact %.0f differs from baseline %.0f by more than %.0f%%", a, b, 100 * tol.counts));
    }
    for (const char* key : {"penetrations", "missed_contacts"})
        if (num(cur, key, a) && num(base, key, b) && a > b + std::max(0.0, tol.counts * b))
            out.push_back(std::string(key) + fmt(" %.0f > baseline %.0f (+%.0f%%)", a, b, 100 * tol.counts));
    if (num(cur, "wall_ms", a) && num(base, "wall_ms", b) && a > b * (1.0 + tol.time))
        out.push_back(fmt("wall_ms %.1f > baseline %.1f x (1 + %.2f)", a, b, tol.time));
    if (cur.contains("effects") && base.contains("effects"))
        for (const auto& e : cur["effects"])
            for (const auto& f : base["effects"])
                if (e.value("name", "") == f.value("name", "") && num(e, "time_ms", a) && num(f, "time_ms", b) &&
                    b > 1.0 && a > b * (1.0 + tol.time))
                    out.push_back(e.value("name", "") + fmt(" time_ms %.1f > baseline %.1f x (1 + %.2f)", a, b, tol.time));
    return out;
}

} // namespace fixdec::app
