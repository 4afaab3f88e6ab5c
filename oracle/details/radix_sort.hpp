// One pass of the oracles' stable LSD radix sorts (index pairs in worker_pool.hpp's sort_run,
// the box search's cell entries in aabb_grid.cpp): `from` into `to` by the kRadixBits-bit digit
// of key(element) at `shift`, in a stack array of counters.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fixdec::oracle {

inline constexpr int kRadixBits = 11;

template <class T, class Key>
void radix_pass(const T* from, T* to, std::size_t n, int shift, Key&& key)
{
    constexpr std::uint64_t mask = (std::uint64_t{1} << kRadixBits) - 1;
    std::size_t count[(1u << kRadixBits) + 1] = {0};
    for (std::size_t k = 0; k < n; ++k) ++count[((key(from[k]) >> shift) & mask) + 1];
    for (std::size_t d = 0; d < (1u << kRadixBits); ++d) count[d + 1] += count[d];
    for (std::size_t k = 0; k < n; ++k) to[count[(key(from[k]) >> shift) & mask]++] = from[k];
}

}  // namespace fixdec::oracle
