// The canonical ascending order of candidate pairs (the primitive broad phase's output) in
// O(M + N1 + N2): a stable counting sort by the second id, then one by the first (least
// significant digit first), instead of a comparison sort, which cost more than the tile cull
// itself (a vertex of a crumpled frame has hundreds of candidates, so per-vertex runs are long).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fixdec::primitive_details {

// Sorts `pairs` ascending; each pair's first id is below `first_count` and its second below
// `second_count`. The buffers grow once and are reused.
template <class Pair, std::uint32_t Pair::*First, std::uint32_t Pair::*Second>
class CandidateSorter {
public:
    void sort(std::vector<Pair>& pairs, std::uint32_t first_count, std::uint32_t second_count)
    {
        const std::size_t m = pairs.size();
        if (m < 256) {
            std::sort(pairs.begin(), pairs.end());
            return;
        }
        if (m_scratch.size() < m) m_scratch.resize(m);
        scatter<Second>(pairs, m_scratch, m, second_count);
        scatter<First>(m_scratch, pairs, m, first_count);
    }

private:
    // A stable counting sort of the first m entries of `from` by `Key` into `to`.
    template <std::uint32_t Pair::*Key>
    void scatter(const std::vector<Pair>& from, std::vector<Pair>& to, std::size_t m, std::uint32_t count)
    {
        m_count.assign(static_cast<std::size_t>(count) + 1, 0u);
        for (std::size_t k = 0; k < m; ++k) ++m_count[from[k].*Key + 1];
        for (std::uint32_t i = 0; i < count; ++i) m_count[i + 1] += m_count[i];
        for (std::size_t k = 0; k < m; ++k) to[m_count[from[k].*Key]++] = from[k];
    }

    std::vector<std::uint32_t> m_count;
    std::vector<Pair> m_scratch;
};

}  // namespace fixdec::primitive_details
