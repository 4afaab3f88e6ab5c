#include "oracle/ccd_gjk.hpp"

#include "oracle/details/libccd_backend.hpp"
#include "oracle/fp_traps_suspended.hpp"

namespace fixdec::oracle {

namespace {

class CcdOracle final : public Oracle {
public:
    std::string_view name() const override { return "libccd"; }
    std::vector<Metric> measures() const override { return {Metric::oracle_disagreements}; }
    void check(const FrameInput& in, FrameVerdict& verdict) override
    {
        check_cross_check(name(), in, m_backend, verdict);
    }

private:
    details::LibccdBackend m_backend;
};

}  // namespace

bool ccd_gjk_intersect(const Vec3 ta[3], const Vec3 tb[3])
{
    const FpTrapsSuspended ccd_arithmetic;
    return details::libccd_intersect(details::CcdMethod::gjk, ta, tb);
}

bool ccd_mpr_intersect(const Vec3 ta[3], const Vec3 tb[3])
{
    const FpTrapsSuspended ccd_arithmetic;
    return details::libccd_intersect(details::CcdMethod::mpr, ta, tb);
}

std::vector<CrossCheckComparison> compare_ccd_with_cgal(const Positions& V, const std::vector<Triangle>& F)
{
    details::LibccdBackend backend;
    return compare_with_cgal(V, F, backend);
}

std::unique_ptr<Oracle> make_ccd_oracle() { return std::make_unique<CcdOracle>(); }

}  // namespace fixdec::oracle
