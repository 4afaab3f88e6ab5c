// sweep.json: every measurement of a report, each repeat's times included, with the context it
// was measured in, so any table or plot can be recomputed without running the sweep again.
#pragma once

#include "app/report/measurement.hpp"
#include "app/report/report_context.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace fixdec::app::report {

inline nlohmann::json spread_json(const Spread& s)
{
    return {{"min", s.min}, {"median", s.median}, {"max", s.max}, {"mean", s.mean}, {"count", s.count}};
}

inline nlohmann::json measurement_json(const Measurement& m)
{
    const auto& c = m.config;
    nlohmann::json j;
    j["id"] = c.id();
    j["group"] = c.group;
    j["case"] = c.case_name;
    j["grid"] = c.grid;
    j["particles"] = m.particles;
    j["backend"] = c.backend;
    j["response"] = c.response;
    j["substeps"] = c.substeps;
    j["k"] = c.k;
    j["frames"] = c.frames;
    j["frames_run"] = m.frames_run;
    j["thickness"] = m.thickness;
    j["max_strain"] = m.max_strain;
    j["strain_limit"] = m.strain_limit;
    j["pair_reduction"] = m.pair_reduction;
    j["repeatable"] = m.repeatable;
    j["counts"] = {{"penetrations", m.counts.penetrations},
                   {"missed_contacts", m.counts.missed_contacts},
                   {"bound_violations", m.counts.bound_violations},
                   {"pairs_candidate", m.counts.pairs_candidate},
                   {"pairs_brute_force", m.counts.pairs_brute_force},
                   {"pairs_contact", m.counts.pairs_contact},
                   {"proximity_pairs", m.counts.proximity_pairs},
                   {"oracle_disagreements", m.counts.oracle_disagreements},
                   {"non_finite", m.counts.non_finite}};
    j["per_frame"] = {{"penetrations", m.penetrations_per_frame()}, {"missed_contacts", m.missed_per_frame()}};
    nlohmann::json t;
    t["frame"] = spread_json(m.frame());
    t["self_collision"] = spread_json(m.collision());
    t["broad_phase"] = spread_json(m.broadphase());
    t["response"] = spread_json(m.response());
    t["effects"] = spread_json(m.effects());
    nlohmann::json o = nlohmann::json::object();
    for (const auto& name : m.oracle_names()) o[name] = spread_json(m.oracle(name));
    t["oracles"] = o;
    j["ms_per_frame"] = t;
    nlohmann::json reps = nlohmann::json::array();
    for (const auto& r : m.repeats) {
        nlohmann::json rj = {{"frame_ms", r.frame_ms},       {"self_collision_ms", r.collision_ms},
                             {"broad_phase_ms", r.broadphase_ms}, {"response_ms", r.response_ms},
                             {"effects_ms", r.effects_ms},   {"wall_ms", r.wall_ms}};
        for (const auto& [name, ms] : r.oracle_ms) rj["oracle_" + name + "_ms"] = ms;
        reps.push_back(rj);
    }
    j["repeats"] = reps;
    return j;
}

inline nlohmann::json sweep_json(const ReportContext& ctx, const std::vector<Measurement>& all)
{
    nlohmann::json j;
    j["fixdec_version"] = ctx.machine.fixdec_version;
    j["compiler"] = ctx.machine.compiler;
    j["assertions"] = ctx.machine.assertions;
    j["machine"] = {{"uname", ctx.machine.uname}, {"nproc", ctx.machine.nproc}, {"cpu_model", ctx.machine.cpu_model},
                    {"load_average_before", ctx.load_before}, {"load_average_after", ctx.load_after}};
    j["command"] = ctx.command;
    j["started_utc"] = ctx.started_utc;
    j["quick"] = ctx.plan.quick;
    j["repeats"] = ctx.plan.repeats;
    j["frames"] = {{"seed", ctx.plan.seed_frames}, {"size", ctx.plan.size_frames}, {"knobs", ctx.plan.knob_frames}};
    j["configuration_count"] = ctx.configurations;
    j["wall_s"] = ctx.wall_s;
    j["runs"] = ctx.runs;
    nlohmann::json c = nlohmann::json::array();
    for (const auto& m : all) c.push_back(measurement_json(m));
    j["configurations"] = c;
    return j;
}

} // namespace fixdec::app::report
