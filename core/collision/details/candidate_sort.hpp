// The canonical ascending order of candidate pairs (the primitive broad phase's output), in
// O(N + M) for cloth-like inputs: a counting pass by the first id, then an insertion sort by the
// second of each (short) run; a long run falls back to std::sort. The same method as the particle
// contacts' ContactSorter (core/broadphase/contact_sort.hpp), for the two candidate types.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fixdec::primitive_details {

// Sorts `pairs` ascending; each pair's first id (`First`) is below `count`. The buffers grow
// once and are reused.
template <class Pair, std::uint32_t Pair::*First, std::uint32_t Pair::*Second>
class CandidateSorter {
public:
    void sort(std::vector<Pair>& pairs, std::uint32_t count)
    {
        const std::size_t m = pairs.size();
        if (m < 256 || m * 16 < count) {
            std::sort(pairs.begin(), pairs.end());
            return;
        }
        if (m_count.size() < static_cast<std::size_t>(count) + 1) m_count.resize(static_cast<std::size_t>(count) + 1);
        if (m_scratch.size() < m) m_scratch.resize(m);
        std::fill(m_count.begin(), m_count.begin() + count + 1, 0u);
        for (const Pair& p : pairs) ++m_count[p.*First + 1];
        for (std::uint32_t i = 0; i < count; ++i) m_count[i + 1] += m_count[i];
        for (const Pair& p : pairs) m_scratch[m_count[p.*First]++] = p;
        std::size_t begin = 0;
        for (std::uint32_t i = 0; i < count && begin < m; ++i) {
            const std::size_t end = m_count[i];
            if (end - begin <= 16) {
                for (std::size_t k = begin; k < end; ++k) {
                    const Pair p = m_scratch[k];
                    std::size_t at = k;
                    while (at > begin && pairs[at - 1].*Second > p.*Second) {
                        pairs[at] = pairs[at - 1];
                        --at;
                    }
                    pairs[at] = p;
                }
            } else {
                std::copy(m_scratch.begin() + static_cast<std::ptrdiff_t>(begin),
                          m_scratch.begin() + static_cast<std::ptrdiff_t>(end),
                          pairs.begin() + static_cast<std::ptrdiff_t>(begin));
                std::sort(pairs.begin() + static_cast<std::ptrdiff_t>(begin),
                          pairs.begin() + static_cast<std::ptrdiff_t>(end));
            }
            begin = end;
        }
    }

private:
    std::vector<std::uint32_t> m_count;
    std::vector<Pair> m_scratch;
};

}  // namespace fixdec::primitive_details
