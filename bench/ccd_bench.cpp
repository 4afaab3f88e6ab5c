// BM_ccd_sample_queries/<exact|exact-rational|engine|tight-inclusion>: every Sample-Queries
// query (tests/data/ccd_sample_queries, 3,324 with ground truth) answered by four continuous
// checks, timed query by query in one measurement, so that all four see the same machine state:
//   exact           the oracle's check (oracle::check: certified filter, exact rational fallback)
//   exact-rational  the exact rational check alone (what `fixdec queries` ran before the filter)
//   engine          the ccd rung's conservative check (swept_check, separation 0, as `fixdec
//                   queries --check engine` runs it)
//   tight-inclusion the peer: Tight-Inclusion's algorithm (bench/tight_inclusion_peer.hpp) with its
//                   defaults (delta 1e-6, 1e6 iterations, no minimum separation)
// Each pass times every query with every check, the check order rotating from pass to pass; a
// query's time is its least over kPasses passes (the machine is shared: a query preempted in one
// pass is not in all of them). The measurement runs once, for the first of the four benchmarks,
// and each benchmark reports its check's counters: median, p99 (nearest rank) and mean
// microseconds per query, false positives and false negatives against gt; exact also how many the
// filter decided, tight-inclusion how many stopped at the iteration cap and took over 10 ms, and
// engine its ratios to the others (engine / other). The benchmarks' own times mean nothing. A
// false negative of any check, or a false positive of an exact one, fails its benchmark.
#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/sample_queries.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"
#include "tight_inclusion_peer.hpp"

#include "core/collision/swept_ccd.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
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

enum Checker { kExact, kExactRational, kEngine, kTightInclusion, kCheckers };
constexpr std::array<const char*, kCheckers> kNames{"exact", "exact-rational", "engine", "tight-inclusion"};

// One check's answer; `extra` counts what the check reports besides (exact: decided by the filter,
// tight-inclusion: stopped at the iteration cap).
struct Answer {
    bool collides = false;
    bool extra = false;
};

Answer answer(Checker c, const KindedQuery& k)
{
    const auto& d = k.query.doubles;
    const bool vf = k.kind == oracle::QueryKind::vertex_face;
    switch (c) {
    case kExact: {
        const oracle::CcdDecision r = oracle::check(k.kind, k.query);
        return {r.collides, r.by_filter};
    }
    case kExactRational: {
        const auto& p = k.query.points;
        return {vf ? oracle::vertex_face_ccd(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7])
                   : oracle::edge_edge_ccd(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]),
                false};
    }
    case kEngine: {
        const PairCorners x0{d[0], d[1], d[2], d[3]}, x1{d[4], d[5], d[6], d[7]};
        return {swept_check(vf ? PrimitivePair::vertex_face : PrimitivePair::edge_edge, x0, x1, 0.0).close, false};
    }
    case kTightInclusion: {
        const bench::TightInclusionResult r =
            vf ? bench::tight_inclusion_vertex_face(d) : bench::tight_inclusion_edge_edge(d);
        return {r.collides, r.capped};
    }
    case kCheckers: break;
    }
    return {};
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

constexpr int kPasses = 5;

struct CheckerResult {
    std::vector<double> us;  // least time per query over the passes
    Stats time;
    std::size_t fp = 0, fn = 0, extra = 0, over_10ms = 0;
};

struct Measurement {
    std::size_t queries = 0;
    std::array<CheckerResult, kCheckers> r;
};

Measurement measure()
{
    const std::vector<KindedQuery> queries = load_queries();
    Measurement m;
    m.queries = queries.size();
    for (auto& c : m.r) c.us.assign(queries.size(), 1e300);
    for (int pass = 0; pass < kPasses; ++pass) {
        for (std::size_t i = 0; i < queries.size(); ++i) {
            for (int j = 0; j < kCheckers; ++j) {
                const auto c = static_cast<Checker>((j + pass) % kCheckers);
                const auto start = std::chrono::steady_clock::now();
                const Answer a = answer(c, queries[i]);
                const auto stop = std::chrono::steady_clock::now();
                benchmark::DoNotOptimize(a);
                CheckerResult& r = m.r[c];
                r.us[i] = std::min(r.us[i], std::chrono::duration<double, std::micro>(stop - start).count());
                if (pass + 1 < kPasses) continue;  // the answers are deterministic: counted once
                const bool gt = queries[i].query.expected;
                r.fp += a.collides && !gt;
                r.fn += !a.collides && gt;
                r.extra += a.extra;
            }
        }
    }
    for (auto& c : m.r) {
        c.time = stats(c.us);
        c.over_10ms =
            static_cast<std::size_t>(std::count_if(c.us.begin(), c.us.end(), [](double x) { return x > 1e4; }));
    }
    return m;
}

void run(benchmark::State& state, Checker c)
{
    static const Measurement m = [] { return measure(); }();
    for (auto _ : state) benchmark::DoNotOptimize(m.queries);
    const CheckerResult& r = m.r[c];
    // A missed collision is a defect in any of the four (each is meant to be conservative), and a
    // false positive one in the exact checks: the benchmark fails instead of printing a figure.
    const bool exact = c == kExact || c == kExactRational;
    if (r.fn > 0 || (exact && r.fp > 0))
        state.SkipWithError((std::string(kNames[c]) + ": wrong answers against gt (" + std::to_string(r.fn) +
                             " false negatives, " + std::to_string(r.fp) + " false positives)")
                                .c_str());
    state.counters["queries"] = double(m.queries);
    state.counters["passes"] = kPasses;
    state.counters["median_us"] = r.time.median;
    state.counters["p99_us"] = r.time.p99;
    state.counters["mean_us"] = r.time.mean;
    state.counters["fp"] = double(r.fp);
    state.counters["fn"] = double(r.fn);
    state.counters["over_10ms"] = double(r.over_10ms);
    if (c == kExact) state.counters["filter_decided"] = double(r.extra);
    if (c == kTightInclusion) state.counters["capped"] = double(r.extra);
    if (c == kEngine) {
        for (const Checker o : {kExact, kExactRational, kTightInclusion}) {
            const std::string tag = std::string("_vs_") + kNames[o];
            state.counters["median" + tag] = r.time.median / m.r[o].time.median;
            state.counters["p99" + tag] = r.time.p99 / m.r[o].time.p99;
            state.counters["mean" + tag] = r.time.mean / m.r[o].time.mean;
        }
    }
}

const bool registered = [] {
    for (int c = 0; c < kCheckers; ++c)
        benchmark::RegisterBenchmark(
            (std::string("BM_ccd_sample_queries/") + kNames[static_cast<std::size_t>(c)]).c_str(),
            [c](benchmark::State& s) { run(s, static_cast<Checker>(c)); })
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    return true;
}();

}  // namespace
