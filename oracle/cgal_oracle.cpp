#include "oracle/cgal_oracle.hpp"

#include "oracle/adjacency.hpp"
#include "oracle/triangle_intersections.hpp"
#include "oracle/triangle_pair_record.hpp"

#include <string>

namespace fixdec::oracle {

namespace {

class CgalOracle final : public Oracle {
public:
    std::string_view name() const override { return "cgal"; }
    std::vector<Metric> measures() const override { return {Metric::penetrations}; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        require_mesh(in, "cgal");
        const Positions& V = *in.x;
        const std::vector<Triangle>& F = *in.triangles;
        const TriTriResult r = find_intersecting_triangles(V, F, m_work);
        verdict.penetrations += r.pairs.size();
        verdict.discrepancies.reserve(verdict.discrepancies.size() + r.pairs.size() + r.degenerate.size());
        for (std::size_t k = 0; k < r.pairs.size(); ++k) {
            const auto [a, b] = r.pairs[k];
            Discrepancy& d = verdict.discrepancies.emplace_back(
                triangle_pair_record(in, DiscrepancyKind::penetration, "cgal", a, b));
            d.detail = penetration_detail(r.adjacency[k]);
        }
        for (std::uint32_t t : r.degenerate) {
            Discrepancy d;
            d.frame = in.frame;
            d.kind = DiscrepancyKind::degenerate_triangle;
            d.oracle = "cgal";
            d.ids = {t};
            for (int c = 0; c < 3; ++c) d.coordinates.push_back(V.col(F[t][c]));
            d.detail = "zero-area triangle, tested as the segment or point it is";
            verdict.discrepancies.push_back(std::move(d));
        }
    }

private:
    TriTriWorkspace m_work;
};

}  // namespace

std::unique_ptr<Oracle> make_cgal_oracle() { return std::make_unique<CgalOracle>(); }

}  // namespace fixdec::oracle
