// The threads an exact oracle spreads one frame's work over (OracleOptions::threads): one TBB
// arena of that many threads, kept for the oracle's lifetime, or none for one thread (every loop
// then runs inline on the caller). Work is split into tasks whose boundaries depend only on the
// input and the thread count, each task writing its own slots, so what the oracle reports is
// the same for every thread count. TBB runs each task with the floating-point settings of the
// thread that called (its task_group_context captures the rounding mode and the exception masks;
// tests/oracle/oracle_threads_test.cpp checks it), and CGAL's filters set the rounding mode they
// need themselves (Protect_FPU_rounding), in whichever thread they run.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace fixdec::oracle {

class WorkerPool {
public:
    // Throws InputError when threads < 1.
    explicit WorkerPool(int threads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int threads() const { return m_threads; }

    // body(task) for every task in [0, tasks), each exactly once, on the pool's threads.
    template <class Body>
    void for_tasks(std::size_t tasks, Body&& body)
    {
        if (m_threads == 1 || tasks <= 1) {
            for (std::size_t t = 0; t < tasks; ++t) body(t);
            return;
        }
        using B = std::remove_reference_t<Body>;
        run(
            tasks, [](void* b, std::size_t t) { (*static_cast<B*>(b))(t); }, static_cast<void*>(&body));
    }

    // body(begin, end) over the chunks [c * grain, min(n, (c + 1) * grain)) of [0, n).
    template <class Body>
    void for_chunks(std::size_t n, std::size_t grain, Body&& body)
    {
        grain = std::max<std::size_t>(grain, 1);
        for_tasks((n + grain - 1) / grain, [&](std::size_t c) { body(c * grain, std::min(n, (c + 1) * grain)); });
    }

private:
    void run(std::size_t tasks, void (*call)(void*, std::size_t), void* body);

    struct Arena;
    int m_threads;
    std::unique_ptr<Arena> m_arena;
};

// The one-thread pool of the callers that run inline (stateless: shared by every thread).
WorkerPool& serial_pool();

// Sorts `v` ascending: one part per thread sorted in parallel, then merged pairwise. The result
// is std::sort's for any thread count when equal elements are indistinguishable (the oracles
// sort plain index pairs). `tmp` is scratch, kept by the caller.
template <class T>
void parallel_sort(WorkerPool& pool, std::vector<T>& v, std::vector<T>& tmp)
{
    const auto parts = static_cast<std::size_t>(pool.threads());
    if (parts == 1 || v.size() < 4096) {
        std::sort(v.begin(), v.end());
        return;
    }
    const auto bound = [&](std::size_t p, std::size_t of) {
        return v.begin() + static_cast<std::ptrdiff_t>(p * v.size() / of);
    };
    pool.for_tasks(parts, [&](std::size_t p) { std::sort(bound(p, parts), bound(p + 1, parts)); });
    tmp.resize(v.size());
    // Sorted runs of `width` parts; each round merges neighbouring runs.
    for (std::size_t width = 1; width < parts; width *= 2) {
        const std::size_t runs = (parts + 2 * width - 1) / (2 * width);
        pool.for_tasks(runs, [&](std::size_t r) {
            const std::size_t a = 2 * r * width, m = std::min(parts, a + width), e = std::min(parts, a + 2 * width);
            std::merge(bound(a, parts), bound(m, parts), bound(m, parts), bound(e, parts),
                       tmp.begin() + (bound(a, parts) - v.begin()));
        });
        v.swap(tmp);
    }
}

}  // namespace fixdec::oracle
