#include "app/report/rung_costs.hpp"

#include "app/report/measurement_lookup.hpp"
#include "app/report/number_format.hpp"
#include "app/report/response_rungs.hpp"
#include "core/enum_names.hpp"
#include "core/scene/effect_type.hpp"

#include <algorithm>
#include <cmath>

namespace fixdec::app::report {

namespace {

// The rungs that end every substep with ccd (core/scene/effect_type.hpp's one definition).
bool intersection_free_rung(const std::string& response)
{
    const auto r = enum_from_name<Response>(response);
    return r && intersection_free(*r);
}

}  // namespace

bool response_negligible(const Measurement& m)
{
    const double frame = m.frame().median;
    return frame <= 0.0 || m.response().median < kMeasurableShare * frame;
}

std::string time_ratio_text(const Measurement& m, const Measurement& base)
{
    if (response_negligible(m) && response_negligible(base)) return "no measurable difference";
    const double b = base.frame().median;
    return b > 0 ? sig3(m.frame().median / b) + "x" : "n/a";
}

const Measurement* same_run_with(const std::vector<Measurement>& all, const Measurement& m, const std::string& rung)
{
    for (const auto& o : all) {
        const auto &a = o.config, &c = m.config;
        if (a.group == c.group && a.case_name == c.case_name && a.grid == c.grid && a.backend == c.backend &&
            a.substeps == c.substeps && a.k == c.k && a.frames == c.frames && a.response == rung)
            return &o;
    }
    return nullptr;
}

double strain_limit_ms(const Measurement& m)
{
    double ms = 0.0;
    if (m.repeats.empty()) return 0.0;
    for (const auto& [name, v] : m.repeats.front().stage_ms)
        if (name.rfind("strain_limit", 0) == 0) ms += m.stage(name).median;
    return ms;
}

namespace {
std::vector<std::string> cases_of(const std::vector<Measurement>& all, const std::string& group)
{
    std::vector<std::string> out;
    for (const auto& m : all)
        if (m.config.group == group && std::find(out.begin(), out.end(), m.config.case_name) == out.end())
            out.push_back(m.config.case_name);
    return out;
}

// Penetrations per frame counted from the run's first contact on: the rate over the frames in
// which the cloth could penetrate at all.
std::optional<double> penetrations_since_contact(const Measurement& m)
{
    const auto pen = m.counts[oracle::Metric::penetrations];
    if (!pen || m.first_contact_frame <= 0 || m.first_contact_frame > m.frames_run) return std::nullopt;
    return static_cast<double>(*pen) / (m.frames_run - m.first_contact_frame + 1);
}

std::string frame_text(int f) { return f < 0 ? "not measured" : f == 0 ? "never" : std::to_string(f); }

std::string share(double part, double whole) { return whole > 0 ? percent(part / whole, 1) : "n/a"; }

std::string case_label(const Measurement& m)
{
    return m.config.case_name + " (" + std::to_string(m.config.grid) + "x" + std::to_string(m.config.grid) + ", " +
           std::to_string(m.frames_run) + " frames)";
}
}  // namespace

MarkdownTable rung_cost_table(const std::vector<Measurement>& all, const std::string& base_rung)
{
    MarkdownTable t;
    t.id = "rung-costs";
    t.headers = {"case",
                 "rung",
                 "frame ms (median; repeats)",
                 "frame / " + base_rung + "'s",
                 "response",
                 "strain limiting",
                 "broad phase + detection",
                 "rest of the frame",
                 "penetrations / frame",
                 "crossings / frame",
                 "impulse iterations / frame",
                 "impact zones / frame",
                 "largest zone (particles)"};
    t.aligns.assign(t.headers.size(), Align::Right);
    t.aligns[0] = t.aligns[1] = Align::Left;
    for (const auto& c : cases_of(all, "ladder"))
        for (const auto* m : select(all, {"ladder", c, "", ""})) {
            const Measurement* base = same_run_with(all, *m, base_rung);
            const double frame = m->frame().median;
            const double resp = m->response().median, bp = m->broadphase().median, sl = strain_limit_ms(*m);
            const bool ccd = intersection_free_rung(m->config.response);
            t.add_row({case_label(*m), m->config.response,
                       fixed(frame) + " (" + std::to_string(m->repeats.size()) + ")",
                       base ? (base == m ? "1" : time_ratio_text(*m, *base)) : "not measured", share(resp, frame),
                       share(sl, frame), share(bp, frame), share(std::max(0.0, frame - resp - sl - bp), frame),
                       sig3(m->penetrations_per_frame()), sig3(m->crossings_per_frame()),
                       ccd ? sig3(m->counter("impulse_iterations")) : "—", ccd ? sig3(m->counter("impact_zones")) : "—",
                       ccd ? count(m->impact_zone_max_particles) + " of " + std::to_string(m->particles) : "—"});
        }
    return t;
}

MarkdownTable rung_ratio_table(const std::vector<Measurement>& all, const std::string& base_rung)
{
    std::vector<std::string> rungs;
    for (const auto& m : all)
        if ((m.config.group == "ladder" || m.config.group == "size") && m.config.response != base_rung &&
            std::find(rungs.begin(), rungs.end(), m.config.response) == rungs.end())
            rungs.push_back(m.config.response);
    MarkdownTable t;
    t.id = "rung-ratios";
    t.headers = {"case", "grid", base_rung + " frame ms"};
    for (const auto& r : rungs) t.headers.push_back(r + " / " + base_rung);
    t.aligns.assign(t.headers.size(), Align::Right);
    t.aligns[0] = Align::Left;
    for (const char* group : {"size", "ladder"})
        for (const auto& c : cases_of(all, group))
            for (const auto* base : select(all, {group, c, "", base_rung})) {
                std::vector<std::string> row = {
                    c, std::to_string(base->config.grid) + "x" + std::to_string(base->config.grid),
                    fixed(base->frame().median)};
                for (const auto& r : rungs) {
                    const Measurement* m = same_run_with(all, *base, r);
                    row.push_back(m ? time_ratio_text(*m, *base) : "not measured");
                }
                t.add_row(row);
            }
    return t;
}

MotionComparison compare_motion(const Measurement& a, const Measurement& b)
{
    MotionComparison r;
    const std::size_t n = std::min(a.motion.size(), b.motion.size());
    r.frames = static_cast<int>(n);
    const double extent = a.cloth_extent > 0 ? a.cloth_extent : 1.0;
    double ke_a = 0.0, ke_b = 0.0;
    for (std::size_t f = 0; f < n; ++f) {
        double d2 = 0.0;
        for (int k = 0; k < 3; ++k) d2 += std::pow(a.motion[f].com[k] - b.motion[f].com[k], 2);
        const double d = std::sqrt(d2) / extent;
        if (f == 0 || d > r.max_com_distance) {
            r.max_com_distance = d;
            r.frame_of_max = static_cast<int>(f) + 1;
        }
        ke_a += a.motion[f].kinetic_energy;
        ke_b += b.motion[f].kinetic_energy;
    }
    if (n > 0 && ke_b > 0) r.ke_ratio = ke_a / ke_b;
    return r;
}

MarkdownTable motion_table(const std::vector<Measurement>& all, const std::string& base_rung)
{
    MarkdownTable t;
    t.id = "motion";
    t.headers = {"case",
                 "rung",
                 "frames",
                 "max centre-of-mass distance to " + base_rung + " (of the cloth's size)",
                 "at frame",
                 "mean kinetic energy / " + base_rung + "'s",
                 "largest impact zone (of the particles)"};
    t.aligns.assign(t.headers.size(), Align::Right);
    t.aligns[0] = t.aligns[1] = Align::Left;
    for (const auto& c : cases_of(all, "ladder")) {
        const Measurement* base = find_one(all, {"ladder", c, "", base_rung});
        if (!base || base->motion.empty()) continue;
        for (const auto* m : select(all, {"ladder", c, "", ""})) {
            if (m == base || m->motion.empty()) continue;
            const MotionComparison mc = compare_motion(*m, *base);
            const bool zones = intersection_free_rung(m->config.response);
            t.add_row({c, m->config.response, std::to_string(mc.frames), percent(mc.max_com_distance, 2),
                       std::to_string(mc.frame_of_max), mc.ke_ratio ? sig3(*mc.ke_ratio) : "n/a",
                       zones && m->particles > 0
                           ? percent(static_cast<double>(m->impact_zone_max_particles) / m->particles, 1)
                           : "—"});
        }
    }
    return t;
}

MarkdownTable case_frames_table(const std::vector<Measurement>& all, const std::string& base_rung)
{
    MarkdownTable t;
    t.id = "case-frames";
    t.headers = {"case",
                 "grid",
                 "frames",
                 "first contact (" + base_rung + ")",
                 "first penetration (" + base_rung + ")",
                 "first crossing (" + base_rung + ")"};
    t.aligns = {Align::Left, Align::Right, Align::Right, Align::Right, Align::Right, Align::Right};
    for (const auto& c : cases_of(all, "ladder"))
        if (const Measurement* m = find_one(all, {"ladder", c, "", base_rung}))
            t.add_row({c, std::to_string(m->config.grid) + "x" + std::to_string(m->config.grid),
                       std::to_string(m->frames_run), frame_text(m->first_contact_frame),
                       frame_text(m->first_penetration_frame), frame_text(m->first_crossing_frame)});
    return t;
}

std::vector<std::string> ladder_summary(const std::vector<Measurement>& all, const std::string& base_rung)
{
    std::vector<std::string> out;
    std::vector<std::string> rungs;
    for (const auto& m : all)
        if ((m.config.group == "ladder" || m.config.group == "size") &&
            std::find(rungs.begin(), rungs.end(), m.config.response) == rungs.end())
            rungs.push_back(m.config.response);
    for (const auto& r : rungs) {
        int clean = 0, total = 0;
        double max_strain = 0.0, limit = 0.0;
        std::vector<double> ratios;
        bool negligible_all = true;
        for (const char* group : {"ladder", "size"})
            for (const auto* m : select(all, {group, "", "", r})) {
                const auto pen = m->counts[oracle::Metric::penetrations];
                const auto cross = m->counts[oracle::Metric::crossings];
                if (!pen || !cross) continue;
                ++total;
                if (*pen == 0 && *cross == 0) ++clean;
                if (m->max_strain >= max_strain) {
                    max_strain = m->max_strain;
                    limit = m->strain_limit;
                }
                if (std::string(group) != "ladder" || r == base_rung) continue;
                if (const Measurement* b = same_run_with(all, *m, base_rung)) {
                    if (b->frame().median > 0) ratios.push_back(m->frame().median / b->frame().median);
                    negligible_all = negligible_all && response_negligible(*m) && response_negligible(*b);
                }
            }
        if (total == 0) continue;
        std::string line = "**" + r + "**: " + std::to_string(clean) + " of " + std::to_string(total) +
                           " runs without a penetration or a crossing";
        if (!ratios.empty()) {
            const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
            line += negligible_all ? "; frame time against " + base_rung + ": no measurable difference"
                                   : "; frame time " + sig3(*lo) + "x to " + sig3(*hi) + "x " + base_rung +
                                         "'s over the ladder's " + std::to_string(ratios.size()) + " cases";
        }
        // The ccd rungs run last in a substep and then alternate strain limiting with ccd a few
        // rounds (Engine::limit_strain_after_ccd): the limit is best effort there, measured here.
        line += "; max strain up to " + fixed(max_strain, 3) + " (strain limit " + fixed(limit, 3) + ")";
        if (intersection_free_rung(r)) {
            std::uint64_t zone = 0;
            int particles = 0;
            for (const auto* m : select(all, {"ladder", "", "", r}))
                if (m->impact_zone_max_particles >= zone) {
                    zone = m->impact_zone_max_particles;
                    particles = m->particles;
                }
            line += "; largest impact zone " + count(zone) + " particles" +
                    (particles > 0 ? " (" + percent(static_cast<double>(zone) / particles, 1) + " of its cloth)" : "");
        }
        out.push_back(line + ".");
    }
    std::string untouched;
    for (const auto& c : cases_of(all, "ladder")) {
        const auto runs = select(all, {"ladder", c, "", ""});
        if (!runs.empty() && !any_contact(runs)) untouched += (untouched.empty() ? "" : " and ") + c;
    }
    if (!untouched.empty())
        out.push_back(untouched +
                      " never touched themselves in their ladder runs (no engine contact, no true contact): "
                      "their rows show what a rung costs when it has nothing to resolve.");
    int capped = 0;
    for (const auto& m : all) capped += m.pass_caps.empty() ? 0 : 1;
    out.push_back(std::to_string(capped) + " of " + std::to_string(all.size()) +
                  " configurations ran strain limiting into its pass cap in some frame" +
                  (capped ? " (listed below)." : "."));
    return out;
}

MarkdownTable pass_cap_table(const std::vector<Measurement>& all)
{
    MarkdownTable t;
    t.id = "pass-caps";
    t.headers = {"configuration", "stage", "cap (passes)", "frames at the cap", "first frame", "max strain"};
    t.aligns = {Align::Left, Align::Left, Align::Right, Align::Right, Align::Right, Align::Right};
    for (const auto& m : all)
        for (const auto& h : m.pass_caps)
            t.add_row({"`" + m.config.id() + "`", h.stage, std::to_string(h.cap),
                       std::to_string(h.frames) + " of " + std::to_string(m.frames_run), std::to_string(h.first_frame),
                       fixed(m.max_strain, 4)});
    return t;
}

namespace {
// The knobs runs that vary substeps: those judged by the trajectory oracles.
std::vector<const Measurement*> substeps_runs(const std::vector<Measurement>& all, const std::string& c)
{
    std::vector<const Measurement*> out;
    for (const auto* m : select(all, {"knobs", c, "", ""}))
        if (m->first_penetration_frame >= 0) out.push_back(m);
    std::stable_sort(out.begin(), out.end(), [](const Measurement* a, const Measurement* b) {
        return a->config.substeps < b->config.substeps;
    });
    return out;
}

}  // namespace

MarkdownTable substeps_table(const std::vector<Measurement>& all)
{
    MarkdownTable t;
    t.id = "substeps";
    t.headers = {"case",
                 "rung",
                 "substeps",
                 "frames",
                 "frame ms (median)",
                 "first contact (frame)",
                 "first penetration (frame)",
                 "first crossing (frame)",
                 "penetrations / frame",
                 "penetrations / frame from the first contact on",
                 "crossings / frame",
                 "max strain"};
    t.aligns.assign(t.headers.size(), Align::Right);
    t.aligns[0] = t.aligns[1] = Align::Left;
    for (const auto& c : cases_of(all, "knobs"))
        for (const auto* m : substeps_runs(all, c))
            t.add_row({c, m->config.response, std::to_string(m->config.substeps), std::to_string(m->frames_run),
                       fixed(m->frame().median), frame_text(m->first_contact_frame),
                       frame_text(m->first_penetration_frame), frame_text(m->first_crossing_frame),
                       sig3(m->penetrations_per_frame()), sig3(penetrations_since_contact(*m)),
                       sig3(m->crossings_per_frame()), fixed(m->max_strain, 4)});
    return t;
}

std::vector<std::string> substeps_remarks(const std::vector<Measurement>& all)
{
    std::vector<std::string> out;
    for (const auto& c : cases_of(all, "knobs")) {
        const auto runs = substeps_runs(all, c);
        if (runs.size() < 2) continue;
        std::string contacts, pens;
        int earliest = 0, latest = 0;
        for (const auto* m : runs) {
            const std::string s = std::to_string(m->config.substeps);
            contacts += (contacts.empty() ? "" : ", ") + frame_text(m->first_contact_frame) + " at " + s;
            pens += (pens.empty() ? "" : ", ") + frame_text(m->first_penetration_frame) + " at " + s;
            const int f = m->first_contact_frame;
            if (f > 0 && (earliest == 0 || f < earliest)) earliest = f;
            if (f > latest) latest = f;
        }
        std::string r = c + ", " + runs.front()->config.response + ", " + std::to_string(runs.front()->frames_run) +
                        " frames: the cloth first touches itself at frame " + contacts +
                        " substeps, and first penetrates at frame " + pens + " substeps.";
        if (earliest > 0 && latest > earliest)
            r += " The runs do not share a motion: the substep count changes how the sheet moves (springs, bending, "
                 "damping and strain limiting act once per substep), so it buckles and touches itself at different "
                 "frames. A penetration rate over a fixed window of frames therefore compares how much of the window "
                 "comes after each run's first fold as much as how well the response holds the fold; a window that "
                 "ends before a run's first penetration counts 0 for that run, however the response does later.";
        // What the rates say per frame over the whole window, and from each run's first contact on.
        const auto rates = [&](auto rate) {
            std::string text;
            bool falling = true;
            for (std::size_t i = 0; i < runs.size(); ++i) {
                const auto v = rate(*runs[i]);
                text += (text.empty() ? "" : ", ") + sig3(v) + " at " + std::to_string(runs[i]->config.substeps);
                if (i > 0) {
                    const auto prev = rate(*runs[i - 1]);
                    falling = falling && v && prev && *v <= *prev;
                }
            }
            return std::make_pair(text, falling);
        };
        const auto [window, window_falling] = rates([](const Measurement& m) { return m.penetrations_per_frame(); });
        const auto [folded, folded_falling] = rates(penetrations_since_contact);
        r += " Over all " + std::to_string(runs.front()->frames_run) + " frames the penetrations per frame are " +
             window + " substeps (" + (window_falling ? "falling with every doubling" : "not monotone") +
             "); counted from each run's first contact on they are " + folded + " (" +
             (folded_falling ? "falling with every doubling: over the frames in which the cloth can touch itself, "
                               "more substeps, fewer penetrations"
                             : "not monotone either") +
             ").";
        // The previous report's knobs ran 100 frames: which runs such a window shows as clean.
        constexpr int kShortWindow = 100;
        std::string hidden;
        for (const auto* m : runs)
            if (m->first_penetration_frame > kShortWindow)
                hidden += (hidden.empty() ? "" : ", ") + std::to_string(m->config.substeps) +
                          " substeps (first penetration at frame " + std::to_string(m->first_penetration_frame) + ")";
        if (!hidden.empty() && runs.front()->frames_run > kShortWindow)
            r += " A window of the first " + std::to_string(kShortWindow) +
                 " frames (the previous report's) shows 0 penetrations for " + hidden +
                 " beside the earlier folds of the other runs: that is why its rows read 0 there, a difference of when "
                 "the cloth folds, not of how well the response holds it.";
        out.push_back(r);
    }
    return out;
}

}  // namespace fixdec::app::report
