// `fixdec run SCENE --out DIR`: simulate a scene with the oracles judging every frame.
#include "app/baseline.hpp"
#include "app/commands.hpp"
#include "app/gate.hpp"
#include "app/junit.hpp"
#include "app/path_checks.hpp"
#include "app/replay.hpp"
#include "app/run_job.hpp"
#include "core/broadphase/broadphase.hpp"
#include "core/scene/scene.hpp"
#include "oracle/oracle.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace fixdec::app {

namespace {
struct RunArgs {
    std::string scene;
    std::string out;
    int frames = 0;
    bool export_meshes = false;
    std::string broadphase;
    std::string response;
    std::string oracles;
    int threads = 0;
    bool gate = false;
    long long max_penetrations = 0;
    long long max_missed = 0;
    long long max_crossings = 0;
    bool judge_detections = false;
    std::uint64_t max_records = kDefaultMaxRecords;
    bool quiet = false;
    std::string junit;
    std::string baseline;
    double time_tolerance = 0.5;
    bool force = false;
};

std::vector<std::string> split_list(const std::string& s)
{
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

// The options a replay repeats: every one given except those naming this run's own files or its
// length (replay.hpp), in registration order, each once with the values it was given.
ReplayCommand replay_command(const RunArgs& a, const CLI::App& cmd)
{
    ReplayCommand r;
    r.scene = a.scene;
    r.out_dir = a.out;
    for (const CLI::Option* o : cmd.get_options()) {
        const std::string name = o->get_name();
        if (o->count() == 0 || o->get_positional() || name.rfind("--", 0) != 0) continue;
        if (name == "--frames" || name == "--out" || name == "--junit" || name == "--baseline" ||
            name == "--time-tolerance" || name == "--force" || name == "--help")
            continue;
        if (o->get_items_expected_max() == 0) {
            r.options.emplace_back(name, "");
            continue;
        }
        std::string value;
        for (const auto& v : o->results()) value += (value.empty() ? "" : ",") + v;
        r.options.emplace_back(name, value);
    }
    return r;
}

// Every count, or "not measured" when no enabled oracle counts it.
void print_counts(const Scene& scene, const RunTotals& t)
{
    std::string oracles;
    for (const auto& o : scene.oracles) oracles += (oracles.empty() ? "" : ",") + o;
    std::string line;
    for (const MetricInfo& m : kMetrics) {
        const auto v = t.measured_total(m.metric);
        line += (line.empty() ? "" : ", ") +
                (v ? std::to_string(*v) + " " + std::string(m.words) : std::string(m.words) + " not measured");
    }
    std::printf("  oracles %s: %s\n", oracles.empty() ? "none" : oracles.c_str(), line.c_str());
    if (t.detections_measured)
        std::printf("  detections judged: %llu (%s)\n", static_cast<unsigned long long>(t.sum.detections_judged),
                    t.judged_every_detection ? "every broad-phase call of every substep, and the end of each frame"
                    : t.judge_detections_requested
                        ? "the end-of-frame detection only: judging every detection was "
                          "asked, but no enabled oracle judges substep detections"
                        : "the end-of-frame detection only; --judge-detections judges every one");
    else
        std::printf("  detections judged: not measured\n");
}

// Per discrepancy kind present: count, first frame, frames affected, worst frame.
void print_kinds(const RunTotals& t, std::uint64_t max_records)
{
    bool any = false;
    for (std::size_t k = 0; k < t.kinds.size(); ++k) {
        const KindStats& s = t.kinds[k];
        if (s.count == 0) continue;
        if (!any) std::printf("  discrepancies (discrepancies.jsonl):\n");
        any = true;
        std::printf("    %s: %llu in %d frames, first at frame %d, worst frame %d (%llu records)",
                    std::string(name_of(static_cast<oracle::DiscrepancyKind>(k))).c_str(),
                    static_cast<unsigned long long>(s.count), s.frames, s.first_frame, s.worst_frame,
                    static_cast<unsigned long long>(s.worst_records));
        if (s.omitted)
            std::printf("; %llu not written (--max-records %llu), frames %d-%d",
                        static_cast<unsigned long long>(s.omitted), static_cast<unsigned long long>(max_records),
                        s.omitted_first_frame, s.omitted_last_frame);
        std::printf("\n");
    }
    if (!any) std::printf("  discrepancies: none\n");
}

int run(const RunArgs& a, const CLI::App& cmd)
{
    Scene scene = load_scene(a.scene);
    EffectSpec* sc = nullptr;
    for (auto& e : scene.effects)
        if (e.type == EffectType::self_collision) sc = &e;
    if (!a.broadphase.empty() || !a.response.empty() || a.threads > 0) {
        if (!sc)
            throw InputError(a.scene + ": --broadphase/--response/--threads given but the scene declares no "
                                       "self_collision effect");
        if (!a.broadphase.empty()) {
            const auto backend = enum_from_name<BroadphaseBackend>(a.broadphase);
            if (!backend)
                throw InputError("--broadphase: expected " + enum_names_text<BroadphaseBackend>() + ", got '" +
                                 a.broadphase + "'");
            sc->broadphase.backend = *backend;
        }
        if (!a.response.empty()) {
            const auto response = enum_from_name<Response>(a.response);
            if (!response)
                throw InputError("--response: expected " + enum_names_text<Response>() + ", got '" + a.response + "'");
            sc->response = *response;
        }
        if (a.threads > 0) sc->broadphase.threads = a.threads;
    }
    if (cmd.count("--oracle")) {
        scene.oracles.clear();
        for (const auto& o : split_list(a.oracles))
            if (o != "none") scene.oracles.push_back(o);
    }
    if (!a.junit.empty()) check_output_file("--junit", a.junit);
    if (!a.baseline.empty()) check_input_file("--baseline", a.baseline);
    // The gate is resolved before simulating: a gate that could pass on an unmeasured count is exit 2.
    GateRequest gate_request;
    gate_request.gate_flag = a.gate;
    const long long* cli_max[kGateMetrics.size()] = {&a.max_penetrations, &a.max_missed, &a.max_crossings};
    for (std::size_t k = 0; k < kGateMetrics.size(); ++k)
        if (cmd.count(std::string(kGateMetrics[k].option))) gate_request.max[k] = *cli_max[k];
    const GatePlan gate = plan_gate(gate_request, scene.gate, MeasuredSet::of_names(scene.oracles));

    RunOptions opt;
    opt.out_dir = a.out;
    if (cmd.count("--frames")) opt.frames = a.frames;
    opt.export_meshes = a.export_meshes;
    opt.progress = !a.quiet && ::isatty(STDERR_FILENO);
    opt.replay = replay_command(a, cmd);
    if (a.judge_detections) opt.judge_detections = true;
    opt.max_records = a.max_records;
    nlohmann::json baseline;
    if (!a.baseline.empty()) {
        std::ifstream in(a.baseline);
        if (!in) throw InputError(a.baseline + ":0:0: cannot read the baseline summary");
        try {
            baseline = nlohmann::json::parse(in);
        } catch (const nlohmann::json::parse_error& e) {
            throw InputError(a.baseline + ": not valid JSON: " + e.what());
        }
    }
    prepare_output_folder("--out", a.out, run_output_layout(), a.force,
                          a.junit.empty() ? std::vector<std::filesystem::path>{}
                                          : std::vector<std::filesystem::path>{a.junit});
    const RunTotals t = run_scene(scene, opt);
    // Once per run, whatever --quiet says: a frame whose strain limiting stopped at its pass cap
    // has no proof that the limit held (frames.csv: <effect>_capped).
    if (t.capped_frames > 0)
        std::fprintf(stderr,
                     "fixdec: warning: strain limiting stopped at its pass cap in %d of %d frames (first at frame "
                     "%d): the limit is not proven there; raise `iterations` or `substeps` (frames.csv: "
                     "strain_limit*_capped)\n",
                     t.capped_frames, t.frames, t.first_capped_frame);
    const std::vector<std::string> gate_failed = gate_failures(gate, t.counts());

    if (!a.quiet) {
        std::printf("fixdec run %s: %d frames, %u particles, wall %.1f ms, max strain %.4g (limit %.4g)\n",
                    scene.name.c_str(), t.frames, scene.cloth.nx * scene.cloth.ny, t.wall_ms, t.max_strain,
                    scene.cloth.strain_limit);
        if (sc)
            std::printf("  self-collision %s/%s: %llu contacts, %llu candidate tests of %llu (pair reduction %.6f), "
                        "%llu bound violations\n",
                        std::string(name_of(sc->broadphase.backend)).c_str(),
                        std::string(name_of(sc->response)).c_str(), static_cast<unsigned long long>(t.pairs_contact),
                        static_cast<unsigned long long>(t.pairs_candidate),
                        static_cast<unsigned long long>(t.pairs_brute_force),
                        t.pairs_brute_force ? 1.0 - double(t.pairs_candidate) / double(t.pairs_brute_force) : 0.0,
                        static_cast<unsigned long long>(t.bound_violations));
        print_counts(scene, t);
        std::printf("  %s\n", describe_gate(gate).c_str());
        print_kinds(t, a.max_records);
        std::printf("  outputs in %s\n", a.out.c_str());
    }
    std::vector<std::string> regressions;
    if (!a.baseline.empty()) {
        std::ifstream in(std::filesystem::path(a.out) / "summary.json");
        BaselineTolerance tol;
        tol.time = a.time_tolerance;
        regressions = compare_with_baseline(nlohmann::json::parse(in), baseline, tol);
        for (const auto& r : regressions)
            std::fprintf(stderr, "fixdec: regression against %s: %s\n", a.baseline.c_str(), r.c_str());
    }
    std::string gate_message;
    for (const auto& g : gate_failed) gate_message += (gate_message.empty() ? "" : ", ") + g;
    if (!a.junit.empty()) {
        JunitCase jc;
        jc.name = scene.name;
        jc.classname = "fixdec.run";
        jc.seconds = t.wall_ms / 1000.0;
        jc.failed = t.non_finite || !gate_failed.empty() || !regressions.empty();
        if (t.non_finite)
            jc.failure_message = "NaN or Inf in the state";
        else if (!gate_failed.empty())
            jc.failure_message =
                gate_message + " (first violation at frame " + std::to_string(t.first_violation_frame) + ")";
        else if (!regressions.empty())
            jc.failure_message = "regression: " + regressions.front();
        jc.failure_text = t.first_discrepancy;
        write_junit(a.junit, "fixdec-run", {jc});
    }
    if (t.non_finite) {
        std::fprintf(stderr, "fixdec: internal error: the simulation produced NaN or Inf (see discrepancies.jsonl)\n");
        return 3;
    }
    if (!regressions.empty()) return 1;
    if (!gate_failed.empty()) {
        std::fprintf(stderr, "fixdec: gate failed: %s\n", gate_message.c_str());
        return 1;
    }
    return 0;
}
}  // namespace

void register_run(CLI::App& root, CommandAction& action)
{
    auto args = std::make_shared<RunArgs>();
    auto* cmd = root.add_subcommand("run", "Simulate a scene; the oracles judge every frame.\n"
                                           "Writes DIR/summary.json, DIR/frames.csv, DIR/discrepancies.jsonl.");
    cmd->add_option("scene", args->scene, "Scene file (TOML, see README 'Scene format')")->required();
    cmd->add_option("--out", args->out,
                    "Output folder (created if missing). An earlier run's outputs in it are removed first; a folder "
                    "holding other files is refused unless --force")
        ->required();
    cmd->add_flag("--force", args->force, "Write into an --out folder that holds files fixdec did not write");
    cmd->add_option("--frames", args->frames, "Number of frames (default: the scene's time.frames)")
        ->check(CLI::Range(1, 1000000));
    cmd->add_flag("--export-meshes", args->export_meshes, "Write DIR/meshes/frame_NNNNN.obj every frame");
    cmd->add_option("--broadphase", args->broadphase, "Self-collision broad phase (default: the scene's)")
        ->check(CLI::IsMember(broadphase_names()));
    std::vector<std::string> responses;
    for (const std::string_view n : enum_names<Response>()) responses.emplace_back(n);
    cmd->add_option("--response", args->response, "Self-collision response (default: the scene's)")
        ->check(CLI::IsMember(responses));
    cmd->add_option("--threads", args->threads,
                    "Threads for the broad phase and the cgal and contacts oracles (default: the scene's)")
        ->check(CLI::Range(1, 256));
    std::string oracles;
    for (const std::string& n : oracle::oracle_names()) oracles += (oracles.empty() ? "" : ",") + n;
    cmd->add_option("--oracle", args->oracles,
                    "Comma-separated oracles from {" + oracles + "}, or none (default: the scene's)");
    cmd->add_flag("--gate", args->gate,
                  "Exit 1 when a gated count exceeds its maximum. Gated: each metric whose maximum is given and "
                  "each whose oracle is enabled (penetrations: cgal, missed contacts: contacts, crossings: "
                  "continuous); a maximum for a metric whose oracle is off, or a gate with nothing to gate, is "
                  "exit 2. A scene that declares [gate] is gated without this flag (unless its enabled = false); "
                  "--gate turns the gate on either way");
    cmd->add_option("--max-penetrations", args->max_penetrations,
                    "Gate threshold; overrides the scene's [gate] max_penetrations (default: the scene's, else 0)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--max-missed-contacts", args->max_missed,
                    "Gate threshold; overrides the scene's [gate] max_missed_contacts (default: the scene's, else 0)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--max-crossings", args->max_crossings,
                    "Gate threshold; overrides the scene's [gate] max_crossings (default: the scene's, else 0)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--judge-detections", args->judge_detections,
                  "Judge every broad-phase call of every substep against the ground truth, not only the "
                  "end-of-frame one (scene key judge_detections; default false)");
    cmd->add_option("--max-records", args->max_records,
                    "Records per discrepancy kind written to discrepancies.jsonl; the rest are counted in one "
                    "summary record per kind (default 10000)")
        ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()));
    cmd->add_flag("--quiet", args->quiet, "Print nothing on success");
    cmd->add_option("--junit", args->junit,
                    "Write JUnit XML to FILE (its folder must exist): one testcase for this case, failing with its "
                    "first discrepancy");
    cmd->add_option(
        "--baseline", args->baseline,
        "Compare with a stored summary.json; exit 1 on a regression (pair_reduction -0.005, counts 2%, time)");
    cmd->add_option("--time-tolerance", args->time_tolerance, "Allowed relative slow-down against --baseline")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->callback([args, cmd, &action] { action = [args, cmd] { return run(*args, *cmd); }; });
}

}  // namespace fixdec::app
