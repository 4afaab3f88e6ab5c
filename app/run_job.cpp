#include "app/run_job.hpp"

#include "app/detection_judge.hpp"
#include "app/frame_columns.hpp"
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

// summary.json's counts: each metric, null when not measured.
void write_counts(nlohmann::json& s, const RunTotals& t)
{
    metrics_to_json(s, measured_counts(t.counts(), t.measured));
    s["detections_judged"] = t.detections_measured ? nlohmann::json(t.sum.detections_judged) : nlohmann::json(nullptr);
    s["judge_detections"] = t.judged_every_detection;
    nlohmann::json kinds = nlohmann::json::object(), omitted = nlohmann::json::object();
    for (std::size_t k = 0; k < t.kinds.size(); ++k) {
        const KindStats& ks = t.kinds[k];
        const std::string name(name_of(static_cast<oracle::DiscrepancyKind>(k)));
        omitted[name] = ks.omitted;
        if (ks.count == 0) continue;
        kinds[name] = {{"count", ks.count},
                       {"first_frame", ks.first_frame},
                       {"frames", ks.frames},
                       {"worst_frame", ks.worst_frame},
                       {"worst_frame_records", ks.worst_records}};
    }
    s["discrepancies"] = kinds;
    s["discrepancies_omitted"] = omitted;
}
}  // namespace

std::optional<std::uint64_t> RunTotals::measured_total(oracle::Metric m) const
{
    if (!measured.has(m)) return std::nullopt;
    return count_of(counts(), m);
}

RunTotals run_scene(const Scene& scene_in, const RunOptions& opt)
{
    Scene scene = scene_in;
    if (opt.frames) scene.time.frames = *opt.frames;
    if (scene.time.frames < 1) throw InputError("--frames must be at least 1");
    if (opt.max_records < 1) throw InputError("--max-records: expected a positive integer, got 0");

    // The oracles run on the run's threads: the broad phase's (--threads), one without self-collision.
    oracle::OracleOptions oracle_options;
    if (const EffectSpec* sc = scene.find_effect(EffectType::self_collision))
        oracle_options.threads = sc->broadphase.threads;
    std::vector<std::unique_ptr<oracle::Oracle>> oracles;
    for (const auto& name : scene.oracles)
        oracles.push_back(opt.make_oracle ? opt.make_oracle(name, oracle_options)
                                          : oracle::make_oracle(name, oracle_options));

    Engine engine(scene);
    const bool meshes = opt.write_outputs && (opt.export_meshes || scene.export_meshes);
    if (opt.write_outputs) std::filesystem::create_directories(opt.out_dir);
    if (meshes) std::filesystem::create_directories(opt.out_dir / "meshes");

    const SelfCollision* sc = engine.self_collision();
    RunTotals tot;
    tot.measured = MeasuredSet(oracles);
    // A detection is compared with the ground truth when an oracle counts missed contacts and the
    // engine has a broad phase to compare.
    tot.detections_measured = sc && tot.measured.has(oracle::Metric::missed_contacts);

    std::vector<double> oracle_ms(oracles.size(), 0.0);
    std::vector<double> oracle_total_ms(oracles.size(), 0.0);
    tot.judge_detections_requested = opt.judge_detections.value_or(scene.judge_detections);
    DetectionJudge judge(oracles, engine.cloth(), tot.judge_detections_requested, oracle_ms);
    tot.judged_every_detection = judge.judges_detections();
    if (judge.active()) engine.set_observer(&judge);

    StagedFile csv(opt.write_outputs ? opt.out_dir / "frames.csv" : std::filesystem::path());
    StagedFile jsonl(opt.write_outputs ? opt.out_dir / "discrepancies.jsonl" : std::filesystem::path());
    std::vector<std::string> oracle_names;
    for (const auto& o : oracles) oracle_names.emplace_back(o->name());
    const std::vector<FrameColumn> columns = frame_columns(engine, oracle_names, tot.measured, tot.detections_measured);
    write_header(csv.get(), columns);
    DiscrepancyLog log(opt.write_outputs ? jsonl.get() : nullptr, opt.max_records);

    oracle::FrameVerdict& total = tot.sum;
    oracle::FrameVerdict verdict;
    ProgressBar bar(opt.progress, scene.time.frames);
    const auto wall0 = Clock::now();
    double sum_step_ms = 0.0;

    for (int f = 0; f < scene.time.frames; ++f) {
        // The substep judges add into this frame's verdict while the engine steps.
        verdict.clear();
        std::fill(oracle_ms.begin(), oracle_ms.end(), 0.0);
        judge.begin_frame(&verdict);
        engine.step_frame();
        judge.begin_frame(nullptr);
        const Cloth& c = engine.cloth();
        const FrameStats& fs = engine.last_frame();
        sum_step_ms += fs.step_ms;
        tot.max_strain = std::max(tot.max_strain, fs.max_strain);
        if (std::any_of(engine.timings().begin(), engine.timings().end(),
                        [](const EffectTiming& t) { return t.capped > 0; })) {
            if (tot.capped_frames++ == 0) tot.first_capped_frame = fs.frame;
        }
        const bool finite = c.x.allFinite() && c.v.allFinite();

        const bool judged = finite && !oracles.empty();
        if (judged) {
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
                oracle_ms[o] += ms_between(t0, Clock::now());
            }
            add_counts(total, verdict);
        }
        for (std::size_t o = 0; o < oracles.size(); ++o) oracle_total_ms[o] += oracle_ms[o];

        if (sc) {
            const auto& s = sc->stats();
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
                           "max_strain " +
                           format17(fs.max_strain) + ")";
                verdict.discrepancies.push_back(std::move(d));
            }
        }
        const FrameRow row{&fs, &engine.timings(), sc ? &sc->stats() : nullptr, &verdict, judged, &oracle_ms};
        write_row(csv.get(), columns, row);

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
            log.add_frame(fs.frame, verdict.discrepancies, replay);
        }
        const bool violation =
            !finite || (judged && (verdict.penetrations > 0 || verdict.missed_contacts > 0 || verdict.crossings > 0));
        if (violation && tot.first_violation_frame == 0) {
            tot.first_violation_frame = fs.frame;
            using K = oracle::DiscrepancyKind;
            tot.first_violation_kind = !finite                       ? K::non_finite
                                       : verdict.missed_contacts > 0 ? K::missed_contact
                                       : verdict.penetrations > 0    ? K::penetration
                                                                     : K::crossing;
            const oracle::Discrepancy* first = nullptr;
            for (const auto& d : verdict.discrepancies)
                if (!first || (d.kind == tot.first_violation_kind && first->kind != tot.first_violation_kind))
                    first = &d;
            if (first)
                tot.first_discrepancy =
                    discrepancy_json(*first, opt.replay ? replay_line(*opt.replay, fs.frame) : std::string()).dump();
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
    engine.set_observer(nullptr);
    bar.finish();
    tot.wall_ms = ms_between(wall0, Clock::now());
    log.finish();
    tot.kinds = log.kinds();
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
    s["strain_capped_frames"] = tot.capped_frames;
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
    write_counts(s, tot);
    write_file_atomic(opt.out_dir / "summary.json", s.dump(2) + "\n");
    return tot;
}

}  // namespace fixdec::app
