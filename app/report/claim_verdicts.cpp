#include "app/report/claim_verdicts.hpp"

#include "app/report/rung_costs.hpp"

#include <map>
#include <set>
#include <tuple>

namespace fixdec::app::report {

std::string verdict_name(Verdict v)
{
    switch (v) {
    case Verdict::Agrees: return "agrees";
    case Verdict::Partly: return "partly";
    case Verdict::Unconfirmed: return "not confirmed";
    case Verdict::Disagrees: return "disagrees";
    case Verdict::NotTested: return "not tested";
    default: return "not measured";
    }
}

Verdict unless_untouched(Verdict v, bool touched) { return v == Verdict::Agrees && !touched ? Verdict::NotTested : v; }

Order compare_spreads(const Spread& a, const Spread& b)
{
    if (a.min > b.max) return Order::Slower;
    if (a.max < b.min) return Order::Faster;
    return Order::Overlap;
}

std::string order_words(Order o)
{
    return o == Order::Slower       ? "slower beyond the repeat spread"
           : o == Order::Faster     ? "faster beyond the repeat spread"
           : o == Order::Negligible ? "no measurable difference: both responses are under 1% of the frame"
                                    : "within the repeat spread";
}

Verdict tally(int expected, int contrary, int total)
{
    if (total == 0) return Verdict::NotMeasured;
    if (expected == total) return Verdict::Agrees;
    if (expected > 0) return Verdict::Partly;
    if (contrary > 0) return Verdict::Disagrees;
    return Verdict::Unconfirmed;
}

Order opposite(Order o)
{
    return o == Order::Slower ? Order::Faster : o == Order::Faster ? Order::Slower : Order::Overlap;
}

namespace {
// Compares rung `a` with rung `b` on `backend` for every seed case; `expect` is the order the
// seed claims for a against b.
ClaimVerdict compare_rungs(const std::vector<Measurement>& all, const std::string& backend, const std::string& a,
                           const std::string& b, Order expect, ClaimVerdict v)
{
    int expected = 0, contrary = 0, total = 0;
    for (const auto& c : seed_cases()) {
        const Measurement* ma = find_one(all, {"seed", c, backend, a});
        const Measurement* mb = find_one(all, {"seed", c, backend, b});
        if (!ma || !mb) continue;
        const Order o = response_negligible(*ma) && response_negligible(*mb)
                            ? Order::Negligible
                            : compare_spreads(ma->collision(), mb->collision());
        ++total;
        if (o == expect) ++expected;
        if (o == opposite(expect)) ++contrary;
        const double ratio = mb->collision().median > 0 ? ma->collision().median / mb->collision().median : 0.0;
        v.measured += (v.measured.empty() ? "" : "; ") + c + ": " + a + " " + fixed(ma->collision().median) +
                      " ms vs " + b + " " + fixed(mb->collision().median) + " ms (" + sig3(ratio) + "x, " +
                      order_words(o) + ")";
    }
    if (total == 0) v.measured = "the seed group has no " + backend + " runs of both rungs";
    v.verdict = tally(expected, contrary, total);
    return v;
}
}  // namespace

std::vector<ClaimVerdict> judge_seed_claims(const std::vector<Measurement>& all)
{
    std::vector<ClaimVerdict> out;
    const auto fixdec_backends = seed_fixdec_backends(all);
    const std::string primary = fixdec_backends.empty() ? "fixdec" : fixdec_backends.front();

    out.push_back(compare_rungs(all, "brute", "im", "pcm", Order::Slower,
                                {"im-costs-more", "IM takes more time than PCM (6/9/16 ms vs 11/13/18 ms)", "Table I",
                                 "", Verdict::NotMeasured}));

    {
        // Trajectories are the same for every backend, so one backend per case and rung suffices;
        // take the primary FixDeC backend's runs.
        ClaimVerdict v{"im-stops-penetration", "IM solves the penetration problem", "Table I note **, Section V.B", "",
                       Verdict::NotMeasured};
        std::vector<std::string> parts;
        double im_rate = -1.0, pcm_rate = -1.0;
        for (const auto& rung : response_rungs()) {
            std::vector<double> rates;
            for (const auto& c : seed_cases())
                if (const Measurement* m = find_one(all, {"seed", c, primary, rung.name}))
                    if (const auto r = judged_run(all, *m).penetrations_per_frame()) rates.push_back(*r);
            if (rates.empty()) continue;
            const double r = mean_of(rates);
            if (rung.name == "im") im_rate = r;
            if (rung.name == "pcm") pcm_rate = r;
            parts.push_back(rung.name + " " + sig3(r));
        }
        // Configurations whose oracles do not count penetrations can neither support nor refute it.
        std::uint64_t im_runs = 0, im_penetrating = 0;
        const auto im_all = select(all, {"", "", "", "im"});
        for (const auto* m : im_all) {
            const auto pen = m->counts[oracle::Metric::penetrations];
            if (!pen) continue;
            ++im_runs;
            if (*pen > 0) ++im_penetrating;
        }
        if (!parts.empty()) {
            v.measured = "triangle-triangle penetrations per frame, mean over the seed's scenes: ";
            for (std::size_t i = 0; i < parts.size(); ++i) v.measured += (i ? ", " : "") + parts[i];
            v.measured += ". " + std::to_string(im_penetrating) + " of " + std::to_string(im_runs) +
                          " IM configurations in the whole sweep have penetrations";
            if (im_rate >= 0 && pcm_rate > 0)
                v.measured += "; IM has " + percent(im_rate / pcm_rate, 0) + " of PCM's penetration rate";
            // "Solves" is absolute: any penetrating IM configuration contradicts it; the rates
            // above say how much IM helps all the same.
            v.verdict = unless_untouched(im_runs == 0          ? Verdict::NotMeasured
                                         : im_penetrating == 0 ? Verdict::Agrees
                                                               : Verdict::Disagrees,
                                         any_contact(im_all));
        }
        out.push_back(v);
    }

    {
        ClaimVerdict v{"fixdec-finds-every-contact",
                       "The FixDeC cull loses no contact: only particles outside every border cluster are dropped",
                       "Section IV, Fig. 6", "", Verdict::NotMeasured};
        std::vector<std::string> all_fixdec;
        for (const auto& b : backends_in(select(all, {})))
            if (is_fixdec_backend(b)) all_fixdec.push_back(b);
        // Agrees when no FixDeC backend misses anything; disagrees when the primary one does;
        // partly when only another FixDeC variant (the seed-faithful one, say) misses contacts.
        bool primary_clean = true, others_clean = true, measured_any = false;
        for (const auto& b : all_fixdec) {
            std::uint64_t missed = 0, bounds = 0, runs = 0, runs_missing = 0, unmeasured = 0;
            for (const auto* m : select(all, {"", "", b, ""})) {
                bounds += m->counts.bound_violations;
                const auto mc = m->counts[oracle::Metric::missed_contacts];
                if (!mc) {
                    ++unmeasured;
                    continue;
                }
                ++runs;
                missed += *mc;
                if (*mc > 0) ++runs_missing;
            }
            v.measured +=
                (v.measured.empty() ? "" : "; ") + b + ": " + count(missed) + " missed contacts in " +
                std::to_string(runs_missing) + " of " + std::to_string(runs) + " configurations, " + count(bounds) +
                " bound violations" +
                (unmeasured ? " (" + count(unmeasured) + " configurations without missed contacts measured)" : "");
            if (missed > 0) (b == primary ? primary_clean : others_clean) = false;
            measured_any = measured_any || runs > 0;
        }
        std::vector<const Measurement*> fixdec_runs;
        for (const auto& b : all_fixdec)
            for (const auto* m : select(all, {"", "", b, ""})) fixdec_runs.push_back(m);
        v.verdict = unless_untouched(!measured_any    ? Verdict::NotMeasured
                                     : !primary_clean ? Verdict::Disagrees
                                     : !others_clean  ? Verdict::Partly
                                                      : Verdict::Agrees,
                                     any_contact(fixdec_runs));
        out.push_back(v);
    }

    {
        const SeedAverages seed;
        ClaimVerdict v{"fixdec-faster",
                       "FixDeC is faster than no clusters: 160 ms against 245 ms (PCM) and 260 ms (IM), " +
                           sig3(0.5 * (seed.pcm_brute_ms + seed.im_brute_ms) / seed.fixdec_ms) + "x",
                       "Table II, Section V.C", "", Verdict::NotMeasured};
        for (const auto& b : fixdec_backends) {
            std::vector<double> ratios, frame_ratios;
            int faster = 0, slower = 0, total = 0;
            for (const auto& c : seed_cases())
                for (const auto& rung : response_rungs()) {
                    const Measurement* f = find_one(all, {"seed", c, b, rung.name});
                    const Measurement* br = find_one(all, {"seed", c, "brute", rung.name});
                    if (!f || !br || f->collision().median <= 0 || f->frame().median <= 0) continue;
                    ratios.push_back(br->collision().median / f->collision().median);
                    frame_ratios.push_back(br->frame().median / f->frame().median);
                    ++total;
                    const Order o = compare_spreads(f->collision(), br->collision());
                    if (o == Order::Faster) ++faster;
                    if (o == Order::Slower) ++slower;
                }
            if (total == 0) continue;
            const Spread r = spread_of(ratios);
            v.measured += (v.measured.empty() ? "" : "; ") + std::string("brute / ") + b +
                          " self-collision time: " + sig3(r.min) + "x to " + sig3(r.max) + "x (median " +
                          sig3(r.median) + "x) over " + std::to_string(total) +
                          " scene-rung pairs, faster beyond the repeat spread in " + std::to_string(faster) +
                          "; whole engine frame: median " + sig3(spread_of(frame_ratios).median) + "x";
            if (b == primary) v.verdict = tally(faster, slower, total);
        }
        if (v.measured.empty()) v.measured = "no seed-group configuration has both a FixDeC backend and brute force";
        out.push_back(v);
    }

    out.push_back(compare_rungs(all, primary, "im", "pcm", Order::Faster,
                                {"fixdec-im-faster-than-pcm",
                                 "With FixDeC, IM is faster than PCM (23/30/37 ms against 31/33/49 ms)", "Table II", "",
                                 Verdict::NotMeasured}));

    {
        ClaimVerdict v{"fixdec-no-penetration",
                       "The FixDeC technique can guarantee penetration among cloth surfaces would not occur",
                       "Abstract, Conclusion", "", Verdict::NotMeasured};
        std::uint64_t runs = 0, penetrating = 0, total = 0;
        std::vector<const Measurement*> judged;
        for (const auto* m : select(all, {})) {
            if (!is_fixdec_backend(m->config.backend) || m->config.response == "none") continue;
            const auto pen = m->counts[oracle::Metric::penetrations];
            if (!pen) continue;
            judged.push_back(m);
            ++runs;
            total += *pen;
            if (*pen > 0) ++penetrating;
        }
        if (runs > 0) {
            v.measured = std::to_string(penetrating) + " of " + std::to_string(runs) +
                         " configurations with a FixDeC backend and a response have penetrating triangle pairs (" +
                         count(total) + " triangle-pair-frames in all)";
            v.verdict = unless_untouched(penetrating == 0 ? Verdict::Agrees : Verdict::Disagrees, any_contact(judged));
        }
        out.push_back(v);
    }

    {
        ClaimVerdict v{"fixdec-fewer-tests", "FixDeC reduces the brute-force collision checks", "Abstract, Section V.C",
                       "", Verdict::NotMeasured};
        int reduced = 0, total = 0;
        std::vector<double> red;
        for (const auto* m : select(all, {"seed", "", primary, ""})) {
            ++total;
            red.push_back(m->pair_reduction);
            if (m->pair_reduction > 0.0) ++reduced;
        }
        if (total > 0) {
            const Spread s = spread_of(red);
            v.measured = "pair_reduction (1 - candidate tests / brute-force pairs) of " + primary +
                         " on the seed's scenes: " + percent(s.min, 2) + " to " + percent(s.max, 2);
            v.verdict = tally(reduced, total - reduced, total);
        }
        out.push_back(v);
    }
    return out;
}

std::vector<ClaimVerdict> judge_harness(const std::vector<Measurement>& all)
{
    std::vector<ClaimVerdict> out;
    {
        // Configurations that differ only in backend, k or group (the oracles they run) must give
        // the same simulation: the same contacts, the same motion digest, and the same
        // penetrations where both measured them.
        using Key = std::tuple<std::string, int, std::string, int, int>;
        std::map<Key, std::vector<const Measurement*>> groups;
        for (const auto& m : all)
            groups[{m.config.case_name, m.config.grid, m.config.response, m.config.substeps, m.config.frames}]
                .push_back(&m);
        int checked = 0, differing = 0;
        std::string first_difference;
        for (const auto& [key, ms] : groups) {
            if (ms.size() < 2) continue;
            ++checked;
            const auto& ref = ms.front()->counts;
            const auto ref_pen = ref[oracle::Metric::penetrations];
            for (const auto* m : ms) {
                const auto pen = m->counts[oracle::Metric::penetrations];
                if (m->counts.pairs_contact != ref.pairs_contact || (pen && ref_pen && *pen != *ref_pen) ||
                    m->trajectory != ms.front()->trajectory || m->frames_run != ms.front()->frames_run) {
                    ++differing;
                    if (first_difference.empty())
                        first_difference = " (first: " + m->config.id() + " against " + ms.front()->config.id() + ")";
                    break;
                }
            }
        }
        out.push_back(
            {"backend-invariance",
             "Every backend and every k gives the same contacts and the same trajectory (centre of mass and kinetic energy in every frame)",
             "README, Self-collision",
             std::to_string(differing) + " of " + std::to_string(checked) +
                 " groups of configurations differing only in backend or k disagree" + first_difference,
             checked == 0     ? Verdict::NotMeasured
             : differing == 0 ? Verdict::Agrees
                              : Verdict::Disagrees});
    }
    {
        int unrepeatable = 0, non_finite = 0;
        for (const auto& m : all) {
            if (!m.repeatable) ++unrepeatable;
            if (m.counts.non_finite) ++non_finite;
        }
        out.push_back({"repeatable", "Repeated runs give identical oracle counts, and no state is NaN or Inf",
                       "design: determinism",
                       std::to_string(unrepeatable) + " of " + std::to_string(all.size()) +
                           " configurations changed between repeats; " + std::to_string(non_finite) +
                           " went non-finite",
                       all.empty()                            ? Verdict::NotMeasured
                       : unrepeatable == 0 && non_finite == 0 ? Verdict::Agrees
                                                              : Verdict::Disagrees});
    }
    return out;
}

}  // namespace fixdec::app::report
