#include "app/run_job.hpp"

#include "app/progress_bar.hpp"
#include "core/engine/engine.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/mesh_export.hpp"
#include "oracle/oracle.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace fixdec::app {

namespace {
using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double, std::milli>(b - a).count();
}

// A stream written under a temporary name and renamed into place by commit(): readers never see
// a half-written file, and a failed run leaves only the temporary behind.
class StagedFile {
public:
    // An empty path discards everything written (in-memory judging).
    explicit StagedFile(std::filesystem::path path) : m_path(std::move(path)), m_tmp(m_path.string() + ".partial")
    {
        if (m_path.empty()) {
            m_tmp.clear();
            m_f = std::fopen("/dev/null", "wb");
            if (!m_f) throw std::runtime_error("cannot open /dev/null");
            return;
        }
        m_f = std::fopen(m_tmp.c_str(), "wb");
        if (!m_f) throw std::runtime_error("cannot write " + m_tmp.string());
    }
    ~StagedFile()
    {
        if (m_f) {
            std::fclose(m_f);
            if (!m_tmp.empty()) std::remove(m_tmp.c_str());
        }
    }
    std::FILE* get() { return m_f; }
    void commit()
    {
        if (std::fflush(m_f) != 0 || std::fclose(m_f) != 0) {
            m_f = nullptr;
            throw std::runtime_error("cannot write " + m_tmp.string());
        }
        m_f = nullptr;
        if (!m_path.empty()) std::filesystem::rename(m_tmp, m_path);
    }

private:
    std::filesystem::path m_path, m_tmp;
    std::FILE* m_f = nullptr;
};

std::string fmt17(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

nlohmann::json discrepancy_json(const oracle::Discrepancy& d, const std::string& replay)
{
    nlohmann::json j;
    j["frame"] = d.frame;
    j["kind"] = std::string(oracle::to_string(d.kind));
    j["oracle"] = d.oracle;
    j["ids"] = d.ids;
    nlohmann::json coords = nlohmann::json::array();
    // Coordinates as strings with 17 significant digits: parsing them back gives the exact double.
    for (const auto& c : d.coordinates) coords.push_back({fmt17(c.x()), fmt17(c.y()), fmt17(c.z())});
    j["coordinates"] = coords;
    j["distance"] = fmt17(d.distance);
    if (!d.detail.empty()) j["detail"] = d.detail;
    j["replay"] = replay;
    return j;
}
} // namespace

RunTotals run_scene(const Scene& scene_in, const RunOptions& opt)
{
    Scene scene = scene_in;
    if (opt.frames) scene.time.frames = *opt.frames;
    if (scene.time.frames < 1) throw InputError("--frames must be at least 1");

    std::vector<std::unique_ptr<oracle::Oracle>> oracles;
    for (const auto& name : scene.oracles) oracles.push_back(oracle::make_oracle(name));

    Engine engine(scene);
    const bool meshes = opt.write_outputs && (opt.export_meshes || scene.export_meshes);
    if (opt.write_outputs) std::filesystem::create_directories(opt.out_dir);
    if (meshes) std::filesystem::create_directories(opt.out_dir / "meshes");

    const SelfCollision* sc = engine.self_collision();
    StagedFile csv(opt.write_outputs ? opt.out_dir / "frames.csv" : std::filesystem::path());
    StagedFile jsonl(opt.write_outputs ? opt.out_dir / "discrepancies.jsonl" : std::filesystem::path());
    {
        std::string header = "frame,time,step_ms,integrate_ms";
        for (const auto& t : engine.timings()) header += "," + t.name + "_ms";
        header += ",max_strain,kinetic_energy";
        for (const auto& t : engine.timings())
            if (t.passes >= 0) header += "," + t.name + "_passes";
        if (sc)
            header += ",pairs_brute_force,pairs_candidate,pairs_contact,clusters,border_clusters,noise_points,"
                      "bound_violations,broadphase_ms,response_ms,detect_ms";
        if (!oracles.empty()) {
            header += ",penetrations,contacts_truth,missed_contacts,proximity_pairs,oracle_disagreements";
            for (const auto& o : oracles) header += ",oracle_" + std::string(o->name()) + "_ms";
        }
        std::fprintf(csv.get(), "%s\n", header.c_str());
    }

    RunTotals tot;
    std::vector<double> oracle_ms(oracles.size(), 0.0);
    std::vector<double> oracle_total_ms(oracles.size(), 0.0);
    oracle::FrameVerdict verdict;
    ProgressBar bar(opt.progress, scene.time.frames);
    const auto wall0 = Clock::now();
    double sum_step_ms = 0.0;

    for (int f = 0; f < scene.time.frames; ++f) {
        engine.step_frame();
        const Cloth& c = engine.cloth();
        const FrameStats& fs = engine.last_frame();
        sum_step_ms += fs.step_ms;
        tot.max_strain = std::max(tot.max_strain, fs.max_strain);
        const bool finite = c.x.allFinite() && c.v.allFinite();

        verdict.clear();
        if (finite && !oracles.empty()) {
            oracle::FrameInput in;
            in.frame = fs.frame;
            in.x = &c.x;
            in.triangles = &c.triangles;
            in.thickness = c.thickness;
            in.grid = c.grid;
            in.neighbour_rings = c.neighbour_rings;
            in.engine_contacts = sc ? &sc->frame_contacts() : nullptr;
            for (std::size_t o = 0; o < oracles.size(); ++o) {
                const auto t0 = Clock::now();
                oracles[o]->check(in, verdict);
                oracle_ms[o] = ms_between(t0, Clock::now());
                oracle_total_ms[o] += oracle_ms[o];
            }
        }

        std::fprintf(csv.get(), "%d,%.9g,%.6f,%.6f", fs.frame, fs.time, fs.step_ms, fs.integrate_ms);
        for (const auto& t : engine.timings()) std::fprintf(csv.get(), ",%.6f", t.frame_ms);
        std::fprintf(csv.get(), ",%.9g,%.9g", fs.max_strain, fs.kinetic_energy);
        for (const auto& t : engine.timings())
            if (t.passes >= 0) std::fprintf(csv.get(), ",%d", t.passes);
        if (sc) {
            const auto& s = sc->stats();
            std::fprintf(csv.get(), ",%llu,%llu,%llu,%llu,%llu,%llu,%llu,%.6f,%.6f,%.6f",
                         static_cast<unsigned long long>(s.pairs_brute_force),
                         static_cast<unsigned long long>(s.broadphase.candidates),
                         static_cast<unsigned long long>(s.contacts),
                         static_cast<unsigned long long>(s.broadphase.clusters),
                         static_cast<unsigned long long>(s.broadphase.border_clusters),
                         static_cast<unsigned long long>(s.broadphase.noise_points),
                         static_cast<unsigned long long>(s.bound_violations), s.broadphase_ms, s.response_ms,
                         s.detect_ms);
            tot.pairs_brute_force += s.pairs_brute_force;
            tot.pairs_candidate += s.broadphase.candidates;
            tot.pairs_contact += s.contacts;
            tot.bound_violations += s.bound_violations;
            if (s.bound_violations > 0) {
                oracle::Discrepancy d;
                d.frame = fs.frame;
                d.kind = oracle::DiscrepancyKind::bound_violation;
                d.oracle = "engine";
                d.distance = static_cast<double>(s.bound_violations);
                d.detail = std::to_string(s.bound_violations) +
                           " particles outside their cluster's fixed sphere (strain limiting did not hold; "
                           "max_strain " + fmt17(fs.max_strain) + ")";
                verdict.discrepancies.push_back(std::move(d));
            }
        }
        if (!oracles.empty()) {
            std::fprintf(csv.get(), ",%llu,%llu,%llu,%llu,%llu", static_cast<unsigned long long>(verdict.penetrations),
                         static_cast<unsigned long long>(verdict.contacts),
                         static_cast<unsigned long long>(verdict.missed_contacts),
                         static_cast<unsigned long long>(verdict.proximity_pairs),
                         static_cast<unsigned long long>(verdict.oracle_disagreements));
            for (double ms : oracle_ms) std::fprintf(csv.get(), ",%.6f", ms);
            tot.penetrations += verdict.penetrations;
            tot.missed_contacts += verdict.missed_contacts;
            tot.proximity_pairs += verdict.proximity_pairs;
            tot.oracle_disagreements += verdict.oracle_disagreements;
        }
        std::fputc('\n', csv.get());

        if (!finite) {
            oracle::Discrepancy d;
            d.frame = fs.frame;
            d.kind = oracle::DiscrepancyKind::non_finite;
            d.oracle = "engine";
            d.detail = "a particle position or velocity is NaN or Inf";
            verdict.discrepancies.push_back(std::move(d));
            tot.non_finite = true;
        }
        if (!verdict.discrepancies.empty()) {
            const std::string replay = opt.replay ? replay_line(*opt.replay, fs.frame) : std::string();
            for (const auto& d : verdict.discrepancies)
                std::fprintf(jsonl.get(), "%s\n", discrepancy_json(d, replay).dump().c_str());
        }
        const bool violation = !finite || verdict.penetrations > 0 || verdict.missed_contacts > 0;
        if (violation && tot.first_violation_frame == 0) {
            tot.first_violation_frame = fs.frame;
            tot.first_violation_kind = !finite ? "non_finite" : verdict.missed_contacts > 0 ? "missed_contact" : "penetration";
            const oracle::Discrepancy* first = nullptr;
            for (const auto& d : verdict.discrepancies)
                if (!first || (oracle::to_string(d.kind) == tot.first_violation_kind && oracle::to_string(first->kind) != tot.first_violation_kind)) first = &d;
            if (first) tot.first_discrepancy = discrepancy_json(*first, opt.replay ? replay_line(*opt.replay, fs.frame) : "").dump();
        }
        if (meshes) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%05d.obj", fs.frame);
            write_obj(opt.out_dir / "meshes" / name, c.x, c.triangles);
        }
        tot.frames = fs.frame;
        bar.update(fs.frame);
        if (!finite || (violation && opt.stop_at_first_violation)) break;
    }
    bar.finish();
    tot.wall_ms = ms_between(wall0, Clock::now());
    csv.commit();
    jsonl.commit();
    if (!opt.write_outputs) return tot;

    nlohmann::json s;
    s["version"] = FIXDEC_VERSION;
    s["scene"] = scene.source_path;
    s["name"] = scene.name;
    s["seed"] = scene.seed;
    s["frames"] = tot.frames;
    s["particles"] = engine.cloth().size();
    s["triangles"] = engine.cloth().triangles.size();
    s["substeps"] = scene.time.substeps;
    s["dt"] = scene.time.dt;
    s["thickness"] = engine.cloth().thickness;
    nlohmann::json effects = nlohmann::json::array();
    for (const auto& t : engine.timings()) effects.push_back({{"name", t.name}, {"time_ms", t.total_ms}});
    s["effects"] = effects;
    s["wall_ms"] = tot.wall_ms;
    s["step_ms_mean"] = tot.frames ? sum_step_ms / tot.frames : 0.0;
    s["max_strain"] = tot.max_strain;
    s["strain_limit"] = scene.cloth.strain_limit;
    s["non_finite"] = tot.non_finite;
    if (sc) {
        nlohmann::json scj;
        scj["broadphase"] = std::string(sc->broadphase().name());
        scj["response"] = std::string(name_of(sc->response()));
        scj["pairs_brute_force"] = tot.pairs_brute_force;
        scj["pairs_candidate"] = tot.pairs_candidate;
        scj["pairs_contact"] = tot.pairs_contact;
        scj["bound_violations"] = tot.bound_violations;
        scj["pair_reduction"] =
            tot.pairs_brute_force ? 1.0 - static_cast<double>(tot.pairs_candidate) / tot.pairs_brute_force : 0.0;
        s["self_collision"] = scj;
        s["pair_reduction"] = scj["pair_reduction"];
        s["bound_violations"] = tot.bound_violations;
    }
    nlohmann::json oj = nlohmann::json::array();
    for (std::size_t o = 0; o < oracles.size(); ++o)
        oj.push_back({{"name", std::string(oracles[o]->name())}, {"time_ms", oracle_total_ms[o]}});
    s["oracles"] = oj;
    if (!oracles.empty()) {
        s["penetrations"] = tot.penetrations;
        s["missed_contacts"] = tot.missed_contacts;
        s["proximity_pairs"] = tot.proximity_pairs;
        s["oracle_disagreements"] = tot.oracle_disagreements;
    }
    write_file_atomic(opt.out_dir / "summary.json", s.dump(2) + "\n");
    return tot;
}

} // namespace fixdec::app
