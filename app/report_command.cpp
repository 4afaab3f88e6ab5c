// `fixdec report --out DIR`: what accuracy costs in time. Runs the sweep of
// app/report/sweep_definition.hpp under the oracles, then writes DIR/README.md (tables, the
// seed's Tables I and II beside ours, computed verdicts on the seed's claims), the SVG figures
// and DIR/sweep.json. The report's modules live in app/report/ as headers: app/CMakeLists.txt
// compiles only app/*.cpp, and this file is their one translation unit.
#include "app/commands.hpp"
#include "app/path_checks.hpp"
#include "app/report/config_runner.hpp"
#include "app/report/machine_info.hpp"
#include "app/report/number_format.hpp"
#include "app/report/report_context.hpp"
#include "app/report/report_markdown.hpp"
#include "app/report/report_plots.hpp"
#include "app/report/sweep_definition.hpp"
#include "app/report/sweep_json.hpp"
#include "core/io/atomic_file.hpp"
#include "core/scene/scene.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>

namespace fixdec::app {

namespace {
namespace fs = std::filesystem;

struct ReportArgs {
    std::string out;
    std::string cases = "cases";
    bool quick = false;
    int repeats = 0;
    int frames = 0;
    bool keep_runs = false;
    std::string from;
};

std::string utc_now()
{
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return b;
}

std::map<std::string, Scene> load_cases(const fs::path& dir, const report::SweepPlan& plan)
{
    if (!fs::is_directory(dir))
        throw InputError("--cases: '" + dir.string() + "' is not a directory (pass --cases <source>/cases)");
    std::map<std::string, Scene> out;
    for (const auto& n : report::plan_cases(plan)) {
        const fs::path p = dir / (n + ".toml");
        if (!fs::is_regular_file(p))
            throw InputError("--cases: '" + p.string() + "' not found (the report needs " + n + ")");
        out.emplace(n, load_scene(p.string()));
    }
    return out;
}

// Runs the sweep; prints one line per configuration as it finishes.
report::StoredSweep run_sweep(const ReportArgs& a, const CLI::App& cmd, const fs::path& out)
{
    using namespace report;
    SweepPlan plan = a.quick ? quick_plan() : full_plan();
    if (cmd.count("--repeats")) plan.repeats = a.repeats;
    if (cmd.count("--frames")) set_all_frames(plan, a.frames);

    const auto cases = load_cases(a.cases, plan);
    std::vector<CaseDefaults> defaults;
    for (const auto& [name, s] : cases) {
        const EffectSpec* sc = s.find_effect(EffectType::self_collision);
        defaults.push_back({name, s.cloth.nx, s.time.substeps, sc ? sc->broadphase.k : 2, s.time.frames});
    }
    const auto configs = build_sweep(plan, defaults);
    // Every configuration's scene is built and validated before the first run, so bad input stops
    // the report at once rather than after minutes of measuring.
    std::vector<Scene> scenes;
    for (const auto& c : configs) scenes.push_back(configured_scene(cases.at(c.case_name), c));

    fs::create_directories(out);
    StoredSweep sweep;
    ReportContext& ctx = sweep.context;
    ctx.machine = read_machine_info();
    ctx.command = invocation();
    ctx.started_utc = utc_now();
    ctx.load_before = read_load_average();
    ctx.plan = plan;
    ctx.configurations = static_cast<int>(configs.size());
    ctx.runs = 0;
    for (const auto& c : configs) ctx.runs += c.repeats;
    std::printf("fixdec report: %zu configurations, %d runs%s\n", configs.size(), ctx.runs,
                plan.quick ? " (quick)" : "");
    std::fflush(stdout);

    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < configs.size(); ++i) {
        const fs::path scratch = out / "runs" / std::to_string(i + 1);
        sweep.measurements.push_back(
            run_configuration(configs[i], scenes[i], configs[i].repeats, scratch, a.keep_runs));
        const auto& m = sweep.measurements.back();
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("[%zu/%zu %.0f s] %s: frame %s ms, self-collision %s ms, %s penetrations + %s crossings + %s "
                    "missed per frame\n",
                    i + 1, configs.size(), elapsed, configs[i].id().c_str(), fixed(m.frame().median).c_str(),
                    fixed(m.collision().median).c_str(), sig3(m.penetrations_per_frame()).c_str(),
                    sig3(m.crossings_per_frame()).c_str(), sig3(m.missed_per_frame()).c_str());
        for (const auto& h : m.pass_caps)
            std::printf("  warning: %s ran its cap of %d passes in %d of %d frames (first: frame %d)\n",
                        h.stage.c_str(), h.cap, h.frames, m.frames_run, h.first_frame);
        std::fflush(stdout);
    }
    ctx.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ctx.load_after = read_load_average();
    if (!a.keep_runs) {
        std::error_code ec;
        fs::remove(out / "runs", ec);  // only when empty
    }
    return sweep;
}

report::StoredSweep read_stored_sweep(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw InputError("--from: cannot read '" + path + "'");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(path + ": not valid JSON: " + e.what());
    }
    auto s = report::read_sweep_json(j, path);
    s.context.rendered_by = invocation();
    return s;
}

int run(const ReportArgs& a, const CLI::App& cmd)
{
    using namespace report;
    const fs::path out(a.out);
    check_output_folder("--out", out);
    if (!a.from.empty())
        check_input_file("--from", a.from);
    else
        check_input_folder("--cases", a.cases);
    const StoredSweep sweep = a.from.empty() ? run_sweep(a, cmd, out) : read_stored_sweep(a.from);
    fs::create_directories(out);
    const auto plots = report_plots(sweep.measurements);
    for (const auto& p : plots) write_file_atomic(out / p.file, p.svg);
    write_file_atomic(out / "sweep.json", sweep_json(sweep.context, sweep.measurements).dump(1) + "\n");
    write_file_atomic(out / "README.md", render_report_markdown(sweep.context, sweep.measurements, plots));
    std::printf("fixdec report: %d configurations, %d runs in %.1f s (%.1f min); report in %s/README.md\n",
                sweep.context.configurations, sweep.context.runs, sweep.context.wall_s, sweep.context.wall_s / 60.0,
                a.out.c_str());
    return 0;
}
}  // namespace

void register_report(CLI::App& root, CommandAction& action)
{
    auto a = std::make_shared<ReportArgs>();
    auto* cmd =
        root.add_subcommand("report", "What accuracy costs in time: a sweep over cases, broad phases, response rungs,\n"
                                      "substeps and FixDeC's k under the oracles; writes DIR/README.md (tables, the\n"
                                      "seed's claims tested), SVG figures and DIR/sweep.json.");
    cmd->add_option("--out", a->out, "Output folder (created if missing)")->required();
    auto* cases = cmd->add_option("--cases", a->cases, "Folder with the case files")->capture_default_str();
    auto* quick = cmd->add_flag("--quick", a->quick,
                                "A small sweep (a few seconds): 12 frames, 8x8..16x16 grids, three backends");
    auto* repeats =
        cmd->add_option("--repeats", a->repeats,
                        "Runs per configuration of the cheap rungs (default 3, --quick 2; proximity and ccd: 1)")
            ->check(CLI::Range(1, 100));
    auto* frames =
        cmd->add_option("--frames", a->frames,
                        "Frames of every run (default: per case, up to where it has crumpled; see reports/README.md)")
            ->check(CLI::Range(1, 100000));
    auto* keep = cmd->add_flag("--keep-runs", a->keep_runs, "Keep every run's outputs under DIR/runs/");
    cmd->add_option("--from", a->from, "Render the report from a stored sweep.json instead of running the sweep")
        ->excludes(quick)
        ->excludes(repeats)
        ->excludes(frames)
        ->excludes(cases)
        ->excludes(keep);
    cmd->callback([a, cmd, &action] { action = [a, cmd] { return run(*a, *cmd); }; });
}

}  // namespace fixdec::app
