// `fixdec queries DIR [--kind vertex-face|edge-edge|all] [--check exact|engine|all]
// [--separation D] [--json FILE]`: runs continuous collision checks on every Sample-Queries CSV
// under DIR (files named */vertex-face/*.csv or */edge-edge/*.csv, at any depth) and compares
// them with the files' gt column. `exact` (the default) is the oracle's check (certified filter,
// exact rational fallback: oracle::check); `engine` is the ccd response's conservative check
// (swept_check with separation D, on the nearest doubles: app/query_checks.hpp). Reports, per
// file and in total, the wrong answers and the median, 99th percentile and mean wall-clock time
// per query. Exit 0 when there is no false negative, 1 when there is one, 2 on bad input.
#include "app/commands.hpp"
#include "app/path_checks.hpp"
#include "app/query_checks.hpp"
#include "core/enum_names.hpp"
#include "core/io/atomic_file.hpp"
#include "core/types.hpp"
#include "oracle/continuous/sample_queries.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

namespace fixdec::app {
namespace {

namespace fs = std::filesystem;
using oracle::QueryKind;

struct QueriesArgs {
    std::string dir;
    std::string kind = "all";
    std::string check = "exact";
    std::string separation;  // parsed by parse_separation when given
    bool separation_given = false;
    std::string json;
};

struct QueryFile {
    fs::path path;
    QueryKind kind;
};

struct Tally {
    std::size_t queries = 0;
    std::size_t positives = 0;     // reported by the check
    std::size_t gt_positives = 0;  // gt = 1
    std::size_t false_positives = 0;
    std::size_t false_negatives = 0;
    std::size_t by_filter = 0;  // exact: decided by the certified filter (the rest by the exact check)
    // engine: false positives by the pair's minimum distance against the separation used
    std::size_t fp_within = 0, fp_farther = 0, fp_undetermined = 0;
    std::size_t rounded = 0;     // engine: inputs that are not exactly doubles (nearest doubles used)
    std::size_t gt_changed = 0;  // engine: of those, the ones whose exact answer differs from gt
    std::vector<double> us;      // time of each query, microseconds
    std::vector<std::size_t> fp_lines, fn_lines, gt_changed_lines;  // first line of each such query

    void add(const Tally& o)
    {
        queries += o.queries;
        positives += o.positives;
        gt_positives += o.gt_positives;
        false_positives += o.false_positives;
        false_negatives += o.false_negatives;
        by_filter += o.by_filter;
        fp_within += o.fp_within;
        fp_farther += o.fp_farther;
        fp_undetermined += o.fp_undetermined;
        rounded += o.rounded;
        gt_changed += o.gt_changed;
        us.insert(us.end(), o.us.begin(), o.us.end());
    }
};

// Median, 99th percentile (nearest rank) and mean of the per-query times.
struct TimeStats {
    double median_us = 0.0, p99_us = 0.0, mean_us = 0.0;
};

TimeStats time_stats(std::vector<double> us)
{
    TimeStats s;
    if (us.empty()) return s;
    double sum = 0.0;
    for (double x : us) sum += x;
    s.mean_us = sum / double(us.size());
    std::sort(us.begin(), us.end());
    const std::size_t n = us.size();
    s.median_us = n % 2 ? us[n / 2] : 0.5 * (us[n / 2 - 1] + us[n / 2]);
    const std::size_t rank = (99 * n + 99) / 100;  // ceil(0.99 n), at least 1
    s.p99_us = us[std::min(n, std::max<std::size_t>(rank, 1)) - 1];
    return s;
}

const char* kind_name(QueryKind k) { return k == QueryKind::vertex_face ? "vertex-face" : "edge-edge"; }

std::vector<QueryFile> find_query_files(const fs::path& dir, const std::string& kind)
{
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a directory");
    std::vector<QueryFile> files;
    fs::recursive_directory_iterator it(dir, ec), end;
    if (ec) throw InputError(dir.string() + ": cannot list: " + ec.message());
    for (; it != end; it.increment(ec)) {
        if (ec) throw InputError(dir.string() + ": cannot list: " + ec.message());
        const fs::path& p = it->path();
        if (p.extension() != ".csv" || !it->is_regular_file(ec)) continue;
        const std::string parent = p.parent_path().filename().string();
        if (parent == "vertex-face" && kind != "edge-edge") files.push_back({p, QueryKind::vertex_face});
        if (parent == "edge-edge" && kind != "vertex-face") files.push_back({p, QueryKind::edge_edge});
    }
    if (ec) throw InputError(dir.string() + ": cannot list: " + ec.message());
    std::sort(files.begin(), files.end(), [](const QueryFile& a, const QueryFile& b) { return a.path < b.path; });
    if (files.empty())
        throw InputError(dir.string() + ": no query files (expected */vertex-face/*.csv or */edge-edge/*.csv" +
                         (kind == "all" ? std::string(")") : " of kind " + kind + ")"));
    return files;
}

double elapsed_us(std::chrono::steady_clock::time_point start, std::chrono::steady_clock::time_point stop)
{
    return std::chrono::duration<double, std::micro>(stop - start).count();
}

void count_answer(Tally& t, bool hit, bool truth, std::size_t line)
{
    ++t.queries;
    t.positives += hit;
    if (hit && !truth) {
        ++t.false_positives;
        t.fp_lines.push_back(line);
    }
    if (!hit && truth) {
        ++t.false_negatives;
        t.fn_lines.push_back(line);
    }
}

Tally run_exact(const QueryFile& f, const std::vector<oracle::SampleQuery>& queries)
{
    Tally t;
    t.us.reserve(queries.size());
    for (const auto& q : queries) {
        const auto start = std::chrono::steady_clock::now();
        const oracle::CcdDecision d = oracle::check(f.kind, q);
        const auto stop = std::chrono::steady_clock::now();
        t.us.push_back(elapsed_us(start, stop));
        t.by_filter += d.by_filter;
        t.gt_positives += q.expected;
        count_answer(t, d.collides, q.expected, q.line);
    }
    return t;
}

// The engine's check on the nearest doubles, judged against the exact answer for them (gt when
// the file's rationals are doubles, as in every upstream file).
Tally run_engine(const QueryFile& f, const std::vector<oracle::SampleQuery>& queries, double separation)
{
    Tally t;
    t.us.reserve(queries.size());
    for (const auto& q : queries) {
        const EngineInput in = engine_input(f.kind, q);
        const auto start = std::chrono::steady_clock::now();
        const SweptCheck r = swept_check(in.kind, in.x0, in.x1, separation);
        const auto stop = std::chrono::steady_clock::now();
        t.us.push_back(elapsed_us(start, stop));
        t.gt_positives += q.expected;
        bool truth = q.expected;
        if (!q.exact_doubles) {
            ++t.rounded;
            truth = rounded_truth(f.kind, q);
            if (truth != q.expected) {
                ++t.gt_changed;
                t.gt_changed_lines.push_back(q.line);
            }
        }
        count_answer(t, r.close, truth, q.line);
        if (r.close && !truth) {
            switch (classify_min_distance(in, swept_separation(in.kind, in.x0, separation))) {
            case MinDistance::within: ++t.fp_within; break;
            case MinDistance::farther: ++t.fp_farther; break;
            case MinDistance::undetermined: ++t.fp_undetermined; break;
            }
        }
    }
    return t;
}

std::string counts(QueryCheck check, const Tally& t)
{
    const TimeStats s = time_stats(t.us);
    char buf[512];
    if (check == QueryCheck::exact) {
        std::snprintf(
            buf, sizeof buf,
            "queries: %zu, positives: %zu (gt %zu), false positives: %zu, false negatives: %zu, "
            "filter decided: %zu, exact check: %zu, time per query: median %.2f us, p99 %.2f us, mean %.2f us",
            t.queries, t.positives, t.gt_positives, t.false_positives, t.false_negatives, t.by_filter,
            t.queries - t.by_filter, s.median_us, s.p99_us, s.mean_us);
    } else {
        std::snprintf(buf, sizeof buf,
                      "queries: %zu, positives: %zu (gt %zu), false positives: %zu (within the separation %zu, "
                      "farther %zu, undetermined %zu), false negatives: %zu, rounded inputs: %zu (gt changed %zu), "
                      "time per query: median %.2f us, p99 %.2f us, mean %.2f us",
                      t.queries, t.positives, t.gt_positives, t.false_positives, t.fp_within, t.fp_farther,
                      t.fp_undetermined, t.false_negatives, t.rounded, t.gt_changed, s.median_us, s.p99_us, s.mean_us);
    }
    return buf;
}

nlohmann::json to_json(QueryCheck check, const Tally& t)
{
    const TimeStats s = time_stats(t.us);
    nlohmann::json j{{"queries", t.queries},
                     {"positives", t.positives},
                     {"gt_positives", t.gt_positives},
                     {"false_positives", t.false_positives},
                     {"false_negatives", t.false_negatives},
                     {"median_time_us", s.median_us},
                     {"p99_time_us", s.p99_us},
                     {"mean_time_us", s.mean_us}};
    if (check == QueryCheck::exact) {
        j["filter_decided"] = t.by_filter;
        j["exact_checked"] = t.queries - t.by_filter;
    } else {
        j["false_positives_within_separation"] = t.fp_within;
        j["false_positives_farther"] = t.fp_farther;
        j["false_positives_undetermined"] = t.fp_undetermined;
        j["rounded_inputs"] = t.rounded;
        j["gt_changed_by_rounding"] = t.gt_changed;
    }
    return j;
}

struct CheckReport {
    Tally total;
    nlohmann::json files = nlohmann::json::array();
};

// One check on every file: per-file lines, then the total.
CheckReport run_check(QueryCheck check, const fs::path& dir, const std::vector<QueryFile>& files,
                      const std::vector<std::vector<oracle::SampleQuery>>& contents, double separation)
{
    const char* label = check == QueryCheck::exact ? "" : " engine";
    CheckReport rep;
    for (std::size_t i = 0; i < files.size(); ++i) {
        const QueryFile& f = files[i];
        const Tally t = check == QueryCheck::exact ? run_exact(f, contents[i]) : run_engine(f, contents[i], separation);
        rep.total.add(t);
        const std::string rel = f.path.lexically_relative(dir).string();
        std::printf("  %s [%s]%s: %s\n", rel.c_str(), kind_name(f.kind), label, counts(check, t).c_str());
        const std::string path = f.path.string();
        for (auto line : t.fn_lines) std::printf("    false negative: %s:%zu\n", path.c_str(), line);
        for (auto line : t.fp_lines) std::printf("    false positive: %s:%zu\n", path.c_str(), line);
        for (auto line : t.gt_changed_lines)
            std::printf("    gt changed by rounding to doubles: %s:%zu\n", path.c_str(), line);
        nlohmann::json j = to_json(check, t);
        j["path"] = rel;
        j["kind"] = kind_name(f.kind);
        j["false_negative_lines"] = t.fn_lines;
        j["false_positive_lines"] = t.fp_lines;
        if (check != QueryCheck::exact) j["gt_changed_lines"] = t.gt_changed_lines;
        rep.files.push_back(std::move(j));
    }
    std::printf("total%s: %s\n", label, counts(check, rep.total).c_str());
    return rep;
}

double parse_separation(const std::string& text)
{
    std::size_t used = 0;
    double d = 0.0;
    try {
        d = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (text.empty() || used != text.size() || !std::isfinite(d) || d < 0.0)
        throw InputError("--separation: expected a finite number >= 0, got '" + text + "'");
    return d;
}

int run(const QueriesArgs& a)
{
    const fs::path dir(a.dir);
    const QueryCheck check = *enum_from_name<QueryCheck>(a.check);  // CLI11 checked the name
    const double separation = a.separation_given ? parse_separation(a.separation) : 0.0;
    if (a.separation_given && !runs_engine(check))
        throw InputError("--separation: applies to the engine's check (--check engine or all), not to --check " +
                         a.check);
    if (!a.json.empty()) check_output_file("--json", a.json);
    // Every file is parsed before anything is printed: bad input exits 2 with no partial report.
    const auto files = find_query_files(dir, a.kind);
    std::vector<std::vector<oracle::SampleQuery>> contents;
    for (const auto& f : files) contents.push_back(oracle::read_sample_queries(f.path));

    nlohmann::json doc{{"dir", a.dir},
                       {"kind", a.kind},
                       {"check", a.check},
                       {"version", FIXDEC_VERSION},
                       {"invocation", invocation()}};
    std::size_t false_negatives = 0;
    if (runs_exact(check)) {
        std::printf("fixdec queries %s: %zu files (kind %s), exact continuous checks against gt\n", a.dir.c_str(),
                    files.size(), a.kind.c_str());
        CheckReport rep = run_check(QueryCheck::exact, dir, files, contents, separation);
        false_negatives += rep.total.false_negatives;
        // The exact check's results stay at the top level, where they were before --check.
        doc["files"] = rep.files;
        doc["total"] = to_json(QueryCheck::exact, rep.total);
        doc["exact"] = {{"files", std::move(rep.files)}, {"total", doc["total"]}};
    }
    if (runs_engine(check)) {
        std::printf("fixdec queries %s: %zu files (kind %s), the engine's continuous check (swept_check, separation "
                    "%.17g, on the nearest doubles) against gt\n",
                    a.dir.c_str(), files.size(), a.kind.c_str(), separation);
        CheckReport rep = run_check(QueryCheck::engine, dir, files, contents, separation);
        false_negatives += rep.total.false_negatives;
        doc["engine"] = {{"separation", separation},
                         {"files", std::move(rep.files)},
                         {"total", to_json(QueryCheck::engine, rep.total)}};
    }

    if (!a.json.empty()) {
        try {
            write_file_atomic(a.json, doc.dump(2) + "\n");
        } catch (const std::runtime_error& e) {
            throw InputError(std::string("--json: ") + e.what());
        }
    }
    if (false_negatives > 0) {
        std::fprintf(stderr, "fixdec queries: %zu false negatives (missed collisions)\n", false_negatives);
        return 1;
    }
    return 0;
}

}  // namespace

void register_queries(CLI::App& root, CommandAction& action)
{
    auto args = std::make_shared<QueriesArgs>();
    auto* cmd = root.add_subcommand(
        "queries", "Run the exact continuous collision checks (vertex-face, edge-edge; linear motion over\n"
                   "t in [0,1], exact rational arithmetic) on Sample-Queries CSV files and compare with their\n"
                   "ground truth. DIR is searched recursively for */vertex-face/*.csv and */edge-edge/*.csv\n"
                   "(8 rows per query: x_num,x_den,y_num,y_den,z_num,z_den,gt). Prints, per file and in total,\n"
                   "queries, positives, false positives, false negatives and the median, p99 and mean time per query.\n"
                   "--check engine runs the ccd response's conservative check instead (swept_check: time\n"
                   "subdivision with separating axes; answers \"close\" unless it proves the pair farther than\n"
                   "min(D, d0/2) apart over the whole step, d0 the distance at t = 0) on the nearest doubles of\n"
                   "the file's rationals, and judges it against the exact answer for those doubles: gt when the\n"
                   "rationals are doubles (every upstream file), else the exact check on the doubles, and a\n"
                   "query whose answer rounding changed is counted (\"rounded inputs ... gt changed\") and listed.\n"
                   "Its false positives are split by the pair's minimum distance over the step against the\n"
                   "separation used (a floating-point branch and bound with a 1e-12 x extent margin): within it (a\n"
                   "legitimate \"close\"), farther, or undetermined.\n"
                   "Exit 0: no false negative; 1: some false negative; 2: bad input (missing DIR, no query\n"
                   "files, malformed CSV).");
    cmd->add_option("dir", args->dir, "Directory holding the Sample-Queries scenes")->required();
    cmd->add_option("--kind", args->kind, "Which queries to run")
        ->check(CLI::IsMember({"vertex-face", "edge-edge", "all"}))
        ->capture_default_str();
    std::vector<std::string> checks;
    for (const std::string_view n : enum_names<QueryCheck>()) checks.emplace_back(n);
    cmd->add_option("--check", args->check,
                    "Which check: exact (the oracle's), engine (the ccd response's swept_check) or all (both, in\n"
                    "that order)")
        ->check(CLI::IsMember(checks))
        ->capture_default_str();
    auto* separation =
        cmd->add_option("--separation", args->separation,
                        "The engine check's minimum separation D, in the queries' units (a number >= 0, default 0:\n"
                        "gt asks for contact, distance 0, and the queries carry no thickness; only with --check\n"
                        "engine or all)");
    cmd->add_option("--json", args->json,
                    "Also write the per-file and total counts as JSON to FILE (its folder must exist)");
    cmd->callback([args, separation, &action] {
        args->separation_given = separation->count() > 0;
        action = [args] { return run(*args); };
    });
}

}  // namespace fixdec::app
