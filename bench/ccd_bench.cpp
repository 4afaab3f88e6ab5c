// BM_ccd_sample_queries: every Sample-Queries query (tests/data/ccd_sample_queries, 3,324 with
// ground truth) timed twice per pass, interleaved query by query so that both see the same
// machine state: the exact rational check alone (the baseline: what `fixdec queries` ran before
// the filter) and the filtered entry point (oracle::check: certified filter, exact fallback).
// Counters: median, p99 (nearest rank) and mean microseconds per query of each (least of 5 passes), their ratios
// (filtered / exact), how many queries the filter decided, and the wrong answers of each (must
// be 0).
#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/sample_queries.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace fixdec;
namespace fs = std::filesystem;

struct KindedQuery {
    oracle::QueryKind kind;
    oracle::SampleQuery query;
};

std::vector<KindedQuery> load_queries()
{
    std::vector<KindedQuery> out;
    const fs::path root = fs::path(FIXDEC_SOURCE_DIR) / "tests" / "data" / "ccd_sample_queries";
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(root))
        if (e.is_regular_file() && e.path().extension() == ".csv") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        const std::string dir = f.parent_path().filename().string();
        if (dir != "vertex-face" && dir != "edge-edge") continue;
        const auto kind = dir == "vertex-face" ? oracle::QueryKind::vertex_face : oracle::QueryKind::edge_edge;
        for (auto& q : oracle::read_sample_queries(f)) out.push_back({kind, std::move(q)});
    }
    return out;
}

bool exact_only(const KindedQuery& k)
{
    const auto& p = k.query.points;
    if (k.kind == oracle::QueryKind::vertex_face)
        return oracle::vertex_face_ccd(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
    return oracle::edge_edge_ccd(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
}

struct Stats {
    double median = 0.0, p99 = 0.0, mean = 0.0;
};

Stats stats(std::vector<double> us)
{
    Stats s;
    double sum = 0.0;
    for (double x : us) sum += x;
    s.mean = sum / double(us.size());
    std::sort(us.begin(), us.end());
    const std::size_t n = us.size();
    s.median = n % 2 ? us[n / 2] : 0.5 * (us[n / 2 - 1] + us[n / 2]);
    s.p99 = us[std::max<std::size_t>((99 * n + 99) / 100, 1) - 1];
    return s;
}

template <class F>
double time_us(F&& f, bool& answer)
{
    const auto start = std::chrono::steady_clock::now();
    answer = f();
    const auto stop = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::micro>(stop - start).count();
}

// Per query, the least time over kPasses passes: the machine is shared, and a query preempted in
// one pass is not in all of them.
constexpr int kPasses = 5;

void BM_ccd_sample_queries(benchmark::State& state)
{
    const std::vector<KindedQuery> queries = load_queries();
    const std::size_t n = queries.size();
    std::vector<double> exact_us, filtered_us;
    std::size_t by_filter = 0, exact_wrong = 0, filtered_wrong = 0;
    for (auto _ : state) {
        exact_us.assign(n, 1e300);
        filtered_us.assign(n, 1e300);
        for (int pass = 0; pass < kPasses; ++pass) {
            by_filter = exact_wrong = filtered_wrong = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const KindedQuery& k = queries[i];
                bool a = false, b = false;
                exact_us[i] = std::min(exact_us[i], time_us([&] { return exact_only(k); }, a));
                oracle::CcdDecision d;
                filtered_us[i] = std::min(filtered_us[i], time_us(
                                                              [&] {
                                                                  d = oracle::check(k.kind, k.query);
                                                                  return d.collides;
                                                              },
                                                              b));
                by_filter += d.by_filter;
                exact_wrong += a != k.query.expected;
                filtered_wrong += b != k.query.expected;
            }
        }
    }
    const Stats e = stats(exact_us), f = stats(filtered_us);
    state.counters["queries"] = double(queries.size());
    state.counters["filter_decided"] = double(by_filter);
    state.counters["exact_wrong"] = double(exact_wrong);
    state.counters["filtered_wrong"] = double(filtered_wrong);
    state.counters["exact_median_us"] = e.median;
    state.counters["exact_p99_us"] = e.p99;
    state.counters["exact_mean_us"] = e.mean;
    state.counters["filtered_median_us"] = f.median;
    state.counters["filtered_p99_us"] = f.p99;
    state.counters["filtered_mean_us"] = f.mean;
    state.counters["ratio_median"] = f.median / e.median;
    state.counters["ratio_p99"] = f.p99 / e.p99;
    state.counters["ratio_mean"] = f.mean / e.mean;
}

BENCHMARK(BM_ccd_sample_queries)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
