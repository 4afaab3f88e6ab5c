#include "core/broadphase/sorted_cell_grid.hpp"

#include <algorithm>
#include <limits>

namespace fixdec {

template <class Key>
void SortedCellGrid::sort_keys(std::vector<Key>& key, std::vector<Key>& key_tmp, Key max_key)
{
    const std::size_t count = key.size();
    key_tmp.resize(count);
    m_id_tmp.resize(count);
    // Every buffer is reserved at its largest size for this point count (the counting sort's
    // buckets at the bound of the dense-key test below), so a configuration that spreads out
    // or gathers later does not allocate inside a frame.
    const std::uint64_t dense_bound = 4 * static_cast<std::uint64_t>(count) + 4096;
    m_bucket.reserve(dense_bound + 2);
    m_cell_key.reserve(count + 1);
    m_cell_begin.reserve(count + 2);
    m_order.reserve(count);  // swapped with m_id in finish()

    if (max_key < dense_bound) {
        // Dense keys: one counting sort.
        const std::size_t buckets = static_cast<std::size_t>(max_key) + 2;
        m_bucket.assign(buckets, 0u);
        for (Key k : key) ++m_bucket[k + 1];
        for (std::size_t b = 1; b < buckets; ++b) m_bucket[b] += m_bucket[b - 1];
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t dst = m_bucket[key[i]]++;
            key_tmp[dst] = key[i];
            m_id_tmp[dst] = m_id[i];
        }
        key.swap(key_tmp);
        m_id.swap(m_id_tmp);
        return;
    }
    // LSD radix sort: as many passes as the largest key needs with digits of at most 11 bits,
    // all of one width (the smallest histogram for that many passes).
    int bits = 0;
    while (bits < 64 && (static_cast<std::uint64_t>(max_key) >> bits) != 0) ++bits;
    const int passes = (bits + 10) / 11;
    const int width = (bits + passes - 1) / passes;
    const std::size_t buckets = std::size_t{1} << width;
    const Key mask = static_cast<Key>(buckets - 1);
    m_bucket.resize(buckets);
    for (int shift = 0; shift < passes * width; shift += width) {
        std::fill(m_bucket.begin(), m_bucket.end(), 0u);
        for (Key k : key) ++m_bucket[(k >> shift) & mask];
        std::uint32_t sum = 0;
        for (std::uint32_t& b : m_bucket) {
            const std::uint32_t c = b;
            b = sum;
            sum += c;
        }
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t dst = m_bucket[(key[i] >> shift) & mask]++;
            key_tmp[dst] = key[i];
            m_id_tmp[dst] = m_id[i];
        }
        key.swap(key_tmp);
        m_id.swap(m_id_tmp);
    }
}

template <class Key>
void SortedCellGrid::finish(const std::vector<Key>& key)
{
    const std::size_t count = key.size();
    m_order.swap(m_id);  // m_id is refilled by the next build
    // Branch-free (a new cell starts at an unpredictable share of the points): every point's key
    // and slot are written, and kept when the key differs from the previous one.
    m_cell_key.resize(count + 1);
    m_cell_begin.resize(count + 2);
    std::size_t cells = 0;
    Key previous = count > 0 ? static_cast<Key>(key[0] + 1) : Key{0};  // differs from key[0]
    for (std::size_t i = 0; i < count; ++i) {
        const Key k = key[i];
        m_cell_key[cells] = k;
        m_cell_begin[cells] = static_cast<std::uint32_t>(i);
        cells += static_cast<std::size_t>(k != previous);
        previous = k;
    }
    m_cell_key.resize(cells);
    m_cell_begin.resize(cells);
    m_cell_key.push_back(std::numeric_limits<std::uint64_t>::max());
    m_cell_begin.push_back(static_cast<std::uint32_t>(count));
    m_cell_begin.push_back(static_cast<std::uint32_t>(count));
}

template void SortedCellGrid::sort_keys(std::vector<std::uint32_t>&, std::vector<std::uint32_t>&, std::uint32_t);
template void SortedCellGrid::sort_keys(std::vector<std::uint64_t>&, std::vector<std::uint64_t>&, std::uint64_t);
template void SortedCellGrid::finish(const std::vector<std::uint32_t>&);
template void SortedCellGrid::finish(const std::vector<std::uint64_t>&);

}  // namespace fixdec
