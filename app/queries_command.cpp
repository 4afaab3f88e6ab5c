// `fixdec queries DIR [--kind vertex-face|edge-edge|all] [--json FILE]`: runs the exact
// continuous collision checks (certified filter, exact rational fallback: oracle::check) on every
// Sample-Queries CSV under DIR (files named */vertex-face/*.csv or */edge-edge/*.csv, at any
// depth) and compares them with the files' gt column. Reports, per file and in total, how many
// queries the filter decided and the median, 99th percentile and mean wall-clock time per query.
// Exit 0 when there is no false negative, 1 when there is one, 2 on bad input.
#include "app/commands.hpp"
#include "app/path_checks.hpp"
#include "core/io/atomic_file.hpp"
#include "core/types.hpp"
#include "oracle/continuous/sample_queries.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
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
    std::size_t by_filter = 0;                    // decided by the certified filter (the rest by the exact check)
    std::vector<double> us;                       // time of each query, microseconds
    std::vector<std::size_t> fp_lines, fn_lines;  // first line of each wrong query

    void add(const Tally& o)
    {
        queries += o.queries;
        positives += o.positives;
        gt_positives += o.gt_positives;
        false_positives += o.false_positives;
        false_negatives += o.false_negatives;
        by_filter += o.by_filter;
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

Tally run_file(const QueryFile& f, const std::vector<oracle::SampleQuery>& queries)
{
    Tally t;
    t.us.reserve(queries.size());
    for (const auto& q : queries) {
        const auto start = std::chrono::steady_clock::now();
        const oracle::CcdDecision d = oracle::check(f.kind, q);
        const auto stop = std::chrono::steady_clock::now();
        t.us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
        const bool hit = d.collides;
        ++t.queries;
        t.by_filter += d.by_filter;
        t.positives += hit;
        t.gt_positives += q.expected;
        if (hit && !q.expected) {
            ++t.false_positives;
            t.fp_lines.push_back(q.line);
        }
        if (!hit && q.expected) {
            ++t.false_negatives;
            t.fn_lines.push_back(q.line);
        }
    }
    return t;
}

std::string counts(const Tally& t)
{
    const TimeStats s = time_stats(t.us);
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "queries: %zu, positives: %zu (gt %zu), false positives: %zu, false negatives: %zu, "
                  "filter decided: %zu, exact check: %zu, time per query: median %.2f us, p99 %.2f us, mean %.2f us",
                  t.queries, t.positives, t.gt_positives, t.false_positives, t.false_negatives, t.by_filter,
                  t.queries - t.by_filter, s.median_us, s.p99_us, s.mean_us);
    return buf;
}

nlohmann::json to_json(const Tally& t)
{
    const TimeStats s = time_stats(t.us);
    return {{"queries", t.queries},
            {"positives", t.positives},
            {"gt_positives", t.gt_positives},
            {"false_positives", t.false_positives},
            {"false_negatives", t.false_negatives},
            {"filter_decided", t.by_filter},
            {"exact_checked", t.queries - t.by_filter},
            {"median_time_us", s.median_us},
            {"p99_time_us", s.p99_us},
            {"mean_time_us", s.mean_us}};
}

int run(const QueriesArgs& a)
{
    const fs::path dir(a.dir);
    if (!a.json.empty()) check_output_file("--json", a.json);
    // Every file is parsed before anything is printed: bad input exits 2 with no partial report.
    const auto files = find_query_files(dir, a.kind);
    std::vector<std::vector<oracle::SampleQuery>> contents;
    for (const auto& f : files) contents.push_back(oracle::read_sample_queries(f.path));

    std::printf("fixdec queries %s: %zu files (kind %s), exact continuous checks against gt\n", a.dir.c_str(),
                files.size(), a.kind.c_str());
    Tally total;
    nlohmann::json jfiles = nlohmann::json::array();
    for (std::size_t i = 0; i < files.size(); ++i) {
        const QueryFile& f = files[i];
        const Tally t = run_file(f, contents[i]);
        total.add(t);
        const std::string rel = f.path.lexically_relative(dir).string();
        std::printf("  %s [%s]: %s\n", rel.c_str(), kind_name(f.kind), counts(t).c_str());
        for (auto line : t.fn_lines) std::printf("    false negative: %s:%zu\n", f.path.string().c_str(), line);
        for (auto line : t.fp_lines) std::printf("    false positive: %s:%zu\n", f.path.string().c_str(), line);
        nlohmann::json j = to_json(t);
        j["path"] = rel;
        j["kind"] = kind_name(f.kind);
        j["false_negative_lines"] = t.fn_lines;
        j["false_positive_lines"] = t.fp_lines;
        jfiles.push_back(std::move(j));
    }
    std::printf("total: %s\n", counts(total).c_str());

    if (!a.json.empty()) {
        nlohmann::json doc{{"dir", a.dir},
                           {"kind", a.kind},
                           {"version", FIXDEC_VERSION},
                           {"invocation", invocation()},
                           {"files", std::move(jfiles)},
                           {"total", to_json(total)}};
        try {
            write_file_atomic(a.json, doc.dump(2) + "\n");
        } catch (const std::runtime_error& e) {
            throw InputError(std::string("--json: ") + e.what());
        }
    }
    if (total.false_negatives > 0) {
        std::fprintf(stderr, "fixdec queries: %zu false negatives (missed collisions)\n", total.false_negatives);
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
                   "queries, positives, false positives, false negatives and the mean time per query.\n"
                   "Exit 0: no false negative; 1: some false negative; 2: bad input (missing DIR, no query\n"
                   "files, malformed CSV).");
    cmd->add_option("dir", args->dir, "Directory holding the Sample-Queries scenes")->required();
    cmd->add_option("--kind", args->kind, "Which queries to run")
        ->check(CLI::IsMember({"vertex-face", "edge-edge", "all"}))
        ->capture_default_str();
    cmd->add_option("--json", args->json,
                    "Also write the per-file and total counts as JSON to FILE (its folder must exist)");
    cmd->callback([args, &action] { action = [args] { return run(*args); }; });
}

}  // namespace fixdec::app
