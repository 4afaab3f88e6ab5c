#include "core/broadphase/contact_sort.hpp"

#include <algorithm>

namespace fixdec {

void ContactSorter::sort(std::vector<ParticlePair>& pairs, std::uint32_t particle_count)
{
    const std::size_t m = pairs.size();
    // Below this size a comparison sort is cheaper than a pass over N counters.
    if (m < 256 || m * 16 < particle_count) {
        std::sort(pairs.begin(), pairs.end());
        return;
    }
    if (m_count.size() < static_cast<std::size_t>(particle_count) + 1) m_count.resize(particle_count + 1);
    if (m_scratch.size() < m) m_scratch.resize(m);
    // Counting sort by i into the scratch buffer, then each run of equal i (a handful of pairs
    // in a cloth) sorted by j while it is copied back.
    std::fill(m_count.begin(), m_count.begin() + particle_count + 1, 0u);
    for (const ParticlePair& p : pairs) ++m_count[p.i + 1];
    for (std::uint32_t i = 0; i < particle_count; ++i) m_count[i + 1] += m_count[i];
    for (const ParticlePair& p : pairs) m_scratch[m_count[p.i]++] = p;
    // m_count[i] is now the end of run i (and the start of run i + 1).
    std::size_t begin = 0;
    for (std::uint32_t i = 0; i < particle_count && begin < m; ++i) {
        const std::size_t end = m_count[i];
        if (end - begin <= 16) {
            // Insertion sort by j, straight into the output.
            for (std::size_t k = begin; k < end; ++k) {
                const ParticlePair p = m_scratch[k];
                std::size_t at = k;
                while (at > begin && pairs[at - 1].j > p.j) {
                    pairs[at] = pairs[at - 1];
                    --at;
                }
                pairs[at] = p;
            }
        } else {
            std::copy(m_scratch.begin() + begin, m_scratch.begin() + end, pairs.begin() + begin);
            std::sort(pairs.begin() + begin, pairs.begin() + end);
        }
        begin = end;
    }
}

}  // namespace fixdec
