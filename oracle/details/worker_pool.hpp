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

// Sorts `v` ascending: one part per thread sorted in parallel (sort_run), then merged pairwise,
// each merge cut into one piece per thread (parallel_merge). The result is std::sort's for any
// thread count when equal elements are indistinguishable (the oracles sort plain index pairs).
// `tmp` is scratch, kept by the caller.
template <class T>
void parallel_sort(WorkerPool& pool, std::vector<T>& v, std::vector<T>& tmp)
{
    const auto parts = static_cast<std::size_t>(pool.threads());
    const auto bound = [&](std::size_t p, std::size_t of) { return p * v.size() / of; };
    // Already ascending (as an engine's canonical pair list usually is): nothing to do.
    if (std::is_sorted(v.begin(), v.end())) return;
    tmp.resize(v.size());  // exactly: the merge rounds swap the two
    if (parts == 1 || v.size() < 4096) {
        sort_run(v.data(), v.size(), tmp.data());
        return;
    }
    pool.for_tasks(parts, [&](std::size_t p) {
        sort_run(v.data() + bound(p, parts), bound(p + 1, parts) - bound(p, parts), tmp.data() + bound(p, parts));
    });
    // Sorted runs of `width` parts; each round merges neighbouring runs (a run without a
    // partner is copied).
    for (std::size_t width = 1; width < parts; width *= 2) {
        const std::size_t runs = (parts + 2 * width - 1) / (2 * width);
        for (std::size_t r = 0; r < runs; ++r) {
            const std::size_t a = bound(2 * r * width, parts), m = bound(std::min(parts, (2 * r + 1) * width), parts),
                              e = bound(std::min(parts, (2 * r + 2) * width), parts);
            parallel_merge(pool, parts, v.begin() + static_cast<std::ptrdiff_t>(a), m - a,
                           v.begin() + static_cast<std::ptrdiff_t>(m), e - m,
                           tmp.begin() + static_cast<std::ptrdiff_t>(a));
        }
        v.swap(tmp);
    }
}

// radix_pass (details/radix_sort.hpp) on the pool's threads: each of one chunk per thread counts
// its digits, the offsets are laid out digit by digit and chunk by chunk within a digit (so the
// pass stays stable: the same result as radix_pass), and each chunk scatters its own elements.
// `counts` is scratch kept by the caller. Below 65,536 elements it is radix_pass on the caller:
// a threaded pass costs more than it saves there (two parallel regions, 1-18 us each on the
// 2-core VM depending on how long the workers waited, and the other core's share of the
// elements to move, against ~25 us for a whole pass of 16,384 points; the contacts oracle at
// 128 x 128 on two threads took 0.91x (accordion) and 0.97x (crumpled) of the time with the
// threshold at 8,192).
inline constexpr std::size_t kParallelRadixMin = 65536;

template <class T, class Key>
void parallel_radix_pass(WorkerPool& pool, const T* from, T* to, std::size_t n, int shift, Key&& key,
                         std::vector<std::size_t>& counts)
{
    constexpr std::size_t digits = std::size_t{1} << kRadixBits;
    constexpr std::uint64_t mask = digits - 1;
    const std::size_t chunks =
        pool.threads() == 1 || n < kParallelRadixMin ? 1 : static_cast<std::size_t>(pool.threads());
    if (chunks == 1) {
        radix_pass(from, to, n, shift, key);
        return;
    }
    counts.assign(chunks * digits, 0);
    const auto bound = [&](std::size_t c) { return c * n / chunks; };
    pool.for_tasks(chunks, [&](std::size_t c) {
        std::size_t* count = counts.data() + c * digits;
        for (std::size_t k = bound(c); k < bound(c + 1); ++k) ++count[(key(from[k]) >> shift) & mask];
    });
    std::size_t sum = 0;
    for (std::size_t d = 0; d < digits; ++d)
        for (std::size_t c = 0; c < chunks; ++c) {
            const std::size_t v = counts[c * digits + d];
            counts[c * digits + d] = sum;
            sum += v;
        }
    pool.for_tasks(chunks, [&](std::size_t c) {
        std::size_t* offset = counts.data() + c * digits;
        for (std::size_t k = bound(c); k < bound(c + 1); ++k) to[offset[(key(from[k]) >> shift) & mask]++] = from[k];
    });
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
