// FixDeC's thread scheduling: one TBB arena of `threads` workers (none for one thread: every
// loop then runs inline on the caller, with one state), and per-worker states that persist
// across calls so their buffers are reused (nothing is allocated after warm-up).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

namespace fixdec::broadphase_backends::fixdec_details {

template <class State>
class Scheduler {
public:
    explicit Scheduler(int threads) : m_threads(static_cast<std::size_t>(std::max(1, threads)))
    {
        if (threads > 1) {
            m_arena = std::make_unique<tbb::task_arena>(threads);
            m_task_states.resize(m_threads);
        }
        m_view.reserve(m_threads);
    }

    bool parallel() const { return m_arena != nullptr; }
    std::size_t threads() const { return m_threads; }

    // f() inside the arena (inline for one thread): the loops it runs then join the arena
    // without each entering it anew, so the workers that are in it can stay.
    template <class F>
    void execute(F&& f)
    {
        if (!m_arena) {
            f();
            return;
        }
        m_arena->execute(f);
    }

    // body(begin, end) over chunks of [0, n) of about `grain` indices, in parallel when there
    // are workers; every index in exactly one chunk.
    template <class Body>
    void for_ranges(std::size_t n, std::size_t grain, Body&& body)
    {
        if (!m_arena) {
            body(std::size_t{0}, n);
            return;
        }
        m_arena->execute([&] {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                              [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
        });
    }

    // body(state, begin, end) over chunks [begin, end) of [0, n) of `grain` indices, then
    // finish(state) once per state after its last chunk; every state kept from earlier calls is
    // reset(state) first. With workers: one task per thread, each with its own state, taking the
    // next chunk until none is left (so the split follows the chunks' cost), then finishing its
    // state in the same task (no second parallel loop, which a worker woken late would miss).
    // states() lists the states of this call afterwards (some may have had no chunk: they are
    // reset and finished, so they add nothing).
    template <class Reset, class Body, class Finish>
    void for_states(std::size_t n, std::size_t grain, Reset&& reset, Body&& body, Finish&& finish)
    {
        m_view.clear();
        if (!m_arena) {
            reset(m_serial);
            body(m_serial, std::size_t{0}, n);
            finish(m_serial);
            m_view.push_back(&m_serial);
            return;
        }
        grain = std::max<std::size_t>(grain, 1);
        for (State& s : m_task_states) reset(s);
        std::atomic<std::size_t> next{0};
        m_arena->execute([&] {
            tbb::parallel_for(
                tbb::blocked_range<std::size_t>(0, m_task_states.size(), 1),
                [&](const tbb::blocked_range<std::size_t>& r) {
                    for (std::size_t t = r.begin(); t < r.end(); ++t) {
                        State& s = m_task_states[t];
                        for (;;) {
                            const std::size_t begin = next.fetch_add(grain, std::memory_order_relaxed);
                            if (begin >= n) break;
                            body(s, begin, std::min(n, begin + grain));
                        }
                        finish(s);
                    }
                },
                tbb::simple_partitioner());
        });
        for (State& s : m_task_states) m_view.push_back(&s);
    }

    // out = the elements of the ascending lists a and b, ascending (std::merge's result), merged
    // in two halves at once: the first len(a)/2 elements of the longer list with the elements of
    // the other below the next one (its lower bound there), and the rest with the rest.
    template <class T>
    void merge(const std::vector<T>& a_in, const std::vector<T>& b_in, std::vector<T>& out)
    {
        const bool a_longer = a_in.size() >= b_in.size();
        const std::vector<T>& a = a_longer ? a_in : b_in;
        const std::vector<T>& b = a_longer ? b_in : a_in;
        out.resize(a.size() + b.size());
        if (a.empty()) return;
        const auto a_mid = a.begin() + static_cast<std::ptrdiff_t>(a.size() / 2);
        const auto b_mid = std::lower_bound(b.begin(), b.end(), *a_mid);
        const auto out_mid = out.begin() + ((a_mid - a.begin()) + (b_mid - b.begin()));
        for_ranges(2, 1, [&](std::size_t h0, std::size_t h1) {
            for (std::size_t h = h0; h < h1; ++h) {
                if (h == 0)
                    std::merge(a.begin(), a_mid, b.begin(), b_mid, out.begin());
                else
                    std::merge(a_mid, a.end(), b_mid, b.end(), out_mid);
            }
        });
    }

    // (Mutable: the caller may finish their work, e.g. sort their results, between calls.)
    const std::vector<State*>& states() const { return m_view; }
    // The state of the single-threaded path (where buffers are reserved ahead of the first call).
    State& serial() { return m_serial; }

private:
    std::size_t m_threads;
    std::unique_ptr<tbb::task_arena> m_arena;
    State m_serial;
    std::vector<State> m_task_states;  // one per task of for_states (with workers)
    std::vector<State*> m_view;        // the states that worked in this call
};

}  // namespace fixdec::broadphase_backends::fixdec_details
