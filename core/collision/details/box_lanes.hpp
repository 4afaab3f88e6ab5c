// Boxes in floats, structure of arrays, for the tile cull's box tests (primitive_tiles.hpp): each
// double bound rounded to the nearest float. Rounding is monotone (a <= b gives fl(a) <= fl(b)),
// so two double boxes that overlap have float boxes that overlap: a float test that rejects is
// exact, and the caller decides those that pass in doubles (floats that tie where the doubles do
// not overlap). A NaN bound fails every float comparison, as it fails the double ones. The test of
// one box against a run of boxes takes four boxes a step (overlap_bits).
#pragma once

#include "core/collision/primitive_candidates.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fixdec::primitive_details {

// One box in floats.
struct FloatBox {
    std::array<float, 3> lo{}, hi{};
    // b's bounds rounded to the nearest floats, clamped to the float range first (a monotone map
    // too, and no overflow: a coordinate of 1e300 becomes the largest float, not infinity).
    static FloatBox of(const PrimitiveBox& b)
    {
        static constexpr double kMax = std::numeric_limits<float>::max();
        const auto to_float = [](double d) { return static_cast<float>(std::min(std::max(d, -kMax), kMax)); };
        FloatBox f;
        for (int k = 0; k < 3; ++k) {
            f.lo[k] = to_float(b.lo[k]);
            f.hi[k] = to_float(b.hi[k]);
        }
        return f;
    }
};

// A list of float boxes, with a payload per box (the primitive's id).
class BoxLanes {
public:
    std::size_t size() const { return m_n; }
    bool empty() const { return m_n == 0; }
    void clear() { m_n = 0; }
    // Room for `n` boxes (allocates only when n exceeds every earlier size).
    void reserve(std::size_t n)
    {
        if (m_id.size() >= n) return;
        for (int k = 0; k < 3; ++k) {  // padded: overlap_bits reads whole groups of four
            m_lo[k].resize(n + 4);
            m_hi[k].resize(n + 4);
        }
        m_id.resize(n);
    }
    // Box i (i < the reserved size); size() becomes at least i + 1.
    void set(std::size_t i, const FloatBox& b, std::uint32_t id)
    {
        for (int k = 0; k < 3; ++k) {
            m_lo[k][i] = b.lo[k];
            m_hi[k][i] = b.hi[k];
        }
        m_id[i] = id;
        if (i >= m_n) m_n = i + 1;
    }
    void push(const FloatBox& b, std::uint32_t id) { set(m_n, b, id); }
    void push_from(const BoxLanes& other, std::size_t i)
    {
        for (int k = 0; k < 3; ++k) {
            m_lo[k][m_n] = other.m_lo[k][i];
            m_hi[k][m_n] = other.m_hi[k][i];
        }
        m_id[m_n++] = other.m_id[i];
    }
    std::uint32_t id(std::size_t i) const { return m_id[i]; }
    // Bit k of words[k / 64] = whether box begin + k overlaps b (closed boxes), for begin + k < end;
    // words[0, (end - begin + 63) / 64) are overwritten. Four boxes a step and no branch: SSE2
    // where the target has it (every x86-64), else one at a time; the twins give the same bits
    // (tests/core/collision/primitive_tiles_test.cpp).
    void overlap_bits(const FloatBox& b, std::size_t begin, std::size_t end, std::uint64_t* words) const
    {
#if defined(__SSE2__)
        overlap_bits_sse2(b, begin, end, words);
#else
        overlap_bits_scalar(b, begin, end, words);
#endif
    }
    void overlap_bits_scalar(const FloatBox& b, std::size_t begin, std::size_t end, std::uint64_t* words) const
    {
        const std::size_t count = clear_words(begin, end, words);
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t i = begin + k;
            const bool o = (m_lo[0][i] <= b.hi[0]) & (b.lo[0] <= m_hi[0][i]) & (m_lo[1][i] <= b.hi[1]) &
                           (b.lo[1] <= m_hi[1][i]) & (m_lo[2][i] <= b.hi[2]) & (b.lo[2] <= m_hi[2][i]);
            words[k / 64] |= static_cast<std::uint64_t>(o) << (k % 64);
        }
    }
#if defined(__SSE2__)
    void overlap_bits_sse2(const FloatBox& b, std::size_t begin, std::size_t end, std::uint64_t* words) const
    {
        const std::size_t count = clear_words(begin, end, words);
        const float *lx = m_lo[0].data(), *ly = m_lo[1].data(), *lz = m_lo[2].data();
        const float *hx = m_hi[0].data(), *hy = m_hi[1].data(), *hz = m_hi[2].data();
        const __m128 bhx = _mm_set1_ps(b.hi[0]), bhy = _mm_set1_ps(b.hi[1]), bhz = _mm_set1_ps(b.hi[2]);
        const __m128 blx = _mm_set1_ps(b.lo[0]), bly = _mm_set1_ps(b.lo[1]), blz = _mm_set1_ps(b.lo[2]);
        const auto axis = [](const float* lo, const float* hi, std::size_t i, __m128 bl, __m128 bh) {
            return _mm_and_ps(_mm_cmple_ps(_mm_loadu_ps(lo + i), bh), _mm_cmple_ps(bl, _mm_loadu_ps(hi + i)));
        };
        for (std::size_t k = 0; k < count; k += 4) {  // the storage is padded by four
            const std::size_t i = begin + k;
            const __m128 m =
                _mm_and_ps(_mm_and_ps(axis(lx, hx, i, blx, bhx), axis(ly, hy, i, bly, bhy)), axis(lz, hz, i, blz, bhz));
            std::uint64_t bits = static_cast<std::uint64_t>(_mm_movemask_ps(m));
            if (count - k < 4) bits &= (std::uint64_t{1} << (count - k)) - 1;  // the padding lanes
            words[k / 64] |= bits << (k % 64);
        }
    }
#endif
    FloatBox box(std::size_t i) const
    {
        FloatBox b;
        for (int k = 0; k < 3; ++k) {
            b.lo[k] = m_lo[k][i];
            b.hi[k] = m_hi[k][i];
        }
        return b;
    }

private:
    static std::size_t clear_words(std::size_t begin, std::size_t end, std::uint64_t* words)
    {
        const std::size_t count = end > begin ? end - begin : 0;
        for (std::size_t w = 0; w < (count + 63) / 64; ++w) words[w] = 0;
        return count;
    }
    std::array<std::vector<float>, 3> m_lo, m_hi;
    std::vector<std::uint32_t> m_id;
    std::size_t m_n = 0;
};

}  // namespace fixdec::primitive_details
