#include "app/report/sweep_json.hpp"

#include "core/types.hpp"

namespace fixdec::app::report {

namespace {
nlohmann::json optional_json(std::optional<double> v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json spread_json(const Spread& s)
{
    return {{"min", s.min}, {"median", s.median}, {"max", s.max}, {"mean", s.mean}, {"count", s.count}};
}

nlohmann::json measurement_json(const Measurement& m)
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
    j["oracles"] = c.oracles;
    j["repeats_planned"] = c.repeats;
    j["motion_kept"] = c.motion;
    j["frames_run"] = m.frames_run;
    j["thickness"] = m.thickness;
    j["max_strain"] = m.max_strain;
    j["strain_limit"] = m.strain_limit;
    j["pair_reduction"] = m.pair_reduction;
    j["repeatable"] = m.repeatable;
    j["counts"] = counts_to_json(m.counts);
    j["cloth_extent"] = m.cloth_extent;
    nlohmann::json counters = nlohmann::json::array();  // in the measurement's order
    for (const auto& [name, v] : m.counters) counters.push_back({name, v});
    j["counters_per_frame"] = counters;
    j["impact_zone_max_particles"] = m.impact_zone_max_particles;
    j["first_frame"] = {{"contact", m.first_contact_frame},
                        {"penetration", m.first_penetration_frame},
                        {"crossing", m.first_crossing_frame}};
    nlohmann::json caps = nlohmann::json::array();
    for (const auto& h : m.pass_caps)
        caps.push_back({{"stage", h.stage}, {"cap", h.cap}, {"frames", h.frames}, {"first_frame", h.first_frame}});
    j["pass_cap_hits"] = caps;
    nlohmann::json motion = nlohmann::json::array();
    for (const auto& f : m.motion) motion.push_back({f.com[0], f.com[1], f.com[2], f.kinetic_energy});
    j["motion"] = motion;  // per frame: com_x, com_y, com_z, kinetic_energy
    j["trajectory"] = m.trajectory;
    j["per_frame"] = {{"penetrations", optional_json(m.penetrations_per_frame())},
                      {"missed_contacts", optional_json(m.missed_per_frame())}};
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
        nlohmann::json rj = {
            {"frame_ms", r.frame_ms},       {"self_collision_ms", r.collision_ms}, {"broad_phase_ms", r.broadphase_ms},
            {"response_ms", r.response_ms}, {"effects_ms", r.effects_ms},          {"wall_ms", r.wall_ms}};
        for (const auto& [name, ms] : r.oracle_ms) rj["oracle_" + name + "_ms"] = ms;
        nlohmann::json stages = nlohmann::json::array();
        for (const auto& [name, ms] : r.stage_ms) stages.push_back({name, ms});
        rj["stage_ms"] = stages;
        reps.push_back(rj);
    }
    j["repeats"] = reps;
    return j;
}

nlohmann::json sweep_json(const ReportContext& ctx, const std::vector<Measurement>& all)
{
    nlohmann::json j;
    j["fixdec_version"] = ctx.machine.fixdec_version;
    j["compiler"] = ctx.machine.compiler;
    j["assertions"] = ctx.machine.assertions;
    j["machine"] = {{"uname", ctx.machine.uname},
                    {"nproc", ctx.machine.nproc},
                    {"cpu_model", ctx.machine.cpu_model},
                    {"load_average_before", ctx.load_before},
                    {"load_average_after", ctx.load_after}};
    j["command"] = ctx.command;
    j["started_utc"] = ctx.started_utc;
    j["quick"] = ctx.plan.quick;
    j["repeats"] = ctx.plan.repeats;
    j["costly_rungs"] = ctx.plan.costly_rungs;
    j["backend_repeats"] = ctx.plan.backend_repeats;
    j["frames"] = {{"all", ctx.plan.all_frames}, {"per_case", ctx.plan.case_frames}};
    j["configuration_count"] = ctx.configurations;
    j["wall_s"] = ctx.wall_s;
    j["runs"] = ctx.runs;
    nlohmann::json c = nlohmann::json::array();
    for (const auto& m : all) c.push_back(measurement_json(m));
    j["configurations"] = c;
    return j;
}

StoredSweep read_sweep_json(const nlohmann::json& j, const std::string& name)
{
    StoredSweep s;
    try {
        auto& c = s.context;
        c.machine.fixdec_version = j.at("fixdec_version").get<std::string>();
        c.machine.compiler = j.at("compiler").get<std::string>();
        c.machine.assertions = j.at("assertions").get<bool>();
        const auto& m = j.at("machine");
        c.machine.uname = m.at("uname").get<std::string>();
        c.machine.nproc = m.at("nproc").get<long>();
        c.machine.cpu_model = m.at("cpu_model").get<std::string>();
        c.load_before = m.at("load_average_before").get<std::string>();
        c.load_after = m.at("load_average_after").get<std::string>();
        c.command = j.at("command").get<std::string>();
        c.started_utc = j.at("started_utc").get<std::string>();
        c.plan.quick = j.at("quick").get<bool>();
        c.plan.repeats = j.at("repeats").get<int>();
        c.plan.costly_rungs = j.at("costly_rungs").get<std::vector<std::string>>();
        c.plan.backend_repeats = j.at("backend_repeats").get<int>();
        c.plan.all_frames = j.at("frames").at("all").get<int>();
        c.plan.case_frames = j.at("frames").at("per_case").get<std::map<std::string, int>>();
        c.wall_s = j.at("wall_s").get<double>();
        c.runs = j.at("runs").get<int>();
        for (const auto& cj : j.at("configurations")) {
            Measurement me;
            me.config = {cj.at("group").get<std::string>(),
                         cj.at("case").get<std::string>(),
                         cj.at("grid").get<int>(),
                         cj.at("backend").get<std::string>(),
                         cj.at("response").get<std::string>(),
                         cj.at("substeps").get<int>(),
                         cj.at("k").get<int>(),
                         cj.at("frames").get<int>(),
                         cj.at("oracles").get<std::vector<std::string>>(),
                         cj.at("repeats_planned").get<int>(),
                         cj.at("motion_kept").get<bool>()};
            me.particles = cj.at("particles").get<int>();
            me.frames_run = cj.at("frames_run").get<int>();
            me.thickness = cj.at("thickness").get<double>();
            me.max_strain = cj.at("max_strain").get<double>();
            me.strain_limit = cj.at("strain_limit").get<double>();
            me.pair_reduction = cj.at("pair_reduction").get<double>();
            me.repeatable = cj.at("repeatable").get<bool>();
            const std::string where = name + ": configuration " + std::to_string(s.measurements.size() + 1);
            me.counts = counts_from_json(cj.at("counts"), where);
            me.cloth_extent = cj.at("cloth_extent").get<double>();
            for (const auto& cv : cj.at("counters_per_frame"))
                me.counters.emplace_back(cv.at(0).get<std::string>(), cv.at(1).get<double>());
            me.impact_zone_max_particles = cj.at("impact_zone_max_particles").get<std::uint64_t>();
            me.first_contact_frame = cj.at("first_frame").at("contact").get<int>();
            me.first_penetration_frame = cj.at("first_frame").at("penetration").get<int>();
            me.first_crossing_frame = cj.at("first_frame").at("crossing").get<int>();
            for (const auto& h : cj.at("pass_cap_hits"))
                me.pass_caps.push_back({h.at("stage").get<std::string>(), h.at("cap").get<int>(),
                                        h.at("frames").get<int>(), h.at("first_frame").get<int>()});
            for (const auto& f : cj.at("motion")) {
                if (f.size() != 4) throw InputError(where + ": motion: expected [com_x, com_y, com_z, kinetic_energy]");
                me.motion.push_back({{f[0].get<double>(), f[1].get<double>(), f[2].get<double>()}, f[3].get<double>()});
            }
            me.trajectory = cj.at("trajectory").get<std::string>();
            const auto oracles = cj.at("ms_per_frame").at("oracles");
            for (const auto& rj : cj.at("repeats")) {
                RepeatTiming r;
                r.frame_ms = rj.at("frame_ms").get<double>();
                r.collision_ms = rj.at("self_collision_ms").get<double>();
                r.broadphase_ms = rj.at("broad_phase_ms").get<double>();
                r.response_ms = rj.at("response_ms").get<double>();
                r.effects_ms = rj.at("effects_ms").get<double>();
                r.wall_ms = rj.at("wall_ms").get<double>();
                for (const auto& [oracle, spread] : oracles.items())
                    r.oracle_ms.emplace_back(oracle, rj.at("oracle_" + oracle + "_ms").get<double>());
                for (const auto& st : rj.at("stage_ms"))
                    r.stage_ms.emplace_back(st.at(0).get<std::string>(), st.at(1).get<double>());
                me.repeats.push_back(std::move(r));
            }
            s.measurements.push_back(std::move(me));
        }
        c.configurations = static_cast<int>(s.measurements.size());
    } catch (const nlohmann::json::exception& e) {
        throw InputError(name + ": not a sweep.json of fixdec report: " + e.what());
    }
    return s;
}

}  // namespace fixdec::app::report
