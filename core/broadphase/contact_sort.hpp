// Sorting of a backend's contact pairs into the canonical ascending (i, j) order in O(N + M):
// two stable counting passes (by j, then by i) instead of a comparison sort, which would cost
// more than the broad phase itself at 10^5 contacts.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <vector>

namespace fixdec {

class ContactSorter {
public:
    // Sorts `pairs` (each with i < j < particle_count) ascending; the buffers grow once and are
    // reused, so repeated calls at a steady size do not allocate.
    void sort(std::vector<ParticlePair>& pairs, std::uint32_t particle_count);

private:
    std::vector<std::uint32_t> m_count;
    std::vector<ParticlePair> m_scratch;
};

} // namespace fixdec
