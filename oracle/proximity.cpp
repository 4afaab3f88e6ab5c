#include "oracle/proximity.hpp"

#include "oracle/aabb_grid.hpp"
#include "oracle/exact_closer_than.hpp"
#include "oracle/mesh_validation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace fixdec::oracle {

namespace {

using Edge = std::array<std::uint32_t, 2>;

std::vector<Edge> unique_edges(const std::vector<Triangle>& F)
{
    std::vector<Edge> edges;
    edges.reserve(3 * F.size());
    for (const Triangle& t : F)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (a != b) edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

struct Hit {
    std::uint32_t a, b;  // (vertex, triangle) or (edge, edge) indices
    bool operator<(const Hit& o) const { return a != o.a ? a < o.a : b < o.b; }
};

class ProximityOracle final : public Oracle {
public:
    std::string_view name() const override { return "proximity"; }
    std::vector<Metric> measures() const override { return {Metric::proximity_pairs}; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        if (!in.x || !in.triangles) throw InputError("oracle proximity: the frame has no positions or no triangles");
        const ProximityResult r = find_proximity_pairs(*in.x, *in.triangles, in.thickness);
        verdict.proximity_pairs += r.total();
        const Positions& V = *in.x;
        for (const ProximityRecord& rec : r.first) {
            Discrepancy d;
            d.frame = in.frame;
            d.kind = DiscrepancyKind::proximity;
            d.oracle = "proximity";
            d.ids.assign(rec.vertices.begin(), rec.vertices.end());
            if (!rec.edge_edge) d.ids.push_back(rec.triangle);
            for (std::uint32_t v : rec.vertices) d.coordinates.push_back(V.col(v));
            d.distance = rec.distance;
            d.detail = rec.edge_edge ? "edge_edge" : "vertex_triangle";
            verdict.discrepancies.push_back(std::move(d));
        }
    }
};

}  // namespace

ProximityResult find_proximity_pairs(const Positions& V, const std::vector<Triangle>& F, double r, std::size_t keep)
{
    if (!std::isfinite(r) || r < 0.0) throw InputError("thickness must be finite and >= 0, got " + std::to_string(r));
    validate_mesh(V, F);
    ProximityResult result;
    if (r == 0.0 || F.empty()) return result;

    // Vertex-triangle pairs.
    std::vector<std::uint32_t> used;
    used.reserve(3 * F.size());
    for (const Triangle& t : F) used.insert(used.end(), t.begin(), t.end());
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    std::vector<Aabb> vboxes(used.size()), tboxes(F.size());
    for (std::size_t k = 0; k < used.size(); ++k) vboxes[k] = inflated(aabb_of(V.col(used[k])), r);
    for (std::size_t t = 0; t < F.size(); ++t) tboxes[t] = aabb_of(V.col(F[t][0]), V.col(F[t][1]), V.col(F[t][2]));
    // A pair with two points closer than r (a corner of each primitive) is closer than r: that
    // is decided in double, before the interval and exact stages. The computed |p - q|^2 is
    // within 8 units in the last place of the exact one (three rounded differences, squares and
    // sums) and r^2 within one, so below r^2 (1 - 2^-40) the exact square is below r^2; where
    // r^2 is near underflow or overflow the shortcut is off.
    const double rr = r * r;
    const double surely = rr > 0x1p-900 && rr < 0x1p+900 ? rr * (1.0 - 0x1p-40) : 0.0;
    const auto points_closer = [&](std::uint32_t p, std::uint32_t q) {
        return (V.col(p) - V.col(q)).squaredNorm() < surely;
    };
    std::vector<Hit> vt;
    for (const auto& [k, t] : overlapping_pairs(vboxes, tboxes)) {
        const std::uint32_t v = used[k];
        const Triangle& tri = F[t];
        if (v == tri[0] || v == tri[1] || v == tri[2]) continue;
        if (points_closer(v, tri[0]) || points_closer(v, tri[1]) || points_closer(v, tri[2]) ||
            point_triangle_closer(V.col(v), V.col(tri[0]), V.col(tri[1]), V.col(tri[2]), r))
            vt.push_back({v, t});
    }
    std::sort(vt.begin(), vt.end());
    result.vertex_triangle = vt.size();

    // Edge-edge pairs: every edge box inflated by r / 2 (rounded up, then outward), so two boxes
    // within r of each other along every axis overlap; one self search gives each unordered pair
    // once (i < j), with a quarter of the comparisons of one inflated copy against the plain one.
    const std::vector<Edge> edges = unique_edges(F);
    double half = 0.5 * r;
    if (half + half < r) half = std::nextafter(half, r);  // only where r / 2 is subnormal
    std::vector<Aabb> ehalf(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e)
        ehalf[e] = inflated(aabb_of(V.col(edges[e][0]), V.col(edges[e][1])), half);
    std::vector<Hit> ee;
    for (const auto& [i, j] : overlapping_pairs(ehalf)) {
        const Edge& ea = edges[i];
        const Edge& eb = edges[j];
        if (ea[0] == eb[0] || ea[0] == eb[1] || ea[1] == eb[0] || ea[1] == eb[1]) continue;
        if (points_closer(ea[0], eb[0]) || points_closer(ea[0], eb[1]) || points_closer(ea[1], eb[0]) ||
            points_closer(ea[1], eb[1]) ||
            segment_segment_closer(V.col(ea[0]), V.col(ea[1]), V.col(eb[0]), V.col(eb[1]), r))
            ee.push_back({i, j});
    }
    std::sort(ee.begin(), ee.end());
    result.edge_edge = ee.size();

    for (const Hit& h : vt) {
        if (result.first.size() >= keep) break;
        const Triangle& tri = F[h.b];
        ProximityRecord rec;
        rec.vertices = {h.a, tri[0], tri[1], tri[2]};
        rec.triangle = h.b;
        rec.distance = approx_point_triangle_distance(V.col(h.a), V.col(tri[0]), V.col(tri[1]), V.col(tri[2]));
        result.first.push_back(rec);
    }
    for (const Hit& h : ee) {
        if (result.first.size() >= keep) break;
        ProximityRecord rec;
        rec.edge_edge = true;
        rec.vertices = {edges[h.a][0], edges[h.a][1], edges[h.b][0], edges[h.b][1]};
        rec.distance = approx_segment_segment_distance(V.col(rec.vertices[0]), V.col(rec.vertices[1]),
                                                       V.col(rec.vertices[2]), V.col(rec.vertices[3]));
        result.first.push_back(rec);
    }
    return result;
}

std::unique_ptr<Oracle> make_proximity_oracle() { return std::make_unique<ProximityOracle>(); }

}  // namespace fixdec::oracle
