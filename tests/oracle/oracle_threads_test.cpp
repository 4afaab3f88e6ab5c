// The cgal and contacts oracles on more than one thread (OracleOptions::threads): the same counts
// and the same records in the same order as on one, on the crumpled ball and the accordion of
// core/cloth/synthetic_configurations.hpp (penetrations, contacts and degenerate triangles
// present); the slab split of the box search against the plain grid and brute force; the
// parallel sort against std::sort.
#include "oracle/aabb_grid.hpp"
#include "oracle/details/slab_overlap.hpp"
#include "oracle/details/worker_pool.hpp"
#include "oracle/oracle.hpp"

#include "core/cloth/synthetic_configurations.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cfenv>
#include <chrono>
#include <limits>
#include <mutex>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace fixdec::oracle {
namespace {

struct Frame {
    SyntheticConfiguration config;
    std::vector<Triangle> triangles;  // two per grid quad, as the engine's cloth
};

Frame frame_of(SyntheticConfiguration c)
{
    Frame f{std::move(c), {}};
    const GridTopology& g = f.config.grid;
    for (int j = 0; j + 1 < g.ny; ++j)
        for (int i = 0; i + 1 < g.nx; ++i) {
            const std::uint32_t a = g.index(i, j), b = g.index(i + 1, j), c2 = g.index(i + 1, j + 1),
                                d = g.index(i, j + 1);
            f.triangles.push_back({a, b, c2});
            f.triangles.push_back({a, c2, d});
        }
    return f;
}

// The crumpled ball with a few particles moved onto a grid neighbour, so that some triangles
// have zero area (the collapsed-pair path and the degenerate records).
Frame crumpled_with_collapsed_triangles(int n)
{
    Frame f = frame_of(crumpled_ball(n, 1));
    for (std::uint32_t p = 37; p + 1 < f.config.x.cols(); p += 977) f.config.x.col(p) = f.config.x.col(p + 1);
    return f;
}

FrameInput input_of(const Frame& f, bool mesh_rule)
{
    FrameInput in;
    in.frame = 3;
    in.x = &f.config.x;
    in.triangles = &f.triangles;
    in.thickness = f.config.thickness;
    if (!mesh_rule) in.grid = f.config.grid;
    in.neighbour_rings = f.config.neighbour_rings;
    return in;
}

void expect_same(const FrameVerdict& a, const FrameVerdict& b, const std::string& what)
{
    EXPECT_EQ(a.penetrations, b.penetrations) << what;
    EXPECT_EQ(a.contacts, b.contacts) << what;
    EXPECT_EQ(a.missed_contacts, b.missed_contacts) << what;
    EXPECT_EQ(a.extra_contacts, b.extra_contacts) << what;
    EXPECT_EQ(a.duplicate_contacts, b.duplicate_contacts) << what;
    EXPECT_EQ(a.detections_judged, b.detections_judged) << what;
    ASSERT_EQ(a.discrepancies.size(), b.discrepancies.size()) << what;
    for (std::size_t k = 0; k < a.discrepancies.size(); ++k) {
        const Discrepancy& x = a.discrepancies[k];
        const Discrepancy& y = b.discrepancies[k];
        const bool same = x.frame == y.frame && x.substep == y.substep && x.kind == y.kind && x.oracle == y.oracle &&
                          x.ids == y.ids && x.coordinates == y.coordinates && x.distance == y.distance &&
                          x.time_of_impact == y.time_of_impact && x.detail == y.detail;
        ASSERT_TRUE(same) << what << ": record " << k << " differs";
    }
}

std::size_t count_kind(const FrameVerdict& v, DiscrepancyKind kind)
{
    return static_cast<std::size_t>(std::count_if(v.discrepancies.begin(), v.discrepancies.end(),
                                                  [&](const Discrepancy& d) { return d.kind == kind; }));
}

// Two checks in a row on each oracle (the second reuses the buffers the first grew).
FrameVerdict check_twice(const std::string& name, int threads, const FrameInput& in)
{
    auto oracle = make_oracle(name, OracleOptions{threads});
    FrameVerdict first;
    oracle->check(in, first);
    FrameVerdict v;
    oracle->check(in, v);
    expect_same(first, v, name + " check repeated on " + std::to_string(threads) + " threads");
    return v;
}

TEST(OracleThreads, CgalSameRecordsOnTwoAndThreeThreadsOnCrumpledAndAccordion)
{
    const Frame frames[] = {frame_of(crumpled_ball(96, 1)), frame_of(accordion_fold(96)),
                            crumpled_with_collapsed_triangles(96)};
    const char* names[] = {"crumpled", "accordion", "crumpled with zero-area triangles"};
    for (int f = 0; f < 3; ++f) {
        const FrameInput in = input_of(frames[f], true);
        const FrameVerdict one = check_twice("cgal", 1, in);
        if (f != 1) {
            EXPECT_GT(one.penetrations, 1000u) << names[f];
        }
        if (f == 2) {
            EXPECT_GT(count_kind(one, DiscrepancyKind::degenerate_triangle), 10u);
        }
        for (int threads : {2, 3}) expect_same(one, check_twice("cgal", threads, in), names[f]);
    }
}

// The engine's pairs: the ground truth with every 7th pair left out, every 11th repeated the
// other way round, plus neighbour pairs and far pairs that are no contact.
std::vector<ParticlePair> faulty_engine_pairs(const FrameInput& in)
{
    FrameVerdict v;
    FrameInput truth_in = in;
    auto oracle = make_oracle("contacts");
    // The ground truth itself, from the oracle's missed records against an empty detection.
    const std::vector<ParticlePair> none;
    truth_in.engine_contacts = &none;
    oracle->check(truth_in, v);
    std::vector<ParticlePair> engine;
    std::size_t k = 0;
    for (const Discrepancy& d : v.discrepancies) {
        if (d.kind != DiscrepancyKind::missed_contact) continue;
        const auto i = static_cast<std::uint32_t>(d.ids[0]), j = static_cast<std::uint32_t>(d.ids[1]);
        if (k % 7 != 3) engine.push_back({j, i});
        if (k % 11 == 5) engine.push_back({i, j});
        ++k;
    }
    const auto n = static_cast<std::uint32_t>(in.x->cols());
    for (std::uint32_t p = 0; p + 1 < n; p += 101) engine.push_back({p, p + 1});
    for (std::uint32_t p = 0; p + n / 2 < n; p += 113) engine.push_back({p + n / 2, p});
    return engine;
}

TEST(OracleThreads, ContactsSameRecordsOnTwoAndThreeThreadsOnCrumpledAndAccordion)
{
    const Frame frames[] = {frame_of(crumpled_ball(96, 1)), frame_of(accordion_fold(96))};
    const char* names[] = {"crumpled", "accordion"};
    for (int f = 0; f < 2; ++f)
        for (bool mesh_rule : {false, true}) {
            FrameInput in = input_of(frames[f], mesh_rule);
            const std::vector<ParticlePair> engine = faulty_engine_pairs(in);
            in.engine_contacts = &engine;
            const std::string what = std::string(names[f]) + (mesh_rule ? ", mesh rule" : ", grid rule");
            const FrameVerdict one = check_twice("contacts", 1, in);
            EXPECT_GT(one.contacts, 5000u) << what;
            EXPECT_GT(one.missed_contacts, 500u) << what;
            EXPECT_GT(one.extra_contacts, 100u) << what;
            EXPECT_GT(one.duplicate_contacts, 100u) << what;
            for (int threads : {2, 3}) {
                expect_same(one, check_twice("contacts", threads, in), what);
                // A detection judged inside a substep, too.
                FrameInput sub = in;
                sub.substep = 2;
                FrameVerdict a, b;
                make_oracle("contacts")->check_detection(sub, a);
                make_oracle("contacts", OracleOptions{threads})->check_detection(sub, b);
                expect_same(a, b, what + ", check_detection");
            }
        }
}

TEST(OracleThreads, ThreadsBelowOneIsAnInputError)
{
    EXPECT_THROW(make_oracle("cgal", OracleOptions{0}), InputError);
    EXPECT_THROW(make_oracle("contacts", OracleOptions{-1}), InputError);
    EXPECT_THROW(WorkerPool(0), InputError);
}

// A bad input is the same InputError on two threads, where the check runs inside the pool's
// arena (WorkerPool::execute), as on one.
TEST(OracleThreads, BadInputIsAnInputErrorOnTwoThreads)
{
    Frame f = frame_of(crumpled_ball(8, 1));
    f.config.x(1, 5) = std::numeric_limits<double>::quiet_NaN();
    const FrameInput in = input_of(f, false);
    for (const std::string name : {"cgal", "contacts"})
        for (int threads : {1, 2}) {
            auto oracle = make_oracle(name, OracleOptions{threads});
            FrameVerdict v;
            EXPECT_THROW(oracle->check(in, v), InputError) << name << ", " << threads << " threads";
        }
    std::atomic<int> ran{0};
    WorkerPool pool(2);
    EXPECT_THROW(pool.execute([&] {
        pool.for_tasks(4, [&](std::size_t) { ++ran; });
        throw InputError("from inside the arena");
    }),
                 InputError);
    EXPECT_EQ(ran.load(), 4);
}

// Every task sees the caller's rounding mode and traps, on whichever thread it runs: TBB's
// propagation of the caller's floating-point settings, which the pool relies on (worker_pool.hpp).
// The tasks sleep (200 ms in all), so that the second thread takes some of them even on a loaded
// machine; the test fails if it took none.
TEST(OracleThreads, TasksRunUnderTheCallersRoundingAndTraps)
{
    WorkerPool pool(2);
    std::mutex m;
    std::set<std::thread::id> ran_on;
    std::vector<int> round(200, -1), traps(200, -1);
    const int caller_traps = fegetexcept();
    std::fesetround(FE_UPWARD);
    feenableexcept(FE_DIVBYZERO);
    pool.for_tasks(round.size(), [&](std::size_t t) {
        round[t] = std::fegetround();
        traps[t] = fegetexcept();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const std::lock_guard<std::mutex> lock(m);
        ran_on.insert(std::this_thread::get_id());
    });
    fedisableexcept(FE_DIVBYZERO & ~caller_traps);
    std::fesetround(FE_TONEAREST);
    for (std::size_t t = 0; t < round.size(); ++t) {
        EXPECT_EQ(round[t], FE_UPWARD) << "task " << t;
        EXPECT_EQ(traps[t], caller_traps | FE_DIVBYZERO) << "task " << t;
    }
    // Both threads must have run tasks, else the check above says nothing about the second one.
    EXPECT_GE(ran_on.size(), 2u) << "the second thread took no task";
}

std::vector<IndexPair> sorted(std::vector<IndexPair> v)
{
    std::sort(v.begin(), v.end());
    return v;
}

std::vector<IndexPair> brute_force(const std::vector<Aabb>& boxes)
{
    std::vector<IndexPair> out;
    for (std::uint32_t i = 0; i < boxes.size(); ++i)
        for (std::uint32_t j = i + 1; j < boxes.size(); ++j)
            if (boxes[i].overlaps(boxes[j])) out.emplace_back(i, j);
    return out;
}

// Lattice boxes (exact touching everywhere, many lower bounds equal to a cut), a stack of
// identical boxes (every cut at the same value) and tiny inputs.
TEST(OracleThreads, SlabSearchFindsEveryOverlapOnce)
{
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> pos(0, 12), size(0, 3);
    std::vector<std::vector<Aabb>> inputs;
    for (int n : {0, 1, 2, 3, 50, 700}) {
        std::vector<Aabb> boxes(static_cast<std::size_t>(n));
        for (Aabb& b : boxes)
            for (int k = 0; k < 3; ++k) {
                b.lo[k] = pos(rng);
                b.hi[k] = b.lo[k] + size(rng);
            }
        inputs.push_back(boxes);
    }
    Aabb same;
    same.hi = {1, 1, 1};
    inputs.emplace_back(40, same);
    for (int threads : {1, 2, 3, 4}) {
        WorkerPool pool(threads);
        SlabOverlapFinder finder;
        for (const auto& boxes : inputs) {
            std::vector<IndexPair> out;
            finder.self_pairs(boxes, out, pool);
            const std::vector<IndexPair> expected = brute_force(boxes);
            EXPECT_EQ(out.size(), expected.size()) << threads << " threads, " << boxes.size() << " boxes";
            EXPECT_EQ(sorted(out), expected) << threads << " threads, " << boxes.size() << " boxes";
            for (const auto& [i, j] : out) {
                EXPECT_LT(i, j);
            }
        }
    }
}

TEST(OracleThreads, ParallelSortIsStdSort)
{
    std::mt19937 rng(9);
    std::uniform_int_distribution<std::uint32_t> id(0, 3000);
    for (int threads : {1, 2, 3, 5})
        for (std::size_t n : {0u, 5u, 4095u, 4096u, 20001u}) {
            std::vector<ParticlePair> v(n), tmp;
            for (ParticlePair& p : v) p = {id(rng), id(rng)};
            std::vector<ParticlePair> expected = v;
            std::sort(expected.begin(), expected.end());
            WorkerPool pool(threads);
            parallel_sort(pool, v, tmp);
            EXPECT_EQ(v, expected) << threads << " threads, " << n << " pairs";
        }
}

// The radix sort of index pairs (sort_run) over the bits in use: ids of one to 32 bits in either
// half, in and above the part sizes where it takes over from std::sort, std::pair ids included.
TEST(OracleThreads, RadixSortOfIndexPairsIsStdSort)
{
    std::mt19937_64 rng(17);
    for (int threads : {1, 2, 3})
        for (const int bits_i : {1, 11, 12, 22, 23, 32})
            for (const int bits_j : {1, 11, 14, 32})
                for (const std::size_t n : {63u, 64u, 1000u, 9000u}) {
                    const auto draw = [&](int bits) {
                        return static_cast<std::uint32_t>(rng() & ((std::uint64_t{1} << bits) - 1));
                    };
                    std::vector<ParticlePair> v(n), tmp(3);
                    std::vector<std::pair<std::uint32_t, std::uint32_t>> w(n), wtmp;
                    for (std::size_t k = 0; k < n; ++k) {
                        v[k] = {draw(bits_i), draw(bits_j)};
                        w[k] = {v[k].i, v[k].j};
                    }
                    std::vector<ParticlePair> expected = v;
                    std::sort(expected.begin(), expected.end());
                    std::vector<std::pair<std::uint32_t, std::uint32_t>> wexpected = w;
                    std::sort(wexpected.begin(), wexpected.end());
                    WorkerPool pool(threads);
                    parallel_sort(pool, v, tmp);
                    parallel_sort(pool, w, wtmp);
                    EXPECT_EQ(v, expected) << threads << " threads, " << bits_i << "/" << bits_j << " bits, " << n;
                    EXPECT_EQ(w, wexpected) << threads << " threads, " << bits_i << "/" << bits_j << " bits, " << n;
                }
}

// The sorted concatenation of a few lists (the contact search's per-task pairs) is std::sort of
// their concatenation, for lists of every size (empty ones too) below and above the size where
// the sort splits into one part per thread, the parts' bounds falling inside lists and between.
TEST(OracleThreads, ParallelSortConcatIsStdSortOfTheConcatenation)
{
    std::mt19937 rng(31);
    std::uniform_int_distribution<std::uint32_t> id(0, 5000);
    const std::vector<std::vector<std::size_t>> shapes = {
        {}, {0}, {7}, {4095}, {4096}, {3, 0, 5000, 1, 0}, {2048, 2048}, {1, 9000, 0, 0, 4321, 17}, {0, 0, 0}};
    for (int threads : {1, 2, 3})
        for (const std::vector<std::size_t>& sizes : shapes) {
            std::vector<std::vector<ParticlePair>> lists(sizes.size() + 1);  // one more, left out
            std::vector<ParticlePair> expected;
            for (std::size_t l = 0; l < sizes.size(); ++l) {
                lists[l].resize(sizes[l]);
                for (ParticlePair& p : lists[l]) p = {id(rng), id(rng)};
                expected.insert(expected.end(), lists[l].begin(), lists[l].end());
            }
            lists.back() = {{1, 2}, {3, 4}};
            std::sort(expected.begin(), expected.end());
            std::vector<ParticlePair> v = {{9, 9}}, tmp;  // replaced
            WorkerPool pool(threads);
            pool.execute([&] { parallel_sort_concat(pool, lists, sizes.size(), v, tmp); });
            EXPECT_EQ(v, expected) << threads << " threads, " << sizes.size() << " lists, " << expected.size();
        }
}

// A sorted list is left as it is; one out of order only across the seam of two checked pieces
// (each piece sorted by itself) is still sorted.
TEST(OracleThreads, ParallelSortTellsASeamOutOfOrder)
{
    for (int threads : {1, 2, 3})
        for (const std::size_t n : {100u, 4096u, 9001u}) {
            std::vector<ParticlePair> sorted(n), tmp;
            for (std::size_t k = 0; k < n; ++k)
                sorted[k] = {static_cast<std::uint32_t>(k / 3), static_cast<std::uint32_t>(k)};
            WorkerPool pool(threads);
            std::vector<ParticlePair> v = sorted;
            parallel_sort(pool, v, tmp);
            EXPECT_EQ(v, sorted);
            const std::size_t pieces = n < 4096 ? 1 : static_cast<std::size_t>(threads);
            for (std::size_t p = 1; p < pieces; ++p) {
                // The first element of piece p made the largest: piece p - 1 and piece p are
                // each ascending, the seam is not.
                v = sorted;
                const std::size_t seam = p * n / pieces;
                std::rotate(v.begin() + static_cast<std::ptrdiff_t>(seam - 1),
                            v.begin() + static_cast<std::ptrdiff_t>(seam),
                            v.begin() + static_cast<std::ptrdiff_t>(seam + 1));
                ASSERT_FALSE(std::is_sorted(v.begin(), v.end()));
                parallel_sort(pool, v, tmp);
                EXPECT_EQ(v, sorted) << threads << " threads, " << n << " pairs, seam " << seam;
            }
        }
}

// Equal keys told apart by a tag: the pieces must reproduce std::merge's order of ties too.
struct Tagged {
    int key = 0, tag = 0;
    bool operator<(const Tagged& o) const { return key < o.key; }
    bool operator==(const Tagged& o) const { return key == o.key && tag == o.tag; }
};

TEST(OracleThreads, ParallelMergeIsStdMergeTiesIncluded)
{
    std::mt19937 rng(13);
    std::uniform_int_distribution<int> key(0, 40);
    for (int threads : {1, 2, 3})
        for (std::size_t pieces : {1u, 2u, 3u, 7u})
            for (const auto& [na, nb] : {std::pair<std::size_t, std::size_t>{0, 0},
                                         {0, 9},
                                         {9, 0},
                                         {1, 1},
                                         {300, 17},
                                         {17, 300},
                                         {1000, 1000}}) {
                std::vector<Tagged> a(na), b(nb);
                int tag = 0;
                for (Tagged& t : a) t = {key(rng), tag++};
                for (Tagged& t : b) t = {key(rng), tag++};
                std::stable_sort(a.begin(), a.end());
                std::stable_sort(b.begin(), b.end());
                std::vector<Tagged> expected(na + nb), out(na + nb);
                std::merge(a.begin(), a.end(), b.begin(), b.end(), expected.begin());
                WorkerPool pool(threads);
                parallel_merge(pool, pieces, a.begin(), na, b.begin(), nb, out.begin());
                EXPECT_TRUE(out == expected) << threads << " threads, " << pieces << " pieces, " << na << " + " << nb;
            }
}

// collect_marked: the marked indices' values in index order, appended, for every grain.
TEST(OracleThreads, CollectMarkedKeepsIndexOrder)
{
    std::mt19937 rng(17);
    std::bernoulli_distribution mark(0.3);
    for (int threads : {1, 2, 3})
        for (std::size_t n : {0u, 1u, 5u, 1000u, 4099u})
            for (std::size_t grain : {1u, 7u, 1024u}) {
                std::vector<char> marked(n);
                for (char& m : marked) m = mark(rng) ? 1 : 0;
                std::vector<std::size_t> expected = {12345}, out = {12345}, offsets;
                for (std::size_t k = 0; k < n; ++k) {
                    if (marked[k]) expected.push_back(3 * k + 1);
                }
                WorkerPool pool(threads);
                collect_marked(pool, marked, grain, offsets, out, [](std::size_t k) { return 3 * k + 1; });
                EXPECT_EQ(out, expected) << threads << " threads, " << n << " indices, grain " << grain;
            }
}

}  // namespace
}  // namespace fixdec::oracle
