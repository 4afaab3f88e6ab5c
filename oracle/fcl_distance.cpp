#include "oracle/fcl_distance.hpp"

#include "oracle/details/fcl_backend.hpp"

namespace fixdec::oracle {

namespace {

class FclOracle final : public Oracle {
public:
    std::string_view name() const override { return "fcl"; }
    std::vector<Metric> measures() const override { return {Metric::oracle_disagreements}; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        check_cross_check(name(), in, m_backend, verdict);
    }

private:
    details::FclBackend m_backend;
};

}  // namespace

std::vector<CrossCheckComparison> compare_fcl_with_cgal(const Positions& V, const std::vector<Triangle>& F)
{
    details::FclBackend backend;
    return compare_with_cgal(V, F, backend);
}

std::unique_ptr<Oracle> make_fcl_oracle() { return std::make_unique<FclOracle>(); }

}  // namespace fixdec::oracle
