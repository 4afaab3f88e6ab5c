// FixDeC's thread scheduling alone (core/broadphase/details/fixdec_scheduler.hpp): every index
// runs once, in one or many workers, and the states of a call hold that call's work only.
#include "core/broadphase/details/fixdec_scheduler.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <vector>

namespace fixdec {
namespace {

using broadphase_backends::fixdec_details::Scheduler;

struct State {
    std::vector<std::uint32_t> done;
    std::uint64_t calls = 0;  // chunks run since the last reset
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

TEST(FixdecScheduler, ForStatesSplitsTheWorkAndResetsEveryStateEachCall)
{
    for (int threads : {1, 2, 4}) {
        Scheduler<State> scheduler(threads);
        const auto reset = [](State& s) {
            s.done.clear();
            s.calls = 0;
        };
        for (std::size_t n : {std::size_t{20000}, std::size_t{3000}, std::size_t{0}, std::size_t{700}}) {
            scheduler.for_states(n, 256, reset, [](State& s, std::size_t begin, std::size_t end) {
                ++s.calls;
                for (std::size_t k = begin; k < end; ++k) s.done.push_back(static_cast<std::uint32_t>(k));
            });
            std::vector<int> seen(n, 0);
            ASSERT_FALSE(scheduler.states().empty());
            if (threads == 1) {
                EXPECT_EQ(scheduler.states().size(), 1u);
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

}  // namespace
}  // namespace fixdec
