#include "oracle/cgal_oracle.hpp"

#include "oracle/adjacency.hpp"
#include "oracle/details/worker_pool.hpp"
#include "oracle/triangle_intersections.hpp"
#include "oracle/triangle_pair_record.hpp"

#include <string>

namespace fixdec::oracle {

namespace {

// Records per parallel chunk.
constexpr std::size_t kRecordGrain = 512;

class CgalOracle final : public Oracle {
public:
    explicit CgalOracle(const OracleOptions& options) : m_pool(options.threads) {}
    std::string_view name() const override { return "cgal"; }
    std::vector<Metric> measures() const override { return {Metric::penetrations}; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        m_pool.execute([&] { check_in_pool(in, verdict); });
    }

private:
    void check_in_pool(const FrameInput& in, FrameVerdict& verdict)
    {
        require_mesh(in, "cgal");
        const Positions& V = *in.x;
        const std::vector<Triangle>& F = *in.triangles;
        const TriTriResult r = find_intersecting_triangles(V, F, m_work, m_pool);
        verdict.penetrations += r.pairs.size();
        verdict.discrepancies.reserve(verdict.discrepancies.size() + r.pairs.size() + r.degenerate.size());
        // The records in pair order, each built in its own slot.
        const std::size_t first = verdict.discrepancies.size();
        verdict.discrepancies.resize(first + r.pairs.size());
        m_pool.for_chunks(r.pairs.size(), kRecordGrain, [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) {
                const auto [a, b] = r.pairs[k];
                Discrepancy& d = verdict.discrepancies[first + k];
                d = triangle_pair_record(in, DiscrepancyKind::penetration, "cgal", a, b);
                d.detail = penetration_detail(r.adjacency[k]);
            }
        });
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

    WorkerPool m_pool;
    TriTriWorkspace m_work;
};

}  // namespace

std::unique_ptr<Oracle> make_cgal_oracle(const OracleOptions& options) { return std::make_unique<CgalOracle>(options); }

}  // namespace fixdec::oracle
