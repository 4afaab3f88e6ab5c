#include "app/report/sweep_definition.hpp"

#include "core/types.hpp"

#include <algorithm>

namespace fixdec::app::report {

std::string SweepConfig::id() const
{
    return group + "/" + case_name + "/" + std::to_string(grid) + "x" + std::to_string(grid) + "/" + backend + "/" +
           response + "/s" + std::to_string(substeps) + "/k" + std::to_string(k) + "/f" + std::to_string(frames);
}

int SweepPlan::frames_of(const CaseDefaults& d) const
{
    if (all_frames > 0) return all_frames;
    const auto it = case_frames.find(d.name);
    return it != case_frames.end() ? it->second : d.frames;
}

int SweepPlan::repeats_of(const std::string& rung) const
{
    const bool costly = std::find(costly_rungs.begin(), costly_rungs.end(), rung) != costly_rungs.end();
    return costly ? 1 : repeats;
}

SweepPlan quick_plan()
{
    SweepPlan p;
    p.quick = true;
    p.all_frames = 12;
    p.grid = 12;
    p.size_cases = {"crumple-squeeze"};
    p.sizes = {8};
    p.large_size_cases = {};
    p.backend_sizes = {12, 16};
    p.knob_cases = {"hanging-1"};
    std::vector<std::string> subset;
    for (const auto& b : broadphase_names())
        if (b == "brute" || b == "fixdec" || b == "grid") subset.push_back(b);
    p.backends = subset;
    p.brute_max_particles = 16 * 16;
    p.substeps = {2, 4};
    p.ks = {1, 2};
    p.repeats = 2;
    return p;
}

void set_all_frames(SweepPlan& p, int frames) { p.all_frames = frames; }

std::vector<std::string> plan_cases(const SweepPlan& p)
{
    std::vector<std::string> out;
    for (const auto* list :
         {&p.ladder_cases, &p.size_cases, &p.large_size_cases, &p.seed_cases, &p.backend_cases, &p.knob_cases})
        for (const auto& n : *list)
            if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    return out;
}

std::vector<SweepConfig> build_sweep(const SweepPlan& p, const std::vector<CaseDefaults>& defaults)
{
    auto find = [&](const std::string& name) -> const CaseDefaults& {
        for (const auto& d : defaults)
            if (d.name == name) return d;
        throw InputError("sweep: no case named '" + name + "'");
    };
    std::vector<SweepConfig> out;
    // The first configuration of an id wins (the substeps run of the case's own dials, with every
    // oracle, over the k run that only judges the backend).
    auto add = [&](SweepConfig c) {
        const std::string id = c.id();
        if (std::none_of(out.begin(), out.end(), [&](const SweepConfig& o) { return o.id() == id; }))
            out.push_back(std::move(c));
    };
    auto has_backend = [&](const std::string& b) {
        return std::find(p.backends.begin(), p.backends.end(), b) != p.backends.end();
    };
    auto brute_allowed = [&](int grid) { return grid * grid <= p.brute_max_particles; };
    auto own_grid = [&](const CaseDefaults& d) { return p.grid > 0 ? p.grid : d.grid; };

    for (const auto& name : p.ladder_cases) {
        const auto& d = find(name);
        for (const auto& rung : p.ladder_rungs)
            add({"ladder",
                 name,
                 own_grid(d),
                 p.ladder_backend,
                 rung,
                 d.substeps,
                 d.k,
                 p.frames_of(d),
                 {},
                 p.repeats_of(rung),
                 true});
    }
    // The size group: the ladder's rungs on each case at each of the given grids.
    auto add_sizes = [&](const std::vector<std::string>& cases, const std::vector<int>& sizes) {
        for (const auto& name : cases) {
            const auto& d = find(name);
            for (int grid : sizes)
                for (const auto& rung : p.ladder_rungs)
                    add({"size",
                         name,
                         grid,
                         p.ladder_backend,
                         rung,
                         d.substeps,
                         d.k,
                         p.frames_of(d),
                         {},
                         p.repeats_of(rung),
                         false});
        }
    };
    add_sizes(p.size_cases, p.sizes);
    add_sizes(p.large_size_cases, p.large_sizes);
    for (const auto& name : p.seed_cases) {
        const auto& d = find(name);
        for (const auto& rung : p.seed_rungs)
            for (const auto& backend : p.backends) {
                const bool brute = backend == p.brute_backend;
                if (!brute && !is_fixdec_backend(backend)) continue;
                if (brute && !brute_allowed(own_grid(d))) continue;
                add({"seed", name, own_grid(d), backend, rung, d.substeps, d.k, p.frames_of(d), p.backend_oracles,
                     p.repeats, false});
            }
    }
    for (const auto& name : p.backend_cases) {
        const auto& d = find(name);
        for (int grid : p.backend_sizes)
            for (const auto& backend : p.backends) {
                if (backend == p.brute_backend && !brute_allowed(grid)) continue;
                add({"backends", name, grid, backend, p.base_rung, d.substeps, d.k, p.frames_of(d), p.backend_oracles,
                     std::min(p.repeats, p.backend_repeats), false});
            }
    }
    for (const auto& name : p.knob_cases) {
        const auto& d = find(name);
        if (has_backend(p.ladder_backend))
            for (int s : p.substeps)
                add({"knobs",
                     name,
                     own_grid(d),
                     p.ladder_backend,
                     p.substeps_rung,
                     s,
                     d.k,
                     p.frames_of(d),
                     {},
                     p.repeats,
                     false});
        for (int k : p.ks)
            for (const auto& backend : p.backends)
                if (is_fixdec_backend(backend))
                    add({"knobs", name, own_grid(d), backend, p.base_rung, d.substeps, k, p.frames_of(d),
                         p.backend_oracles, p.repeats, false});
    }
    return out;
}

}  // namespace fixdec::app::report
