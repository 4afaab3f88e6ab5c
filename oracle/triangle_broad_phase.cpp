#include "oracle/triangle_broad_phase.hpp"

#include "oracle/exact_triangle_test.hpp"

#include <algorithm>

namespace fixdec::oracle {

Aabb triangle_box(const Positions& V, const Triangle& t) { return aabb_of(V.col(t[0]), V.col(t[1]), V.col(t[2])); }

void TriangleBroadPhase::find(const Positions& V, const std::vector<Triangle>& F, TriangleCandidates& out)
{
    out.is_degenerate.assign(F.size(), 0);
    out.degenerate.clear();
    out.regular.clear();
    out.collapsed.clear();
    m_boxes.clear();
    m_box_triangle.clear();
    m_degenerate_boxes.clear();
    m_boxes.reserve(F.size());
    m_box_triangle.reserve(F.size());
    for (std::uint32_t t = 0; t < F.size(); ++t) {
        if (triangle_is_degenerate(V, F[t])) {
            out.is_degenerate[t] = 1;
            out.degenerate.push_back(t);
            m_degenerate_boxes.push_back(triangle_box(V, F[t]));
            continue;
        }
        m_boxes.push_back(triangle_box(V, F[t]));
        m_box_triangle.push_back(t);
    }
    auto ordered = [](std::uint32_t i, std::uint32_t j) { return IndexPair{std::min(i, j), std::max(i, j)}; };

    m_finder.self_pairs(m_boxes, m_pairs);
    out.regular.reserve(m_pairs.size());
    for (const auto& [bi, bj] : m_pairs) out.regular.push_back(ordered(m_box_triangle[bi], m_box_triangle[bj]));
    if (out.degenerate.empty()) return;
    m_finder.self_pairs(m_degenerate_boxes, m_pairs);
    for (const auto& [di, dj] : m_pairs) out.collapsed.push_back(ordered(out.degenerate[di], out.degenerate[dj]));
    m_finder.pairs(m_degenerate_boxes, m_boxes, m_pairs);
    for (const auto& [di, bj] : m_pairs) out.collapsed.push_back(ordered(out.degenerate[di], m_box_triangle[bj]));
}

}  // namespace fixdec::oracle
