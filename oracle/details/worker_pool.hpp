// The threads an exact oracle spreads one frame's work over (OracleOptions::threads): one TBB
// arena of that many threads, kept for the oracle's lifetime, or none for one thread (every loop
// then runs inline on the caller). Work is split into tasks whose boundaries depend only on the
// input and the thread count, each task writing its own slots, so what the oracle reports is
// the same for every thread count. TBB runs each task with the floating-point settings of the
// thread that called (its task_group_context captures the rounding mode and the exception masks;
// tests/oracle/oracle_threads_test.cpp checks it), and CGAL's filters set the rounding mode they
// need themselves (Protect_FPU_rounding), in whichever thread they run.
#pragma once

#include "oracle/details/radix_sort.hpp"

#include <algorithm>
#include <bit>
#include <concepts>
#include <cstddef>
#include <cstdint>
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

    // f() on the calling thread inside the pool's arena (inline for one thread): the loops it
    // runs join the arena without each entering it anew, so the workers in it can stay between
    // them.
    template <class F>
    void execute(F&& f)
    {
        if (m_threads == 1) {
            f();
            return;
        }
        using G = std::remove_reference_t<F>;
        enter([](void* g) { (*static_cast<G*>(g))(); }, static_cast<void*>(&f));
    }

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
    void enter(void (*call)(void*), void* f);

    struct Arena;
    int m_threads;
    std::unique_ptr<Arena> m_arena;
};

// The one-thread pool of the callers that run inline (stateless: shared by every thread).
WorkerPool& serial_pool();

// The first d elements of std::merge(a, b) are a[0, i) and b[0, d - i): this i (std::merge takes
// from a on ties, so a[i] belongs before b[j - 1] when !(b[j - 1] < a[i])).
template <class It>
std::size_t merge_split(It a, std::size_t na, It b, std::size_t nb, std::size_t d)
{
    std::size_t lo = d > nb ? d - nb : 0, hi = std::min(d, na);
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (b[static_cast<std::ptrdiff_t>(d - mid - 1)] < a[static_cast<std::ptrdiff_t>(mid)])
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

// std::merge(a, a + na, b, b + nb, out) cut into `pieces` tasks of equal output length (each
// piece's start found by merge_split), run on the pool: the same elements in the same order.
template <class It, class Out>
void parallel_merge(WorkerPool& pool, std::size_t pieces, It a, std::size_t na, It b, std::size_t nb, Out out)
{
    const std::size_t n = na + nb;
    pieces = std::max<std::size_t>(1, std::min(pieces, n));
    pool.for_tasks(pieces, [&](std::size_t p) {
        const std::size_t d0 = p * n / pieces, d1 = (p + 1) * n / pieces;
        const std::size_t i0 = merge_split(a, na, b, nb, d0), i1 = merge_split(a, na, b, nb, d1);
        const auto at = [](It it, std::size_t k) { return it + static_cast<std::ptrdiff_t>(k); };
        std::merge(at(a, i0), at(a, i1), at(b, d0 - i0), at(b, d1 - i1), out + static_cast<std::ptrdiff_t>(d0));
    });
}

// Index pairs (ParticlePair, std::pair<uint32, uint32>) as one 64-bit key whose order is theirs:
// the first index in the high half.
template <class T>
std::uint64_t pair_key(const T& p)
{
    if constexpr (requires { p.first; })
        return std::uint64_t{p.first} << 32 | p.second;
    else
        return std::uint64_t{p.i} << 32 | p.j;
}
template <class T>
concept IndexPairLike = requires(const T& p)
{
    {
        pair_key(p)
        } -> std::same_as<std::uint64_t>;
};

// Sorts [first, first + n) ascending: index pairs by a stable LSD radix sort of pair_key over the
// bits in use (11 bits a pass; two passes per index below 2^22, e.g. 4.2 M particles), with
// scratch[0, n) as the other buffer; anything else by std::sort. Equal index pairs are
// indistinguishable, so the result is std::sort's either way.
template <class T>
void sort_run(T* first, std::size_t n, T* scratch)
{
    if constexpr (IndexPairLike<T>) {
        if (n < 64) {
            std::sort(first, first + n);
            return;
        }
        std::uint64_t any = 0;
        for (std::size_t k = 0; k < n; ++k) any |= pair_key(first[k]);
        T* from = first;
        T* to = scratch;
        const auto pass = [&](int shift) {
            radix_pass(from, to, n, shift, [](const T& p) { return pair_key(p); });
            std::swap(from, to);
        };
        for (int shift = 0; shift < std::bit_width(any & 0xffffffffu); shift += kRadixBits) pass(shift);
        for (int shift = 0; shift < std::bit_width(any >> 32); shift += kRadixBits) pass(32 + shift);
        if (from != first) std::copy(from, from + n, first);
    } else {
        (void)scratch;
        std::sort(first, first + n);
    }
}

// The merge rounds of parallel_sort: v holds `parts` sorted parts (part p is [p n / parts,
// (p + 1) n / parts)); neighbouring runs are merged pairwise, each merge cut into one piece per
// part (parallel_merge), a run without a partner copied, until v is one sorted run.
template <class T>
void merge_sorted_parts(WorkerPool& pool, std::size_t parts, std::vector<T>& v, std::vector<T>& tmp)
{
    const auto bound = [&](std::size_t p) { return p * v.size() / parts; };
    tmp.resize(v.size());  // exactly: the merge rounds swap the two
    for (std::size_t width = 1; width < parts; width *= 2) {
        const std::size_t runs = (parts + 2 * width - 1) / (2 * width);
        for (std::size_t r = 0; r < runs; ++r) {
            const std::size_t a = bound(2 * r * width), m = bound(std::min(parts, (2 * r + 1) * width)),
                              e = bound(std::min(parts, (2 * r + 2) * width));
            parallel_merge(pool, parts, v.begin() + static_cast<std::ptrdiff_t>(a), m - a,
                           v.begin() + static_cast<std::ptrdiff_t>(m), e - m,
                           tmp.begin() + static_cast<std::ptrdiff_t>(a));
        }
        v.swap(tmp);
    }
}

// The parts parallel_sort and parallel_sort_concat cut `n` elements into: one per thread, or
// one below 4,096 elements.
inline std::size_t sort_parts(const WorkerPool& pool, std::size_t n)
{
    return pool.threads() == 1 || n < 4096 ? 1 : static_cast<std::size_t>(pool.threads());
}

// Sorts `v` ascending: one part per thread sorted in parallel (sort_run), then merged pairwise
// (merge_sorted_parts). The result is std::sort's for any thread count when equal elements are
// indistinguishable (the oracles sort plain index pairs). `tmp` is scratch, kept by the caller.
template <class T>
void parallel_sort(WorkerPool& pool, std::vector<T>& v, std::vector<T>& tmp)
{
    // Already ascending (as an engine's canonical pair list usually is): nothing to do.
    if (std::is_sorted(v.begin(), v.end())) return;
    const std::size_t parts = sort_parts(pool, v.size());
    tmp.resize(v.size());
    const auto bound = [&](std::size_t p) { return p * v.size() / parts; };
    pool.for_tasks(
        parts, [&](std::size_t p) { sort_run(v.data() + bound(p), bound(p + 1) - bound(p), tmp.data() + bound(p)); });
    merge_sorted_parts(pool, parts, v, tmp);
}

// v = the concatenation of lists[0, count), sorted ascending, as parallel_sort would leave it:
// each part copies its share of the concatenation and sorts it in the same task.
template <class T>
void parallel_sort_concat(WorkerPool& pool, const std::vector<std::vector<T>>& lists, std::size_t count,
                          std::vector<T>& v, std::vector<T>& tmp)
{
    std::size_t n = 0;
    for (std::size_t l = 0; l < count; ++l) n += lists[l].size();
    v.resize(n);
    tmp.resize(n);
    const std::size_t parts = sort_parts(pool, n);
    const auto bound = [&](std::size_t p) { return p * n / parts; };
    pool.for_tasks(parts, [&](std::size_t p) {
        const std::size_t b0 = bound(p), b1 = bound(p + 1);
        std::size_t at = 0;  // the first element of list l in the concatenation
        for (std::size_t l = 0; l < count && at < b1; at += lists[l].size(), ++l) {
            const std::size_t lo = std::max(at, b0), hi = std::min(at + lists[l].size(), b1);
            if (lo < hi)
                std::copy(lists[l].begin() + static_cast<std::ptrdiff_t>(lo - at),
                          lists[l].begin() + static_cast<std::ptrdiff_t>(hi - at),
                          v.begin() + static_cast<std::ptrdiff_t>(lo));
        }
        sort_run(v.data() + b0, b1 - b0, tmp.data() + b0);
    });
    merge_sorted_parts(pool, parts, v, tmp);
}

// out = make(k) for every k in [0, marked.size()) with marked[k], in k order (appended), counted
// and written in parallel chunks of `grain`; `offsets` is scratch kept by the caller.
template <class T, class Make>
void collect_marked(WorkerPool& pool, const std::vector<char>& marked, std::size_t grain,
                    std::vector<std::size_t>& offsets, std::vector<T>& out, Make&& make)
{
    const std::size_t n = marked.size();
    grain = std::max<std::size_t>(grain, 1);
    const std::size_t chunks = (n + grain - 1) / grain;
    offsets.assign(chunks + 1, 0);
    pool.for_chunks(n, grain, [&](std::size_t begin, std::size_t end) {
        std::size_t c = 0;
        for (std::size_t k = begin; k < end; ++k) c += marked[k] ? 1 : 0;
        offsets[begin / grain + 1] = c;
    });
    offsets[0] = out.size();
    for (std::size_t c = 0; c < chunks; ++c) offsets[c + 1] += offsets[c];
    out.resize(offsets[chunks]);
    pool.for_chunks(n, grain, [&](std::size_t begin, std::size_t end) {
        std::size_t w = offsets[begin / grain];
        for (std::size_t k = begin; k < end; ++k)
            if (marked[k]) out[w++] = make(k);
    });
}

}  // namespace fixdec::oracle
