// FixDeC's thread scheduling alone (core/broadphase/details/fixdec_scheduler.hpp): every index
// runs once, in one or many workers, the states of a call hold that call's work only and are
// finished once after it; the two-halves merge of two sorted lists is std::merge's (fixdec's
// two-thread contact vector).
#include "core/broadphase/details/fixdec_scheduler.hpp"

#include <gtest/gtest.h>

#include "core/types.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <random>
#include <vector>

namespace fixdec {
namespace {

using broadphase_backends::fixdec_details::Scheduler;

struct State {
    std::vector<std::uint32_t> done;
    std::uint64_t calls = 0;     // chunks run since the last reset
    std::int64_t finished = -1;  // done.size() when finish ran (-1: not since the last reset)
    int finishes = 0;
};

TEST(FixdecScheduler, ForRangesRunsEveryIndexOnce)
{
    for (int threads : {1, 2, 4}) {
        Scheduler<State> scheduler(threads);
        EXPECT_EQ(scheduler.parallel(), threads > 1);
        std::vector<std::atomic<int>> seen(5000);
        for (auto& s : seen) s = 0;
        scheduler.for_ranges(seen.size(), 64, [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) ++seen[k];
        });
        for (std::size_t k = 0; k < seen.size(); ++k) ASSERT_EQ(seen[k], 1) << "threads " << threads << " index " << k;
    }
}

TEST(FixdecScheduler, ForStatesSplitsTheWorkFinishesAndResetsEveryStateEachCall)
{
    for (int threads : {1, 2, 4}) {
        Scheduler<State> scheduler(threads);
        const auto reset = [](State& s) {
            s.done.clear();
            s.calls = 0;
            s.finished = -1;
            s.finishes = 0;
        };
        const auto finish = [](State& s) {
            s.finished = static_cast<std::int64_t>(s.done.size());
            ++s.finishes;
        };
        for (std::size_t n : {std::size_t{20000}, std::size_t{3000}, std::size_t{0}, std::size_t{700}}) {
            scheduler.for_states(
                n, 256, reset,
                [](State& s, std::size_t begin, std::size_t end) {
                    ++s.calls;
                    for (std::size_t k = begin; k < end; ++k) s.done.push_back(static_cast<std::uint32_t>(k));
                },
                finish);
            std::vector<int> seen(n, 0);
            ASSERT_FALSE(scheduler.states().empty());
            if (threads == 1) {
                EXPECT_EQ(scheduler.states().size(), 1u);
            }
            for (const State* s : scheduler.states()) {
                // Finished once, after its last chunk.
                EXPECT_EQ(s->finishes, 1) << "threads " << threads << " n " << n;
                EXPECT_EQ(s->finished, static_cast<std::int64_t>(s->done.size())) << "threads " << threads;
            }
            for (const State* s : scheduler.states())
                for (std::uint32_t k : s->done) {
                    ASSERT_LT(k, n) << "threads " << threads << ": work of an earlier call left in a state";
                    ++seen[k];
                }
            for (std::size_t k = 0; k < n; ++k)
                ASSERT_EQ(seen[k], 1) << "threads " << threads << " n " << n << " index " << k;
        }
    }
}

TEST(FixdecScheduler, MergeIsStdMerge)
{
    std::mt19937 rng(3);
    // Few distinct values: many repeats, within and across the lists.
    std::uniform_int_distribution<std::uint32_t> id(0, 40);
    for (int threads : {1, 2})
        for (std::size_t na : {0u, 1u, 2u, 7u, 1000u})
            for (std::size_t nb : {0u, 1u, 3u, 999u}) {
                Scheduler<State> scheduler(threads);
                std::vector<ParticlePair> a(na), b(nb), out{{1, 2}};
                for (ParticlePair& p : a) p = {id(rng), id(rng)};
                for (ParticlePair& p : b) p = {id(rng), id(rng)};
                std::sort(a.begin(), a.end());
                std::sort(b.begin(), b.end());
                std::vector<ParticlePair> expected(na + nb);
                std::merge(a.begin(), a.end(), b.begin(), b.end(), expected.begin());
                scheduler.merge(a, b, out);
                EXPECT_EQ(out, expected) << threads << " threads, " << na << " + " << nb;
            }
}

// Loops inside execute (the whole tile pass runs in one) still run every index once, and an
// InputError thrown there (a rejected position) reaches the caller.
TEST(FixdecScheduler, ExecuteRunsNestedLoopsAndPassesErrorsOn)
{
    for (int threads : {1, 2}) {
        Scheduler<State> scheduler(threads);
        EXPECT_EQ(scheduler.threads(), static_cast<std::size_t>(threads));
        std::vector<std::atomic<int>> seen(5000);
        scheduler.execute([&] {
            scheduler.for_ranges(seen.size(), 16, [&](std::size_t b, std::size_t e) {
                for (std::size_t k = b; k < e; ++k) ++seen[k];
            });
        });
        for (std::size_t k = 0; k < seen.size(); ++k) ASSERT_EQ(seen[k].load(), 1) << threads << " threads, " << k;
        EXPECT_THROW(scheduler.execute([] { throw InputError("rejected"); }), InputError) << threads << " threads";
    }
}

}  // namespace
}  // namespace fixdec
