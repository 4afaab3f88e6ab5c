#include "oracle/cross_check.hpp"

#include "oracle/adjacency.hpp"
#include "oracle/exact_triangle_test.hpp"
#include "oracle/fp_traps_suspended.hpp"
#include "oracle/mesh_validation.hpp"
#include "oracle/triangle_broad_phase.hpp"
#include "oracle/triangle_pair_record.hpp"

#include <algorithm>

namespace fixdec::oracle {

std::vector<CrossCheckPair> cross_check_pairs(const Positions& V, const std::vector<Triangle>& F)
{
    validate_mesh(V, F);
    TriangleBroadPhase broad_phase;
    TriangleCandidates candidates;
    broad_phase.find(V, F, candidates);
    std::vector<CrossCheckPair> out;
    for (const auto& [a, b] : candidates.regular) {
        const Triangle& ta = F[a];
        const Triangle& tb = F[b];
        if (adjacency_of(ta, tb) != Adjacency::disjoint) continue;
        out.push_back(CrossCheckPair{
            a, b,
            triangles_touch_exact(V.col(ta[0]), V.col(ta[1]), V.col(ta[2]), V.col(tb[0]), V.col(tb[1]), V.col(tb[2]))});
    }
    std::sort(out.begin(), out.end(),
              [](const CrossCheckPair& x, const CrossCheckPair& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    return out;
}

std::vector<CrossCheckComparison> compare_with_cgal(const Positions& V, const std::vector<Triangle>& F,
                                                    CrossCheckBackend& backend)
{
    const std::vector<CrossCheckPair> pairs = cross_check_pairs(V, F);
    std::vector<CrossCheckComparison> out;
    if (pairs.empty()) return out;
    const FpTrapsSuspended library_arithmetic;
    backend.prepare(V, F);
    out.reserve(pairs.size());
    for (const CrossCheckPair& p : pairs) backend.compare(V, F, p, out);
    return out;
}

void check_cross_check(std::string_view oracle, const FrameInput& in, CrossCheckBackend& backend, FrameVerdict& verdict)
{
    require_mesh(in, oracle);
    for (const CrossCheckComparison& c : compare_with_cgal(*in.x, *in.triangles, backend)) {
        if (!c.disagrees()) continue;
        ++verdict.oracle_disagreements;
        Discrepancy& d = verdict.discrepancies.emplace_back(
            triangle_pair_record(in, DiscrepancyKind::oracle_disagreement, oracle, c.a, c.b));
        d.distance = c.distance;
        d.detail = backend.detail(c);
    }
}

}  // namespace fixdec::oracle
