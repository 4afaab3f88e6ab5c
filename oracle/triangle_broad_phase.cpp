#include "oracle/triangle_broad_phase.hpp"

#include "oracle/exact_triangle_test.hpp"

#include <algorithm>

namespace fixdec::oracle {

namespace {

// Chunk sizes of the parallel loops (triangles; box pairs).
constexpr std::size_t kTriangleGrain = 2048;
constexpr std::size_t kPairGrain = 16384;

}  // namespace

Aabb triangle_box(const Positions& V, const Triangle& t) { return aabb_of(V.col(t[0]), V.col(t[1]), V.col(t[2])); }

void TriangleBroadPhase::find(const Positions& V, const std::vector<Triangle>& F, TriangleCandidates& out,
                              WorkerPool& pool)
{
    out.is_degenerate.resize(F.size());
    m_triangle_boxes.resize(F.size());
    pool.for_chunks(F.size(), kTriangleGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t t = begin; t < end; ++t) {
            out.is_degenerate[t] = triangle_is_degenerate(V, F[t]) ? 1 : 0;
            m_triangle_boxes[t] = triangle_box(V, F[t]);
        }
    });
    out.degenerate.clear();
    out.regular.clear();
    out.collapsed.clear();
    m_boxes.clear();
    m_box_triangle.clear();
    m_degenerate_boxes.clear();
    m_boxes.reserve(F.size());
    m_box_triangle.reserve(F.size());
    for (std::uint32_t t = 0; t < F.size(); ++t) {
        if (out.is_degenerate[t]) {
            out.degenerate.push_back(t);
            m_degenerate_boxes.push_back(m_triangle_boxes[t]);
            continue;
        }
        m_boxes.push_back(m_triangle_boxes[t]);
        m_box_triangle.push_back(t);
    }
    auto ordered = [](std::uint32_t i, std::uint32_t j) { return IndexPair{std::min(i, j), std::max(i, j)}; };

    m_slab_finder.self_pairs(m_boxes, m_pairs, pool);
    out.regular.resize(m_pairs.size());
    pool.for_chunks(m_pairs.size(), kPairGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t p = begin; p < end; ++p)
            out.regular[p] = ordered(m_box_triangle[m_pairs[p].first], m_box_triangle[m_pairs[p].second]);
    });
    if (out.degenerate.empty()) return;
    m_finder.self_pairs(m_degenerate_boxes, m_pairs);
    for (const auto& [di, dj] : m_pairs) out.collapsed.push_back(ordered(out.degenerate[di], out.degenerate[dj]));
    m_finder.pairs(m_degenerate_boxes, m_boxes, m_pairs);
    for (const auto& [di, bj] : m_pairs) out.collapsed.push_back(ordered(out.degenerate[di], m_box_triangle[bj]));
}

}  // namespace fixdec::oracle
