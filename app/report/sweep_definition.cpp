#include "app/report/sweep_definition.hpp"

#include "core/types.hpp"

#include <algorithm>

namespace fixdec::app::report {

std::string SweepConfig::id() const
{
    return group + "/" + case_name + "/" + std::to_string(grid) + "x" + std::to_string(grid) + "/" + backend + "/" +
           response + "/s" + std::to_string(substeps) + "/k" + std::to_string(k) + "/f" + std::to_string(frames);
}

SweepPlan quick_plan()
{
    SweepPlan p;
    p.quick = true;
    p.seed_grid = 24;
    p.seed_frames = 20;
    p.sizes = {16, 24};
    p.size_frames = 20;
    p.knob_grid = 24;
    p.knob_frames = 20;
    p.knob_cases = {"hanging-1"};
    std::vector<std::string> subset;
    for (const auto& b : broadphase_names())
        if (b == "brute" || b == "fixdec" || b == "grid") subset.push_back(b);
    p.backends = subset;
    p.brute_max_particles = 24 * 24;
    p.substeps = {2, 4};
    p.ks = {1, 2};
    p.repeats = 2;
    return p;
}

void set_all_frames(SweepPlan& p, int frames)
{
    p.seed_frames = frames;
    p.size_frames = frames;
    p.knob_frames = frames;
}

std::vector<SweepConfig> build_sweep(const SweepPlan& p, const std::vector<CaseDefaults>& defaults)
{
    auto find = [&](const std::string& name) -> const CaseDefaults& {
        for (const auto& d : defaults)
            if (d.name == name) return d;
        throw InputError("sweep: no case named '" + name + "'");
    };
    std::vector<SweepConfig> out;
    auto add = [&](SweepConfig c) {
        if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(std::move(c));
    };
    auto has_backend = [&](const std::string& b) {
        return std::find(p.backends.begin(), p.backends.end(), b) != p.backends.end();
    };
    auto brute_allowed = [&](int grid) { return grid * grid <= p.brute_max_particles; };

    for (const auto& name : p.seed_cases) {
        const auto& d = find(name);
        const int grid = p.seed_grid > 0 ? p.seed_grid : d.grid;
        for (const auto& response : p.responses)
            for (const auto& backend : p.backends) {
                const bool brute = backend == p.brute_backend;
                if (!brute && !is_fixdec_backend(backend)) continue;
                if (brute && !brute_allowed(grid)) continue;
                add({"seed", name, grid, backend, response, d.substeps, d.k, p.seed_frames});
            }
    }
    for (const auto& name : p.size_cases) {
        const auto& d = find(name);
        for (int grid : p.sizes)
            for (const auto& backend : p.backends) {
                if (backend == p.brute_backend && !brute_allowed(grid)) continue;
                add({"size", name, grid, backend, p.size_response, d.substeps, d.k, p.size_frames});
            }
    }
    for (const auto& name : p.knob_cases) {
        const auto& d = find(name);
        const int grid = p.knob_grid > 0 ? p.knob_grid : d.grid;
        const std::string main_fixdec = has_backend("fixdec") ? "fixdec" : "";
        if (!main_fixdec.empty())
            for (int s : p.substeps)
                for (const auto& response : p.responses)
                    add({"knobs", name, grid, main_fixdec, response, s, d.k, p.knob_frames});
        for (int k : p.ks)
            for (const auto& backend : p.backends)
                if (is_fixdec_backend(backend))
                    add({"knobs", name, grid, backend, p.size_response, d.substeps, k, p.knob_frames});
    }
    return out;
}

}  // namespace fixdec::app::report
