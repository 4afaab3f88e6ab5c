// Boxes in floats, structure of arrays, for the tile cull's box tests (primitive_tiles.hpp): each
// double bound rounded to the nearest float. Rounding is monotone (a <= b gives fl(a) <= fl(b)),
// so two double boxes that overlap have float boxes that overlap: a float test that rejects is
// exact, and the caller decides those that pass in doubles (floats that tie where the doubles do
// not overlap). A NaN bound fails every float comparison, as it fails the double ones. The test of
// one box against a run of boxes is a plain loop over contiguous floats that the compiler
// vectorizes (SSE2 on the baseline, wider with FIXDEC_NATIVE).
#pragma once

#include "core/collision/primitive_candidates.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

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
        for (int k = 0; k < 3; ++k) {
            m_lo[k].resize(n);
            m_hi[k].resize(n);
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
    // flags[i - begin] = whether box i overlaps b, for i in [begin, end): branch-free, vectorized.
    void overlap_flags(const FloatBox& b, std::size_t begin, std::size_t end, std::uint8_t* flags) const
    {
        const float* lx = m_lo[0].data();
        const float* ly = m_lo[1].data();
        const float* lz = m_lo[2].data();
        const float* hx = m_hi[0].data();
        const float* hy = m_hi[1].data();
        const float* hz = m_hi[2].data();
        for (std::size_t i = begin; i < end; ++i)
            flags[i - begin] = static_cast<std::uint8_t>((lx[i] <= b.hi[0]) & (b.lo[0] <= hx[i]) & (ly[i] <= b.hi[1]) &
                                                         (b.lo[1] <= hy[i]) & (lz[i] <= b.hi[2]) & (b.lo[2] <= hz[i]));
    }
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
    std::array<std::vector<float>, 3> m_lo, m_hi;
    std::vector<std::uint32_t> m_id;
    std::size_t m_n = 0;
};

}  // namespace fixdec::primitive_details
