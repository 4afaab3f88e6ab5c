#include "app/report/config_runner.hpp"

#include "app/report/scene_resize.hpp"
#include "core/io/atomic_file.hpp"
#include "core/scene/scene_writer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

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
    if (!c.oracles.empty()) s.oracles = c.oracles;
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
RepeatTiming timing_of(const FramesTable& t, const std::vector<std::string>& oracles,
                       const std::vector<std::string>& effects, double wall_ms)
{
    RepeatTiming r;
    // The engine's frame is its stages: integration and every effect. step_ms also holds what the
    // oracles' substep checks (the continuous oracle) spend inside the step: not the engine's.
    r.stage_ms.emplace_back("integrate", t.mean("integrate_ms"));
    r.frame_ms = r.stage_ms.back().second;
    for (const auto& e : effects) {
        r.stage_ms.emplace_back(e, t.mean(e + "_ms"));
        r.frame_ms += r.stage_ms.back().second;
    }
    r.collision_ms = t.mean("self_collision_ms");
    const double bp = t.mean("broadphase_ms"), resp = t.mean("response_ms"), det = t.mean("detect_ms");
    r.stage_ms.emplace_back("self_collision.broadphase", bp);
    r.stage_ms.emplace_back("self_collision.response", resp);
    r.stage_ms.emplace_back("self_collision.detect", det);
    r.broadphase_ms = bp + det;
    r.response_ms = resp;
    r.effects_ms = std::max(0.0, r.frame_ms - r.broadphase_ms - r.response_ms);
    for (const auto& o : oracles) r.oracle_ms.emplace_back(o, t.mean("oracle_" + o + "_ms"));
    r.wall_ms = wall_ms;
    return r;
}

int first_frame_over_zero(const FramesTable& t, const std::string& column)
{
    if (!t.has(column)) return -1;
    const auto cells = t.column(column);
    bool measured = false;
    for (std::size_t f = 0; f < cells.size(); ++f) {
        if (!cells[f]) continue;
        measured = true;
        if (*cells[f] > 0) return static_cast<int>(f) + 1;
    }
    return measured ? 0 : -1;
}

std::vector<PassCapHits> pass_cap_hits(const FramesTable& t, const Scene& scene)
{
    // The n-th strain_limit effect of the scene writes the n-th strain_limit*_capped column
    // (app/frame_columns.cpp writes the effects' columns in the effects' order): the calls of the
    // frame that stopped at the pass cap without proving every stretch spring within the limit. A
    // call whose last allowed pass proved the limit is not counted, though its passes equal the cap.
    const std::string suffix = "_capped";
    std::vector<std::string> columns;
    for (const auto& c : t.columns)
        if (c.rfind("strain_limit", 0) == 0 && c.size() > suffix.size() &&
            c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0)
            columns.push_back(c);
    std::vector<PassCapHits> out;
    std::size_t n = 0;
    for (const auto& e : scene.effects) {
        if (e.type != EffectType::strain_limit) continue;
        if (n >= columns.size())
            throw std::runtime_error(t.name + ": no " + suffix + " column for strain-limiting stage " +
                                     std::to_string(n + 1));
        const std::string& col = columns[n++];
        PassCapHits h{col.substr(0, col.size() - suffix.size()), e.iterations, 0, 0};
        const auto cells = t.column(col);
        for (std::size_t f = 0; f < cells.size(); ++f)
            if (cells[f] && *cells[f] > 0) {
                ++h.frames;
                if (h.first_frame == 0) h.first_frame = static_cast<int>(f) + 1;
            }
        if (h.frames > 0) out.push_back(h);
    }
    return out;
}

std::vector<FrameMotion> motion_of(const FramesTable& t)
{
    const auto x = t.column("com_x"), y = t.column("com_y"), z = t.column("com_z"), e = t.column("kinetic_energy");
    std::vector<FrameMotion> out;
    for (std::size_t f = 0; f < x.size(); ++f) {
        if (!x[f] || !y[f] || !z[f] || !e[f]) break;  // a non-finite state ends the motion
        out.push_back({{*x[f], *y[f], *z[f]}, *e[f]});
    }
    return out;
}

std::string motion_digest(const std::vector<FrameMotion>& motion)
{
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the values' bytes
    const auto add = [&](double v) {
        unsigned char b[sizeof v];
        std::memcpy(b, &v, sizeof v);
        for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
    };
    for (const auto& m : motion) {
        for (double c : m.com) add(c);
        add(m.kinetic_energy);
    }
    char out[20];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
    return out;
}
}  // namespace detail

namespace {
// What the engine decides, without the oracles: equal in every repeat of a deterministic run.
bool same_engine_counts(const RunCounts& a, const RunCounts& b)
{
    return a.bound_violations == b.bound_violations && a.pairs_candidate == b.pairs_candidate &&
           a.pairs_brute_force == b.pairs_brute_force && a.pairs_contact == b.pairs_contact &&
           a.non_finite == b.non_finite;
}

const char* const kCounters[] = {"impulse_iterations", "impact_zones", "impact_zones_frozen", "ccd_colliding_pairs",
                                 "proximity_pairs_repelled"};
}  // namespace

Measurement run_configuration(const SweepConfig& c, const Scene& scene, int repeats,
                              const std::filesystem::path& scratch, bool keep)
{
    Measurement m;
    m.config = c;
    m.cloth_extent = std::max(scene.cloth.width, scene.cloth.height);
    // The first repeat is judged by the oracles; the others time the engine alone.
    Scene timing_scene = scene;
    timing_scene.oracles.clear();
    for (int rep = 0; rep < repeats; ++rep) {
        const Scene& s = rep == 0 ? scene : timing_scene;
        const auto dir = scratch / ("repeat-" + std::to_string(rep + 1));
        std::filesystem::create_directories(dir);
        write_file_atomic(dir / "scene.toml", scene_to_toml(s));
        RunOptions opt;
        opt.out_dir = dir;
        opt.replay = ReplayCommand{{}, dir / "scene.toml", dir, {}};
        const RunTotals t = run_scene(s, opt);
        const auto summary = read_json_file(dir / "summary.json");
        const auto frames = read_frames_csv((dir / "frames.csv").string());
        std::vector<std::string> oracle_names, effect_names;
        for (const auto& o : summary["oracles"]) oracle_names.push_back(o["name"].get<std::string>());
        for (const auto& e : summary["effects"]) effect_names.push_back(e["name"].get<std::string>());
        m.repeats.push_back(detail::timing_of(frames, oracle_names, effect_names, t.wall_ms));
        // Only the judged run's oracle times: the timing repeats have none.
        if (rep > 0) m.repeats.back().oracle_ms = m.repeats.front().oracle_ms;
        const auto motion = detail::motion_of(frames);
        const std::string digest = detail::motion_digest(motion);

        const RunCounts counts = counts_of(t);
        if (rep == 0) {
            m.counts = counts;
            m.particles = summary["particles"].get<int>();
            m.frames_run = t.frames;
            m.thickness = summary["thickness"].get<double>();
            m.max_strain = t.max_strain;
            m.strain_limit = summary["strain_limit"].get<double>();
            m.pair_reduction = json_or(summary, "pair_reduction", 0.0);
            for (const char* k : kCounters)
                if (frames.has(k)) m.counters.emplace_back(k, frames.mean(k));
            if (frames.has("impact_zone_max_particles"))
                m.impact_zone_max_particles =
                    static_cast<std::uint64_t>(frames.max_of("impact_zone_max_particles").value_or(0.0));
            m.first_contact_frame = std::max(0, detail::first_frame_over_zero(frames, "pairs_contact"));
            m.first_penetration_frame = detail::first_frame_over_zero(frames, "penetrations");
            m.first_crossing_frame = detail::first_frame_over_zero(frames, "crossings");
            m.pass_caps = detail::pass_cap_hits(frames, scene);
            if (c.motion) m.motion = motion;
            m.trajectory = digest;
        } else if (!same_engine_counts(counts, m.counts) || t.frames != m.frames_run || digest != m.trajectory) {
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
