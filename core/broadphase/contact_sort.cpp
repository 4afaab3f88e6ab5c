#include "core/broadphase/contact_sort.hpp"

#include <algorithm>

namespace fixdec {

namespace {

// Stable counting sort of from[0, m) into to[0, m) by key(pair) in [0, n).
template <class Key>
void counting_pass(const ParticlePair* from, ParticlePair* to, std::size_t m,
                   std::vector<std::uint32_t>& count, std::uint32_t n, Key key)
{
    std::fill(count.begin(), count.begin() + n + 1, 0u);
    for (std::size_t k = 0; k < m; ++k) ++count[key(from[k]) + 1];
    for (std::uint32_t i = 0; i < n; ++i) count[i + 1] += count[i];
    for (std::size_t k = 0; k < m; ++k) to[count[key(from[k])]++] = from[k];
}

} // namespace

void ContactSorter::sort(std::vector<ParticlePair>& pairs, std::uint32_t particle_count)
{
    const std::size_t m = pairs.size();
    // Below this size a comparison sort is cheaper than two passes over N counters.
    if (m < 256 || m * 16 < particle_count) {
        std::sort(pairs.begin(), pairs.end());
        return;
    }
    if (m_count.size() < static_cast<std::size_t>(particle_count) + 1) m_count.resize(particle_count + 1);
    if (m_scratch.size() < m) m_scratch.resize(m);
    counting_pass(pairs.data(), m_scratch.data(), m, m_count, particle_count,
                  [](const ParticlePair& p) { return p.j; });
    counting_pass(m_scratch.data(), pairs.data(), m, m_count, particle_count,
                  [](const ParticlePair& p) { return p.i; });
}

} // namespace fixdec
