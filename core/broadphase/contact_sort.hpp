// Sorting of a backend's contact pairs into the canonical ascending (i, j) order in O(N + M) for
// cloth-like inputs: a counting pass by i, then an insertion sort by j of each (short) run, instead
// of a comparison sort of everything, which would cost more than the broad phase itself at 10^5
// contacts. Long runs (many contacts of one particle) fall back to std::sort, so the worst case
// stays O(M log M).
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

}  // namespace fixdec
