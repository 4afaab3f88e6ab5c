#include "app/report/seed_tables.hpp"

#include <algorithm>
#include <optional>
#include <tuple>

namespace fixdec::app::report {

std::string min_median_max(const Spread& s)
{
    if (s.count == 0) return "not measured";
    return fixed(s.min) + " / " + fixed(s.median) + " / " + fixed(s.max);
}

std::string case_with_grid(const Measurement& m)
{
    return m.config.case_name + " (" + std::to_string(m.config.grid) + "x" + std::to_string(m.config.grid) + ", " +
           std::to_string(m.frames_run) + " frames)";
}

std::vector<std::string> seed_fixdec_backends(const std::vector<Measurement>& all)
{
    std::vector<std::string> out;
    for (const auto& b : backends_in(select(all, {"seed", "", "", ""})))
        if (is_fixdec_backend(b)) out.push_back(b);
    std::stable_partition(out.begin(), out.end(), [](const std::string& b) { return b == "fixdec"; });
    return out;
}

MarkdownTable seed_table_1_reproduced(const std::vector<Measurement>& all)
{
    MarkdownTable t;
    t.id = "table-1";
    t.headers = {"seed row",
                 "our case",
                 "seed (ms)",
                 "ours: self-collision ms/frame (min / median / max)",
                 "ours: frame ms (median)",
                 "penetrations / frame",
                 "missed contacts / frame"};
    t.aligns = {Align::Left, Align::Left, Align::Right, Align::Right, Align::Right, Align::Right, Align::Right};
    for (const auto& r : seed_table_1()) {
        const Measurement* m = find_one(all, {"seed", r.case_name, r.backend, r.response});
        if (!m) {
            t.add_row({r.label, r.case_name, fixed(r.seed_ms, 0), "not measured", "", "", ""});
            continue;
        }
        t.add_row({r.label, case_with_grid(*m) + ", " + r.backend, fixed(r.seed_ms, 0), min_median_max(m->collision()),
                   fixed(m->frame().median), sig3(judged_run(all, *m).penetrations_per_frame()),
                   sig3(m->missed_per_frame())});
    }
    return t;
}

MarkdownTable seed_table_2_reproduced(const std::vector<Measurement>& all)
{
    const auto fixdec_backends = seed_fixdec_backends(all);
    const std::string primary = fixdec_backends.empty() ? "fixdec" : fixdec_backends.front();
    MarkdownTable t;
    t.id = "table-2";
    t.headers = {"seed row", "our case", "seed (ms)", "ours: " + primary + " (min / median / max)"};
    for (std::size_t b = 1; b < fixdec_backends.size(); ++b)
        t.headers.push_back("ours: " + fixdec_backends[b] + " (median)");
    t.headers.insert(t.headers.end(), {"ours: brute force (median)", "brute / " + primary,
                                       "missed contacts (" + primary + ")", "penetrations / frame (" + primary + ")"});
    t.aligns.assign(t.headers.size(), Align::Right);
    t.aligns[0] = t.aligns[1] = Align::Left;

    const SeedAverages seed;
    // The averages are means of the per-configuration medians; empty unless every row was measured.
    auto mean_median = [&](const std::string& backend, const std::vector<SeedRow>& rows) -> std::optional<double> {
        std::vector<double> v;
        for (const auto& r : rows)
            if (const Measurement* m = find_one(all, {"seed", r.case_name, backend, r.response}))
                v.push_back(m->collision().median);
        if (v.empty() || v.size() != rows.size()) return std::nullopt;
        return mean_of(v);
    };
    auto ms = [](std::optional<double> v) { return v ? fixed(*v) : std::string("not measured"); };
    auto ratio = [](std::optional<double> num, std::optional<double> den) {
        return num && den && *den > 0.0 ? sig3(*num / *den) + "x" : std::string("n/a");
    };
    const auto& rows = seed_table_2_rows();
    {
        std::vector<std::string> row = {"FixDeC (average)", "mean of the six rows below", fixed(seed.fixdec_ms, 0)};
        const auto fx = mean_median(primary, rows);
        row.push_back(ms(fx));
        for (std::size_t b = 1; b < fixdec_backends.size(); ++b)
            row.push_back(ms(mean_median(fixdec_backends[b], rows)));
        const auto br = mean_median("brute", rows);
        // A sum or mean over the rows is "not measured" when any row's count is.
        std::optional<std::uint64_t> missed = 0;
        std::vector<double> pen;
        bool pen_measured = true;
        for (const auto& r : rows)
            if (const Measurement* m = find_one(all, {"seed", r.case_name, primary, r.response})) {
                const auto mc = m->counts[oracle::Metric::missed_contacts];
                missed = missed && mc ? std::optional<std::uint64_t>(*missed + *mc) : std::nullopt;
                const auto p = judged_run(all, *m).penetrations_per_frame();
                if (p) pen.push_back(*p);
                pen_measured = pen_measured && p;
            }
        row.insert(row.end(), {ms(br), ratio(br, fx), count(missed),
                               pen_measured ? sig3(mean_of(pen)) : std::string("not measured")});
        t.add_row(row);
    }
    const std::vector<std::tuple<std::string, std::string, double>> without = {
        {"Particles collision method (PCM), no clusters (average)", "pcm", seed.pcm_brute_ms},
        {"Improvement method (IM), no clusters (average)", "im", seed.im_brute_ms}};
    for (const auto& [label, response, seed_ms] : without) {
        std::vector<SeedRow> same;
        for (const auto& r : rows)
            if (r.response == response) same.push_back(r);
        std::vector<std::string> row = {label, "brute force, mean over the three scenes", fixed(seed_ms, 0), "—"};
        for (std::size_t b = 1; b < fixdec_backends.size(); ++b) row.push_back("—");
        row.insert(row.end(), {ms(mean_median("brute", same)), "—", "—", "—"});
        t.add_row(row);
    }
    for (const auto& r : rows) {
        const Measurement* m = find_one(all, {"seed", r.case_name, primary, r.response});
        const Measurement* brute = find_one(all, {"seed", r.case_name, "brute", r.response});
        std::vector<std::string> row = {r.label, m ? case_with_grid(*m) : r.case_name, fixed(r.seed_ms, 0),
                                        m ? min_median_max(m->collision()) : "not measured"};
        for (std::size_t b = 1; b < fixdec_backends.size(); ++b) {
            const Measurement* o = find_one(all, {"seed", r.case_name, fixdec_backends[b], r.response});
            row.push_back(o ? fixed(o->collision().median) : "not measured");
        }
        const std::string br = brute ? fixed(brute->collision().median) : "not measured";
        row.insert(row.end(), {br,
                               m && brute && m->collision().median > 0
                                   ? sig3(brute->collision().median / m->collision().median) + "x"
                                   : "n/a",
                               m ? count(m->counts[oracle::Metric::missed_contacts]) : "",
                               m ? sig3(judged_run(all, *m).penetrations_per_frame()) : ""});
        t.add_row(row);
    }
    return t;
}

}  // namespace fixdec::app::report
