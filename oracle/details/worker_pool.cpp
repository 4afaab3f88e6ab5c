#include "oracle/details/worker_pool.hpp"

#include "core/types.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <string>

namespace fixdec::oracle {

struct WorkerPool::Arena {
    explicit Arena(int threads) : arena(threads) {}
    tbb::task_arena arena;
};

WorkerPool::WorkerPool(int threads) : m_threads(threads)
{
    if (threads < 1) throw InputError("oracle threads must be >= 1, got " + std::to_string(threads));
    if (threads > 1) m_arena = std::make_unique<Arena>(threads);
}

WorkerPool::~WorkerPool() = default;

WorkerPool& serial_pool()
{
    static WorkerPool pool(1);
    return pool;
}

void WorkerPool::run(std::size_t tasks, void (*call)(void*, std::size_t), void* body)
{
    m_arena->arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tasks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t t = r.begin(); t != r.end(); ++t) call(body, t);
        });
    });
}

void WorkerPool::enter(void (*call)(void*), void* f)
{
    m_arena->arena.execute([&] { call(f); });
}

}  // namespace fixdec::oracle
