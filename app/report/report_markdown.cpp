#include "app/report/report_markdown.hpp"

#include "app/report/ladder_plots.hpp"
#include "app/report/measurement_lookup.hpp"
#include "app/report/number_format.hpp"
#include "app/report/rung_costs.hpp"
#include "app/report/seed_figures.hpp"
#include "app/report/seed_tables.hpp"

#include <algorithm>

namespace fixdec::app::report {

std::string plan_frames_text(const SweepPlan& p)
{
    if (p.all_frames > 0) return std::to_string(p.all_frames) + " in every run (--frames)";
    std::string out;
    for (const auto& name : plan_cases(p)) {
        const auto it = p.case_frames.find(name);
        if (it == p.case_frames.end()) continue;
        out += (out.empty() ? "" : ", ") + name + " " + std::to_string(it->second);
    }
    return out.empty() ? "each case's own" : out;
}

MarkdownTable machine_table(const ReportContext& ctx)
{
    MarkdownTable t;
    t.id = "machine";
    t.headers = {"item", "value"};
    const auto& m = ctx.machine;
    t.add_row({"machine (uname)", m.uname});
    t.add_row({"processors (nproc)", std::to_string(m.nproc)});
    t.add_row({"CPU model (/proc/cpuinfo)", m.cpu_model});
    t.add_row({"load average before / after (1, 5, 15 min)", ctx.load_before + " / " + ctx.load_after});
    t.add_row({"fixdec version (FIXDEC_VERSION)", m.fixdec_version});
    t.add_row({"compiler (__VERSION__)", m.compiler});
    t.add_row({"assertions", m.assertions ? "on (not an NDEBUG build: times are pessimistic)" : "off (NDEBUG)"});
    t.add_row({"command", "`" + ctx.command + "`"});
    t.add_row({"started (UTC)", ctx.started_utc});
    std::string costly;
    for (const auto& r : ctx.plan.costly_rungs) costly += (costly.empty() ? "" : " and ") + r;
    t.add_row({"sweep",
               std::to_string(ctx.configurations) + " configurations, " + std::to_string(ctx.runs) +
                   " runs: " + std::to_string(ctx.plan.repeats) + " repeats per configuration (" + costly +
                   ": 1; the backends group: " + std::to_string(std::min(ctx.plan.repeats, ctx.plan.backend_repeats)) +
                   "); the first repeat runs under the oracles, the others time the engine alone" +
                   (ctx.plan.quick ? " (--quick)" : "")});
    t.add_row({"frames per run", plan_frames_text(ctx.plan)});
    t.add_row({"sweep wall time", fixed(ctx.wall_s, 1) + " s (" + fixed(ctx.wall_s / 60.0, 1) + " min)"});
    return t;
}

MarkdownTable verdict_table(const std::string& id, const std::vector<ClaimVerdict>& vs)
{
    MarkdownTable t;
    t.id = id;
    t.headers = {"claim", "where", "measured", "verdict"};
    for (const auto& v : vs) t.add_row({v.claim, v.source, v.measured, "**" + verdict_name(v.verdict) + "**"});
    return t;
}

MarkdownTable exponent_table(const std::vector<Measurement>& all)
{
    MarkdownTable t;
    t.id = "exponents";
    t.headers = {"case",
                 "backend",
                 "sizes (particles)",
                 "broad-phase exponent",
                 "frame exponent",
                 "broad-phase ms at the largest size (median)"};
    t.aligns = {Align::Left, Align::Left, Align::Left, Align::Right, Align::Right, Align::Right};
    for (const auto& c : size_cases_in(all))
        for (const auto& b : backends_in(select(all, {"backends", c, "", ""}))) {
            const auto ms = select(all, {"backends", c, b, ""});
            std::string sizes;
            const Measurement* largest = nullptr;
            for (const auto* m : ms) {
                sizes += (sizes.empty() ? "" : ", ") + std::to_string(m->particles);
                if (!largest || m->particles > largest->particles) largest = m;
            }
            t.add_row({c, b, sizes, exponent_text(size_exponent(all, c, b, true)),
                       exponent_text(size_exponent(all, c, b, false)),
                       largest ? fixed(largest->broadphase().median) : ""});
        }
    return t;
}

MarkdownTable knobs_table(const std::vector<Measurement>& all)
{
    MarkdownTable t;
    t.id = "knobs";
    t.headers = {"case",
                 "backend",
                 "response",
                 "substeps",
                 "k",
                 "frame ms (min / median / max)",
                 "self-collision ms (median)",
                 "penetrations / frame",
                 "missed contacts / frame",
                 "max strain"};
    t.aligns = {Align::Left,  Align::Left,  Align::Left,  Align::Right, Align::Right,
                Align::Right, Align::Right, Align::Right, Align::Right, Align::Right};
    for (const auto* m : select(all, {"knobs", "", "", ""}))
        t.add_row({m->config.case_name, m->config.backend, m->config.response, std::to_string(m->config.substeps),
                   std::to_string(m->config.k), min_median_max(m->frame()), fixed(m->collision().median),
                   sig3(m->penetrations_per_frame()), sig3(m->missed_per_frame()), fixed(m->max_strain, 4)});
    return t;
}

MarkdownTable sweep_table(const std::vector<Measurement>& all)
{
    MarkdownTable t;
    t.id = "sweep";
    t.headers = {"configuration",
                 "particles",
                 "frames",
                 "frame ms (min / median / max)",
                 "self-collision ms (median)",
                 "broad phase ms (median)",
                 "oracle ms (median)",
                 "penetrations / frame",
                 "crossings / frame",
                 "missed / frame",
                 "pair_reduction",
                 "bound violations",
                 "max strain",
                 "strain-limit pass cap hit (frames)",
                 "oracles",
                 "repeatable"};
    t.aligns.assign(t.headers.size(), Align::Right);
    t.aligns[0] = Align::Left;
    for (const auto& m : all) {
        int capped = 0;
        for (const auto& h : m.pass_caps) capped = std::max(capped, h.frames);
        std::string oracles;
        for (const auto& o : m.oracle_names()) oracles += (oracles.empty() ? "" : ", ") + o;
        double oracle = 0.0;
        for (const auto& o : m.oracle_names()) oracle += m.oracle(o).median;
        t.add_row({"`" + m.config.id() + "`", std::to_string(m.particles), std::to_string(m.frames_run),
                   min_median_max(m.frame()), fixed(m.collision().median), fixed(m.broadphase().median), fixed(oracle),
                   sig3(m.penetrations_per_frame()), sig3(m.crossings_per_frame()), sig3(m.missed_per_frame()),
                   fixed(m.pair_reduction, 6), count(m.counts.bound_violations), fixed(m.max_strain, 4),
                   capped > 0 ? "**" + std::to_string(capped) + "**" : "0", oracles.empty() ? "none" : oracles,
                   m.repeatable ? "yes" : "**no**"});
    }
    return t;
}

std::vector<std::string> absolute_time_remarks(const std::vector<Measurement>& all)
{
    std::vector<std::string> out;
    std::vector<double> ratios;
    for (const auto& r : seed_table_1())
        if (const Measurement* m = find_one(all, {"seed", r.case_name, r.backend, r.response}))
            if (r.seed_ms > 0) ratios.push_back(m->collision().median / r.seed_ms);
    if (!ratios.empty()) {
        const Spread s = spread_of(ratios);
        out.push_back("Our Table I self-collision times are " + sig3(s.min) + "x to " + sig3(s.max) +
                      "x the seed's. The seed names neither its machine nor its cloth size, so absolute times are not "
                      "comparable; the verdicts use ratios measured within this one run.");
    }
    double t1_max = 0.0, t2_min = 1e300;
    for (const auto& r : seed_table_1()) t1_max = std::max(t1_max, r.seed_ms);
    for (const auto& r : seed_table_2_rows()) t2_min = std::min(t2_min, r.seed_ms);
    const SeedAverages a;
    if (t2_min > t1_max && a.fixdec_ms < a.pcm_brute_ms)
        out.push_back("The seed's own tables do not agree with each other: every FixDeC row of Table II (" +
                      fixed(t2_min, 0) + " ms and up) is slower than every no-cluster row of Table I (" +
                      fixed(t1_max, 0) + " ms at most), while Table II's averages put FixDeC (" +
                      fixed(a.fixdec_ms, 0) + " ms) below no clusters (" + fixed(a.pcm_brute_ms, 0) + " and " +
                      fixed(a.im_brute_ms, 0) +
                      " ms). Our tables compare each row with its own brute-force run instead.");
    return out;
}

std::string image(const PlotFile& p) { return "![" + p.title + "](" + p.file + ")\n\n" + p.caption + "\n\n"; }

namespace {
const PlotFile* plot_named(const std::vector<PlotFile>& plots, const std::string& file)
{
    for (const auto& p : plots)
        if (p.file == file) return &p;
    return nullptr;
}

std::string list(const std::vector<std::string>& lines)
{
    std::string o;
    for (const auto& l : lines) o += "- " + l + "\n";
    return o + "\n";
}

// The ladder's sections: the frontier per size, the cost of each rung, the motion, the pass caps
// and the substeps dial.
std::string ladder_sections(const ReportContext& ctx, const std::vector<Measurement>& all,
                            const std::vector<PlotFile>& plots)
{
    const std::string base = ctx.plan.base_rung;
    std::string o = "## What accuracy costs in time\n\n";
    o += "The ladder: every shipped case with the rungs PCM, IM, proximity (repulsion within the thickness, then "
         "ccd) and ccd (continuous collision, impulses, rigid impact zones), on the `" +
         ctx.plan.ladder_backend +
         "` broad phase, at the case's own grid, plus the size group (two cases on smaller grids). Errors are what "
         "the exact oracles found: intersecting triangle pairs (penetrations) and vertex-face or edge-edge "
         "crossings within a frame's substeps (crossings). Frame time is the engine's: integration and every "
         "effect, without the oracles (the continuous oracle checks each substep inside the step; its time is "
         "not the engine's).\n\n";
    o += list(ladder_summary(all, base));
    o += "### How long each case runs, and why\n\n";
    o += "Each case runs up to where it has crumpled; the frames at which " + base +
         "'s run first touched itself, first penetrated and first crossed are measured here (the same in every "
         "run of a trajectory).\n\n" +
         render_markdown_table(case_frames_table(all, base)) + "\n";
    o += "### The frontier per cloth size\n\n";
    for (int grid : frontier_grids(all))
        if (const PlotFile* p =
                plot_named(plots, "frontier_" + std::to_string(grid) + "x" + std::to_string(grid) + ".svg"))
            o += image(*p);
    o += "### Each rung's frame time against " + base + "'s, in the same run\n\n";
    o += "\"No measurable difference\": both responses take under " + percent(kMeasurableShare, 0) +
         " of their frames, so what differs between the two frames is not the response (broad phase, strain "
         "limiting and noise). Repeats: " +
         std::to_string(ctx.plan.repeats) + " for the cheap rungs, 1 for the costly ones (";
    std::string costly;
    for (const auto& r : ctx.plan.costly_rungs) costly += (costly.empty() ? "" : ", ") + r;
    o += costly + "), whose single run is the one the oracles judged.\n\n";
    o += render_markdown_table(rung_ratio_table(all, base)) + "\n";
    o += "### Where each rung's frame goes\n\n";
    o += "Shares of the engine's frame (medians of the repeats), with the ccd counters of frames.csv: impulse "
         "iterations (detection and impulse passes), impact zones formed, and the largest zone in particles "
         "(`impulse_iterations`, `impact_zones`, `impact_zone_max_particles`; per frame, largest over the "
         "run).\n\n" +
         render_markdown_table(rung_cost_table(all, base)) + "\n";
    if (const PlotFile* p = plot_named(plots, "stage_shares.svg")) o += image(*p);

    o += "## Motion: each rung beside " + base + "\n\n";
    o += "Zero penetrations must not be bought by freezing the cloth: a rigid impact zone that swallows much of it "
         "turns cloth into a rigid body. Per case, the largest distance between the rung's centre of mass and " +
         base +
         "'s in any frame (relative to the cloth's larger side), the ratio of their mean kinetic energies over "
         "the run (frames.csv `com_x`, `com_y`, `com_z`, `kinetic_energy`), and the largest impact zone as a share "
         "of the particles.\n\n" +
         render_markdown_table(motion_table(all, base)) + "\n";
    for (const auto& c : motion_cases(all)) {
        o += "### " + c + "\n\n";
        if (const PlotFile* p = plot_named(plots, "motion_" + c + ".svg")) o += image(*p);
        if (const PlotFile* p = plot_named(plots, "energy_" + c + ".svg")) o += image(*p);
    }

    o += "## Strain limiting at its pass cap\n\n";
    const auto caps = pass_cap_table(all);
    o += caps.rows.empty()
             ? "No run's strain limiting reached its pass cap: every stage stopped because every stretch spring was "
               "within the limit.\n\n"
             : "These runs reached a strain-limiting stage's pass cap (the `iterations` of a `strain_limit` effect; "
               "frames.csv `<stage>_capped` above 0) in some frames: there the limiter stopped at its cap, "
               "not because every spring was within the limit (max strain shows by how much it was missed).\n\n" +
                   render_markdown_table(caps) + "\n";

    o += "## What the substeps dial measures\n\n";
    o += render_markdown_table(substeps_table(all)) + "\n";
    o += list(substeps_remarks(all));
    return o;
}
}  // namespace

std::string render_report_markdown(const ReportContext& ctx, const std::vector<Measurement>& all,
                                   const std::vector<PlotFile>& plots)
{
    std::string o;
    o += "# What accuracy costs in time\n\n";
    o += "Generated by `fixdec report` (app/report_command.cpp) from the measurements in [sweep.json](sweep.json); "
         "every number and every verdict below is computed from them (`fixdec report --from sweep.json` renders "
         "this file again, byte for byte).";
    if (ctx.plan.quick)
        o += " **This is a --quick sweep** (few frames, small grids): it checks the machinery, not the claims.";
    o += "\n\n## Machine and build\n\n" + render_markdown_table(machine_table(ctx)) + "\n";
    o += ladder_sections(ctx, all, plots);

    const auto claims = judge_seed_claims(all);
    o += "## The seed's claims, tested\n\n";
    o += "Each claim of the seed paper against what the oracles and timers measured in this sweep. Times are the "
         "self-collision time per frame (broad phase in every substep, the response, and the end-of-frame detection), "
         "median of the repeats; \"beyond the repeat spread\" means the fastest repeat of one is slower than the "
         "slowest of the other, and \"no measurable difference\" that both responses take under 1% of their frames. "
         "\"Not tested\": the cloth never touched itself in the runs behind the claim. Penetrations are "
         "intersecting non-adjacent triangle pairs (exact CGAL predicates), counted per frame (for the seed and "
         "backends runs, from the ladder run of the same trajectory); missed contacts are particle pairs closer "
         "than the thickness that the engine's broad phase did not return.\n\n";
    o += render_markdown_table(verdict_table("claims", claims)) + "\n";
    o += "### Where our figures disagree with the paper\n\n";
    int disagreements = 0;
    for (const auto& v : claims)
        if (v.verdict == Verdict::Disagrees || v.verdict == Verdict::Partly || v.verdict == Verdict::Unconfirmed) {
            ++disagreements;
            const std::string lead = v.verdict == Verdict::Partly ? "only partly. "
                                     : v.verdict == Verdict::Unconfirmed
                                         ? "not confirmed: no difference beyond the repeat spread. "
                                         : "no. ";
            o += "- **" + v.claim + "** (" + v.source + "): " + lead + v.measured + ".\n";
        }
    if (disagreements == 0) o += "- Nowhere: no claim tested here is contradicted by these measurements.\n";
    for (const auto& r : absolute_time_remarks(all)) o += "- " + r + "\n";
    o += "\n### Checks of the harness itself\n\n" + render_markdown_table(verdict_table("checks", judge_harness(all))) +
         "\n";

    o += "## Table I reproduced: PCM against IM without clusters\n\n";
    o += "The seed's rows with its average times; ours are brute force (\"Spherical Cluster: No\") on the case that "
         "reproduces each scene.\n\n" +
         render_markdown_table(seed_table_1_reproduced(all)) + "\n";
    o += "## Table II reproduced: FixDeC with PCM and IM, against brute force\n\n";
    o += "The FixDeC columns use the project's cull (`fixdec`) and, when measured, the seed-faithful one "
         "(`fixdec-seed`); \"brute / fixdec\" is the speed-up against brute force in the same run.\n\n" +
         render_markdown_table(seed_table_2_reproduced(all)) + "\n";

    o += "## Scaling with cloth size: the broad phases\n\n";
    o += "Least-squares slopes of log(time) on log(particles) over the backends group (broad phase alone, and the "
         "whole engine frame).\n\n" +
         render_markdown_table(exponent_table(all)) + "\n";
    for (const auto& c : size_cases_in(all)) {
        if (const PlotFile* p = plot_named(plots, "pair_reduction_" + c + ".svg")) o += image(*p);
        if (const PlotFile* p = plot_named(plots, "time_vs_size_" + c + ".svg")) o += image(*p);
    }
    o += "## The other dials: substeps and k\n\n";
    o += "More substeps per frame should remove errors at a cost; k changes FixDeC's cluster size, never its "
         "result.\n\n" +
         render_markdown_table(knobs_table(all)) + "\n";
    o += "## Every configuration\n\n";
    o += "Configuration ids read group/case/grid/backend/response/substeps/k/frames. Frame ms is the engine's frame "
         "(integration and every effect, without the oracles). The oracles column names the judged run's oracles: "
         "the seed, backends and k runs judge only their detections (`contacts`), as their trajectory is the one "
         "another run judged (the harness check above compares the trajectories).\n\n" +
         render_markdown_table(sweep_table(all)) + "\n";
    o += "## Reproducing\n\n";
    o += "`" + ctx.command +
         "` (add `--keep-runs` to keep every run's summary.json, frames.csv, discrepancies.jsonl and "
         "scene.toml under DIR/runs/). The response rungs come from app/report/response_rungs.hpp, the backends from "
         "`broadphase_names()`, the sweep from app/report/sweep_definition.hpp.\n";
    return o;
}

}  // namespace fixdec::app::report
