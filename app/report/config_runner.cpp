#include "app/report/config_runner.hpp"

#include "app/report/scene_resize.hpp"
#include "core/io/atomic_file.hpp"
#include "core/scene/scene_writer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

namespace fixdec::app::report {

Scene configured_scene(const Scene& base, const SweepConfig& c)
{
    Scene s = c.grid != base.cloth.nx || c.grid != base.cloth.ny ? resize_scene(base, c.grid) : base;
    s.time.substeps = c.substeps;
    s.time.frames = c.frames;
    s.limits.max_substeps = std::max(s.limits.max_substeps, c.substeps);
    s.limits.max_frames = std::max(s.limits.max_frames, c.frames);
    EffectSpec* sc = nullptr;
    for (auto& e : s.effects)
        if (e.type == EffectType::self_collision) sc = &e;
    if (!sc) throw InputError(base.source_path + ": the report needs a self_collision effect in every case");
    const auto backend = enum_from_name<BroadphaseBackend>(c.backend);
    if (!backend)
        throw InputError(base.source_path + " [" + c.id() + "]: backend '" + c.backend + "': expected " +
                         enum_names_text<BroadphaseBackend>());
    sc->broadphase.backend = *backend;
    sc->broadphase.k = c.k;
    const auto response = enum_from_name<Response>(c.response);
    if (!response)
        throw InputError(base.source_path + " [" + c.id() + "]: response '" + c.response + "': expected " +
                         enum_names_text<Response>());
    sc->response = *response;
    return validated_scene(s, base.source_path + " [" + c.id() + "]");
}

namespace {
nlohmann::json read_json_file(const std::filesystem::path& p)
{
    std::ifstream in(p);
    if (!in) throw std::runtime_error("cannot read " + p.string());
    return nlohmann::json::parse(in);
}

template <class T>
T json_or(const nlohmann::json& j, const char* key, T fallback)
{
    return j.contains(key) ? j[key].get<T>() : fallback;
}

// The one place a run's totals become the report's counts.
RunCounts counts_of(const RunTotals& t)
{
    RunCounts c;
    c.metrics = measured_counts(t.counts(), t.measured);
    c.bound_violations = t.bound_violations;
    c.pairs_candidate = t.pairs_candidate;
    c.pairs_brute_force = t.pairs_brute_force;
    c.pairs_contact = t.pairs_contact;
    c.non_finite = t.non_finite;
    return c;
}
}  // namespace

namespace detail {
RepeatTiming timing_of(const FramesTable& t, const std::vector<std::string>& oracles, double wall_ms)
{
    RepeatTiming r;
    r.frame_ms = t.mean("step_ms");
    r.collision_ms = t.mean("self_collision_ms");
    r.broadphase_ms = t.mean("broadphase_ms") + t.mean("detect_ms");
    r.response_ms = t.mean("response_ms");
    r.effects_ms = std::max(0.0, r.frame_ms - r.broadphase_ms - r.response_ms);
    for (const auto& o : oracles) r.oracle_ms.emplace_back(o, t.mean("oracle_" + o + "_ms"));
    r.wall_ms = wall_ms;
    return r;
}
}  // namespace detail

Measurement run_configuration(const SweepConfig& c, const Scene& scene, int repeats,
                              const std::filesystem::path& scratch, bool keep)
{
    Measurement m;
    m.config = c;
    for (int rep = 0; rep < repeats; ++rep) {
        const auto dir = scratch / ("repeat-" + std::to_string(rep + 1));
        std::filesystem::create_directories(dir);
        write_file_atomic(dir / "scene.toml", scene_to_toml(scene));
        RunOptions opt;
        opt.out_dir = dir;
        opt.replay = ReplayCommand{{}, dir / "scene.toml", dir, {}};
        const RunTotals t = run_scene(scene, opt);
        const auto summary = read_json_file(dir / "summary.json");
        const auto frames = read_frames_csv((dir / "frames.csv").string());
        std::vector<std::string> oracle_names;
        for (const auto& o : summary["oracles"]) oracle_names.push_back(o["name"].get<std::string>());
        m.repeats.push_back(detail::timing_of(frames, oracle_names, t.wall_ms));

        const RunCounts counts = counts_of(t);
        if (rep == 0) {
            m.counts = counts;
            m.particles = summary["particles"].get<int>();
            m.frames_run = t.frames;
            m.thickness = summary["thickness"].get<double>();
            m.max_strain = t.max_strain;
            m.strain_limit = summary["strain_limit"].get<double>();
            m.pair_reduction = json_or(summary, "pair_reduction", 0.0);
        } else if (!(counts == m.counts) || t.frames != m.frames_run) {
            m.repeatable = false;
        }
    }
    if (!keep) {
        std::error_code ec;
        std::filesystem::remove_all(scratch, ec);
    }
    return m;
}

}  // namespace fixdec::app::report
