#include "app/fuzz_campaign.hpp"

#include "app/junit.hpp"
#include "app/progress_bar.hpp"
#include "app/replay.hpp"
#include "app/report/scene_resize.hpp"
#include "core/broadphase/broadphase.hpp"
#include "core/io/atomic_file.hpp"
#include "core/scene/scene_writer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <numbers>
#include <sstream>
#include <thread>

namespace fixdec::app {

namespace {

// splitmix64: a fixed, portable generator so a seed means the same campaign everywhere.
struct Rng {
    std::uint64_t state;
    std::uint64_t next()
    {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1p-53; }
    int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }
    template <class T>
    const T& pick(const std::vector<T>& v)
    {
        return v[next() % v.size()];
    }
};

// An effect with the parser's default iterations, except strain limiting: 1000 passes (the
// parser's default is 50).
EffectSpec effect(EffectType type)
{
    EffectSpec e;
    e.type = type;
    e.iterations = type == EffectType::strain_limit ? 1000 : effect_info(type).default_iterations;
    return e;
}

// The ranges of a profile.
struct ProfileRanges {
    int grid_min, grid_max, frames_min, frames_max;
};

ProfileRanges ranges_of(FuzzProfile p)
{
    switch (p) {
    case FuzzProfile::standard: return {6, 18, 10, 40};
    case FuzzProfile::deep: return {16, 64, 40, 300};
    }
    throw InputError("fuzz profile " + std::to_string(static_cast<int>(p)) + " is not a FuzzProfile");
}

}  // namespace

std::vector<Response> parse_fuzz_responses(const std::string& list)
{
    const std::string valid = enum_names_text<Response>();
    std::vector<Response> out;
    std::stringstream names(list);
    std::string name;
    while (std::getline(names, name, ',')) {
        const auto r = enum_from_name<Response>(name);
        if (!r) throw InputError("--responses: unknown response '" + name + "' (valid: " + valid + ")");
        if (std::find(out.begin(), out.end(), *r) == out.end()) out.push_back(*r);
    }
    if (out.empty() || list.back() == ',')
        throw InputError("--responses: expected a comma-separated list of " + valid + ", got '" + list + "'");
    return out;
}

Scene generate_fuzz_scene(std::uint64_t seed, std::uint64_t index, const FuzzGenerator& gen)
{
    const ProfileRanges range = ranges_of(gen.profile);
    Rng rng{seed * 0x100000001b3ull ^ (index + 1) * 0x9e3779b97f4a7c15ull};
    Scene s;
    s.name = "fuzz-" + std::to_string(seed) + "-" + std::to_string(index);
    s.seed = rng.next() >> 16;
    const std::vector<std::string> scenarios{"twist", "squeeze", "push", "drop", "wind"};
    const std::string scenario = rng.pick(scenarios);
    s.description = "fuzz case " + std::to_string(index) + " of seed " + std::to_string(seed) + ": " + scenario;

    ClothSpec& c = s.cloth;
    c.nx = rng.integer(range.grid_min, range.grid_max);
    c.ny = rng.integer(range.grid_min, range.grid_max);
    c.width = rng.uniform(0.3, 1.2);
    c.height = rng.uniform(0.3, 1.2);
    c.mass = rng.uniform(0.1, 1.0);
    c.k_structural = rng.uniform(500.0, 5000.0);
    c.k_shear = c.k_structural * rng.uniform(0.1, 0.5);
    c.k_bend = rng.uniform(0.0, 5.0);
    c.strain_limit = rng.uniform(0.05, 0.3);
    c.jitter = rng.chance(0.5) ? rng.uniform(0.0, 0.002) : 0.0;
    const double spacing = std::min(c.width / (c.nx - 1), c.height / (c.ny - 1));
    c.thickness = spacing * rng.uniform(0.3, 0.7);
    const bool horizontal = scenario == "squeeze" || scenario == "drop";
    if (horizontal) {
        c.origin = Vec3(-0.5 * c.width, 0.3, -0.5 * c.height);
        c.axis_u = Vec3(1.0, 0.0, 0.0);
        c.axis_v = Vec3(0.0, 0.0, 1.0);
    } else {
        c.origin = Vec3(-0.5 * c.width, 1.0 + c.height, 0.0);
        c.axis_u = Vec3(1.0, 0.0, 0.0);
        c.axis_v = Vec3(0.0, -1.0, 0.0);
    }
    const std::vector<double> dts{1.0 / 30.0, 1.0 / 60.0, 1.0 / 120.0};
    s.time.dt = rng.pick(dts);
    s.time.substeps = rng.integer(1, 6);
    s.time.frames = rng.integer(range.frames_min, range.frames_max);

    s.effects.push_back(effect(EffectType::gravity));
    if (rng.chance(0.7)) {
        auto d = effect(EffectType::damping);
        d.coefficient = rng.uniform(0.0, 1.0);
        s.effects.push_back(d);
    }
    auto pin = [&](int i, int j) {
        PinSpec p;
        p.i = i;
        p.j = j;
        s.pins.push_back(p);
    };
    if (scenario == "twist") {
        auto t = effect(EffectType::twist);
        t.edge = "top";
        t.rate = rng.uniform(2.0, 10.0) * (rng.chance(0.5) ? 1.0 : -1.0);
        t.start = 0.0;
        t.stop = s.time.dt * s.time.frames;
        s.effects.push_back(t);
    } else if (scenario == "squeeze") {
        auto q = effect(EffectType::squeeze);
        q.edges =
            rng.chance(0.5) ? std::vector<std::string>{"left", "right"} : std::vector<std::string>{"top", "bottom"};
        q.speed = rng.uniform(0.1, 0.5);
        q.min_gap = rng.uniform(0.05, 0.3) * std::min(c.width, c.height);
        s.effects.push_back(q);
    } else if (scenario == "push") {
        pin(0, 0);
        pin(c.nx - 1, 0);
        auto p = effect(EffectType::push);
        p.radius = rng.uniform(0.05, 0.3);
        p.center = Vec3(rng.uniform(-0.2, 0.2), 1.0 + 0.5 * c.height, -0.5 - p.radius);
        p.velocity = Vec3(0.0, 0.0, rng.uniform(0.5, 2.0));
        p.start = 0.0;
        s.effects.push_back(p);
    } else if (scenario == "wind") {
        pin(0, 0);
        if (rng.chance(0.5)) pin(c.nx - 1, 0);
        if (rng.chance(0.3)) pin(c.nx / 2, 0);
        auto w = effect(EffectType::wind);
        w.direction = Vec3(rng.uniform(-1.0, 1.0), 0.0, 1.0).normalized();
        w.strength = rng.uniform(0.5, 5.0);
        w.turbulence = rng.uniform(0.0, 1.0);
        w.frequency = rng.uniform(0.2, 2.0);
        s.effects.push_back(w);
    }
    s.effects.push_back(effect(EffectType::springs));
    if (rng.chance(0.6)) s.effects.push_back(effect(EffectType::bending));
    if (scenario == "drop") {
        auto sp = effect(EffectType::sphere);
        sp.center = Vec3(rng.uniform(-0.1, 0.1), 0.0, rng.uniform(-0.1, 0.1));
        sp.radius = rng.uniform(0.1, 0.3);
        sp.friction = rng.uniform(0.0, 0.5);
        s.effects.push_back(sp);
    }
    if (horizontal) {
        auto pl = effect(EffectType::plane);
        pl.point = Vec3(0.0, -0.4, 0.0);
        pl.normal = Vec3(0.0, 1.0, 0.0);
        pl.friction = rng.uniform(0.0, 0.5);
        s.effects.push_back(pl);
    }
    s.effects.push_back(effect(EffectType::strain_limit));
    auto sc = effect(EffectType::self_collision);
    const auto backends = enum_values<BroadphaseBackend>();
    sc.broadphase.backend = rng.pick(std::vector<BroadphaseBackend>(backends.begin(), backends.end()));
    const auto registered = enum_values<Response>();
    sc.response =
        rng.pick(gen.responses.empty() ? std::vector<Response>(registered.begin(), registered.end()) : gen.responses);
    sc.iterations = rng.integer(1, 8);
    sc.broadphase.k = rng.integer(1, 3);
    s.effects.push_back(sc);
    s.effects.push_back(effect(EffectType::strain_limit));
    // The intersection-free rungs are judged on the motion inside substeps too: a crossing fails.
    s.oracles = {"cgal", "contacts"};
    if (intersection_free(sc.response)) s.oracles.emplace_back("continuous");
    return s;
}

namespace {

struct Trial {
    bool failed = false;
    std::string kind;
    std::string discrepancy;
    int frame = 0;
    std::uint64_t bound_violations = 0;
};

Trial judge(const Scene& s)
{
    RunOptions opt;
    opt.write_outputs = false;
    opt.stop_at_first_violation = true;
    const RunTotals t = run_scene(s, opt);
    Trial r;
    r.failed = t.first_violation_frame > 0;
    if (t.first_violation_kind) r.kind = name_of(*t.first_violation_kind);
    r.discrepancy = t.first_discrepancy;
    r.frame = t.first_violation_frame;
    r.bound_violations = t.bound_violations;
    return r;
}

}  // namespace

std::optional<Scene> smaller_grid(const Scene& s, int axis)
{
    const int n = axis == 0 ? s.cloth.nx : s.cloth.ny;
    if (n <= 4) return std::nullopt;
    const int m = std::max(4, n * 2 / 3);
    return axis == 0 ? report::resize_scene(s, m, s.cloth.ny) : report::resize_scene(s, s.cloth.nx, m);
}

FuzzCaseResult run_fuzz_case(std::uint64_t seed, std::uint64_t index, int max_trials, const FuzzGenerator& gen)
{
    FuzzCaseResult r;
    r.index = index;
    const auto t0 = std::chrono::steady_clock::now();
    Scene scene = generate_fuzz_scene(seed, index, gen);
    for (const auto& e : scene.effects)
        if (e.type == EffectType::self_collision) r.response = e.response;
    try {
        Trial first = judge(scene);
        r.bound_violations = first.bound_violations;
        if (first.failed) {
            r.failed = true;
            r.kind = first.kind;
            r.discrepancy = first.discrepancy;
            // Shrink while the same kind of failure persists: frames first (the run stopped at
            // the failing frame), then the grid, then each effect but self-collision.
            Scene best = scene;
            best.time.frames = first.frame;
            auto keeps = [&](const Scene& candidate) {
                if (r.shrink_trials >= max_trials) return false;
                // A smaller grid can put two pins on one node: not a scene the parser accepts.
                try {
                    report::validated_scene(candidate, candidate.name);
                } catch (const InputError&) {
                    return false;
                }
                ++r.shrink_trials;
                const Trial t = judge(candidate);
                if (!t.failed || t.kind != r.kind) return false;
                best = candidate;
                best.time.frames = t.frame;
                r.discrepancy = t.discrepancy;
                return true;
            };
            for (bool progress = true; progress;) {
                progress = false;
                for (int axis = 0; axis < 2; ++axis)
                    if (const auto candidate = smaller_grid(best, axis); candidate && keeps(*candidate))
                        progress = true;
            }
            for (std::size_t e = 0; e < best.effects.size();) {
                if (best.effects[e].type == EffectType::self_collision) {
                    ++e;
                    continue;
                }
                Scene candidate = best;
                candidate.effects.erase(candidate.effects.begin() + static_cast<std::ptrdiff_t>(e));
                if (!keeps(candidate)) ++e;
            }
            r.minimised = best;
            r.minimised.name = scene.name + "-min";
        }
    } catch (const std::exception& ex) {
        r.failed = true;
        r.kind = "internal_error";
        r.error = ex.what();
        r.minimised = scene;
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

namespace {

std::filesystem::path failure_dir(const FuzzOptions& o, std::uint64_t index)
{
    return std::filesystem::absolute(o.out_dir) / "failures" / ("case-" + std::to_string(index));
}

// The command replay.sh runs, as it runs it (binary and paths absolute): exit 1 while the failure persists.
std::string fuzz_replay_line(const std::filesystem::path& case_dir)
{
    return shell_quote(fixdec_executable().string()) + " run " + shell_quote((case_dir / "scene.toml").string()) +
           " --out " + shell_quote((case_dir / "replay").string()) + " --gate";
}

// The failure's first discrepancy with its replay command (JUnit body, discrepancy.json).
nlohmann::json failure_record(const FuzzOptions& o, const FuzzCaseResult& r)
{
    nlohmann::json d = r.discrepancy.empty() ? nlohmann::json::object() : nlohmann::json::parse(r.discrepancy);
    d["replay"] = fuzz_replay_line(failure_dir(o, r.index));
    return d;
}

void write_failure(const FuzzOptions& o, const FuzzCaseResult& r)
{
    const auto d = failure_dir(o, r.index);
    std::filesystem::create_directories(d);
    write_file_atomic(d / "scene.toml", "# minimised failing scene of fixdec fuzz --seed " + std::to_string(o.seed) +
                                            ", case " + std::to_string(r.index) + " (" + r.kind + ")\n" +
                                            scene_to_toml(r.minimised));
    nlohmann::json j;
    j["case"] = r.index;
    j["seed"] = o.seed;
    j["kind"] = r.kind;
    j["bound_violations"] = r.bound_violations;
    j["shrink_trials"] = r.shrink_trials;
    if (!r.error.empty()) j["error"] = r.error;
    if (!r.discrepancy.empty()) j["discrepancy"] = failure_record(o, r);
    j["replay"] = fuzz_replay_line(d);
    write_file_atomic(d / "discrepancy.json", j.dump(2) + "\n");
    // Runs from any folder: the paths are the script's own; $FIXDEC overrides the binary.
    write_file_atomic(d / "replay.sh", "#!/bin/sh\n# replays the minimised failure; exits 1 while it persists\n"
                                       "# ($FIXDEC, when set, names the fixdec binary to run)\n"
                                       "fixdec=${FIXDEC:-" +
                                           shell_quote(fixdec_executable().string()) +
                                           "}\n"
                                           "here=$(cd \"$(dirname \"$0\")\" && pwd)\n"
                                           "exec \"$fixdec\" run \"$here/scene.toml\" --out \"$here/replay\" --gate\n");
    std::filesystem::permissions(d / "replay.sh",
                                 std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec |
                                     std::filesystem::perms::others_exec,
                                 std::filesystem::perm_options::add);
}

nlohmann::json summary_json(const FuzzOptions& o, const FuzzSummary& s, const std::vector<FuzzCaseResult>& results)
{
    nlohmann::json j;
    j["version"] = FIXDEC_VERSION;
    j["seed"] = o.seed;
    j["cases_requested"] = o.cases;
    j["shard"] = std::to_string(o.shard) + "/" + std::to_string(o.shards);
    j["profile"] = name_of(o.generator.profile);
    nlohmann::json responses = nlohmann::json::array();
    for (const Response r : o.generator.responses) responses.push_back(name_of(r));
    if (o.generator.responses.empty())
        for (const Response r : enum_values<Response>()) responses.push_back(name_of(r));
    j["responses"] = responses;
    j["cases_by_response"] = s.cases_by_response;
    j["failures_by_response"] = s.failures_by_response;
    j["cases_run"] = s.cases_run;
    j["failures"] = s.failures;
    j["failures_by_kind"] = s.failures_by_kind;
    j["wall_s"] = s.wall_s;
    j["cases_per_minute"] = s.wall_s > 0 ? 60.0 * s.cases_run / s.wall_s : 0.0;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : results)
        if (r.failed)
            list.push_back({{"case", r.index},
                            {"kind", r.kind},
                            {"response", name_of(r.response)},
                            {"dir", "failures/case-" + std::to_string(r.index)},
                            {"bound_violations", r.bound_violations}});
    j["failed_cases"] = list;
    return j;
}

}  // namespace

FuzzSummary run_fuzz_campaign(const FuzzOptions& o)
{
    std::vector<std::uint64_t> todo;
    for (std::uint64_t c = 0; c < o.cases; ++c)
        if (c % o.shards == o.shard) todo.push_back(c);
    std::vector<FuzzCaseResult> results(todo.size());
    std::vector<char> done(todo.size(), 0);
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> finished{0};
    std::mutex io;
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    std::filesystem::create_directories(o.out_dir);
    ProgressBar bar(o.progress, static_cast<int>(todo.size()));

    auto worker = [&] {
        for (;;) {
            if (o.time_budget_s > 0.0 && elapsed() > o.time_budget_s) return;
            const std::size_t k = next++;
            if (k >= todo.size()) return;
            results[k] = run_fuzz_case(o.seed, todo[k], o.max_shrink_trials, o.generator);
            done[k] = 1;
            std::lock_guard<std::mutex> lock(io);
            if (results[k].failed) write_failure(o, results[k]);
            bar.update(static_cast<int>(++finished));
        }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < std::max(1, o.jobs); ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    bar.finish();

    FuzzSummary s;
    std::vector<FuzzCaseResult> ran;
    std::vector<JunitCase> junit;
    for (std::size_t k = 0; k < todo.size(); ++k) {
        if (!done[k]) continue;
        const auto& r = results[k];
        ran.push_back(r);
        ++s.cases_run;
        const std::string response(name_of(r.response));
        ++s.cases_by_response[response];
        if (r.failed) {
            ++s.failures;
            ++s.failures_by_kind[r.kind];
            ++s.failures_by_response[response];
        }
        JunitCase jc;
        jc.name = "seed-" + std::to_string(o.seed) + "-case-" + std::to_string(r.index);
        jc.classname = "fixdec.fuzz";
        jc.seconds = r.seconds;
        jc.failed = r.failed;
        jc.failure_message = r.kind + (r.error.empty() ? "" : ": " + r.error);
        if (r.failed) jc.failure_text = failure_record(o, r).dump();
        junit.push_back(jc);
    }
    s.wall_s = elapsed();
    write_file_atomic(o.out_dir / "fuzz.json", summary_json(o, s, ran).dump(2) + "\n");
    if (!o.junit.empty()) write_junit(o.junit, "fixdec-fuzz", junit);
    return s;
}

FuzzSummary merge_fuzz_results(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir)
{
    FuzzSummary s;
    nlohmann::json failed = nlohmann::json::array();
    nlohmann::json shards = nlohmann::json::array();
    double wall = 0.0;
    for (const auto& d : dirs) {
        const auto path = d / "fuzz.json";
        std::ifstream in(path);
        if (!in) throw InputError(path.string() + ": cannot read (is it a fuzz output directory?)");
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(in);
            s.cases_run += j.at("cases_run").get<std::uint64_t>();
            s.failures += j.at("failures").get<std::uint64_t>();
            for (const auto& [k, v] : j.at("failures_by_kind").items()) s.failures_by_kind[k] += v.get<std::uint64_t>();
            // Summaries written before the per-response counts have none (kept alive for the loops).
            const nlohmann::json cases = j.value("cases_by_response", nlohmann::json::object());
            const nlohmann::json failures = j.value("failures_by_response", nlohmann::json::object());
            for (const auto& [k, v] : cases.items()) s.cases_by_response[k] += v.get<std::uint64_t>();
            for (const auto& [k, v] : failures.items()) s.failures_by_response[k] += v.get<std::uint64_t>();
            wall = std::max(wall, j.at("wall_s").get<double>());
            for (auto f : j.at("failed_cases")) {
                f["dir"] = (d / f.at("dir").get<std::string>()).string();
                failed.push_back(f);
            }
            shards.push_back({{"dir", d.string()},
                              {"shard", j.at("shard")},
                              {"seed", j.at("seed")},
                              {"profile", j.value("profile", std::string(name_of(FuzzProfile::standard)))}});
        } catch (const nlohmann::json::exception& e) {
            throw InputError(path.string() + ": not a fuzz summary: " + e.what());
        }
    }
    s.wall_s = wall;
    nlohmann::json j;
    j["version"] = FIXDEC_VERSION;
    j["merged"] = shards;
    j["cases_run"] = s.cases_run;
    j["failures"] = s.failures;
    j["failures_by_kind"] = s.failures_by_kind;
    j["cases_by_response"] = s.cases_by_response;
    j["failures_by_response"] = s.failures_by_response;
    j["wall_s"] = s.wall_s;
    j["failed_cases"] = failed;
    std::filesystem::create_directories(out_dir);
    write_file_atomic(out_dir / "fuzz.json", j.dump(2) + "\n");
    return s;
}

}  // namespace fixdec::app
