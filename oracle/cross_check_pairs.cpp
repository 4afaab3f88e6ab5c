#include "oracle/cross_check_pairs.hpp"

#include "oracle/cgal_triangle_triangle.hpp"

#include <algorithm>

namespace fixdec::oracle {

std::vector<CrossCheckPair> cross_check_pairs(const Positions& V, const std::vector<Triangle>& F)
{
    validate_mesh(V, F);
    std::vector<char> degenerate(F.size());
    for (std::size_t t = 0; t < F.size(); ++t) degenerate[t] = triangle_is_degenerate(V, F[t]) ? 1 : 0;
    std::vector<CrossCheckPair> out;
    for (const auto& [i, j] : triangle_candidate_pairs(V, F)) {
        if (degenerate[i] || degenerate[j] || adjacency_of(F[i], F[j]) != Adjacency::disjoint) continue;
        CrossCheckPair p;
        p.a = std::min(i, j);
        p.b = std::max(i, j);
        const Triangle& ta = F[p.a];
        const Triangle& tb = F[p.b];
        p.cgal_intersect =
            triangles_touch_exact(V.col(ta[0]), V.col(ta[1]), V.col(ta[2]), V.col(tb[0]), V.col(tb[1]), V.col(tb[2]));
        out.push_back(p);
    }
    std::sort(out.begin(), out.end(),
              [](const CrossCheckPair& x, const CrossCheckPair& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    return out;
}

}  // namespace fixdec::oracle
