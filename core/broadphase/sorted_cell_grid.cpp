#include "core/broadphase/sorted_cell_grid.hpp"

#include <algorithm>

namespace fixdec {

void SortedCellGrid::sort_keys()
{
    const std::size_t count = m_key.size();
    std::uint64_t max_key = 0;
    for (std::uint64_t k : m_key) max_key = std::max(max_key, k);
    m_key_tmp.resize(count);
    m_id_tmp.resize(count);
    // Every buffer is reserved at its largest size for this point count (the counting sort's
    // buckets at the bound of the dense-key test below), so a configuration that spreads out
    // or gathers later does not allocate inside a frame.
    m_bucket.reserve(2 * count + 4098);
    m_cell_key.reserve(count);
    m_cell_begin.reserve(count + 1);

    if (max_key < 2 * static_cast<std::uint64_t>(count) + 4096) {
        // Dense keys: one counting sort.
        const std::size_t buckets = static_cast<std::size_t>(max_key) + 2;
        m_bucket.assign(buckets, 0u);
        for (std::uint64_t k : m_key) ++m_bucket[k + 1];
        for (std::size_t b = 1; b < buckets; ++b) m_bucket[b] += m_bucket[b - 1];
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t dst = m_bucket[m_key[i]]++;
            m_key_tmp[dst] = m_key[i];
            m_id_tmp[dst] = m_id[i];
        }
        m_key.swap(m_key_tmp);
        m_id.swap(m_id_tmp);
    } else {
        // LSD radix sort, 11-bit digits, only as many passes as the largest key needs.
        constexpr int kBits = 11;
        constexpr std::size_t kBuckets = std::size_t{1} << kBits;
        int bits = 0;
        while (bits < 64 && (max_key >> bits) != 0) ++bits;
        m_bucket.resize(kBuckets);
        for (int shift = 0; shift < bits; shift += kBits) {
            std::fill(m_bucket.begin(), m_bucket.end(), 0u);
            for (std::uint64_t k : m_key) ++m_bucket[(k >> shift) & (kBuckets - 1)];
            std::uint32_t sum = 0;
            for (std::uint32_t& b : m_bucket) {
                const std::uint32_t c = b;
                b = sum;
                sum += c;
            }
            for (std::size_t i = 0; i < count; ++i) {
                const std::uint32_t dst = m_bucket[(m_key[i] >> shift) & (kBuckets - 1)]++;
                m_key_tmp[dst] = m_key[i];
                m_id_tmp[dst] = m_id[i];
            }
            m_key.swap(m_key_tmp);
            m_id.swap(m_id_tmp);
        }
    }

    m_order.assign(m_id.begin(), m_id.end());
    m_cell_key.clear();
    m_cell_begin.clear();
    for (std::size_t i = 0; i < count; ++i)
        if (i == 0 || m_key[i] != m_key[i - 1]) {
            m_cell_key.push_back(m_key[i]);
            m_cell_begin.push_back(static_cast<std::uint32_t>(i));
        }
    m_cell_begin.push_back(static_cast<std::uint32_t>(count));
}

}  // namespace fixdec
