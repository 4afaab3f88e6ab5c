#include "oracle/continuous_oracle.hpp"

#include "oracle/continuous/crossing_finder.hpp"

#include <sstream>
#include <string>

namespace fixdec::oracle {
namespace {

std::string describe(const Crossing& c)
{
    std::ostringstream s;
    s.precision(17);
    if (c.kind == "vertex_face")
        s << "vertex " << c.ids[0] << " meets triangle (" << c.ids[1] << ", " << c.ids[2] << ", " << c.ids[3] << ")";
    else
        s << "edge (" << c.ids[0] << ", " << c.ids[1] << ") meets edge (" << c.ids[2] << ", " << c.ids[3] << ")";
    s << " at t = " << c.t << " of the substep (" << c.kind << ")";
    return s.str();
}

class ContinuousOracle final : public Oracle {
public:
    std::string_view name() const override { return "continuous"; }
    std::vector<Metric> measures() const override { return {Metric::crossings}; }
    void check(const FrameInput& in, FrameVerdict&) override
    {
        if (!in.x || !in.triangles) throw InputError("oracle continuous: the frame has no positions or no triangles");
    }
    bool judges_substeps() const override { return true; }
    void check_substep(const SubstepInput& in, FrameVerdict& verdict) override
    {
        if (!in.x_start || !in.x_end || !in.triangles)
            throw InputError("oracle continuous: the substep has no start or end positions or no triangles");
        // After the first substep a contact at t = 0 began in an earlier substep, reported there.
        m_finder.find(*in.x_start, *in.x_end, *in.triangles, m_crossings, !m_judged_any);
        m_judged_any = true;
        for (const Crossing& c : m_crossings) {
            ++verdict.crossings;
            Discrepancy& d = verdict.discrepancies.emplace_back();
            d.frame = in.frame;
            d.substep = in.substep;
            d.kind = DiscrepancyKind::crossing;
            d.oracle = "continuous";
            d.ids.assign(c.ids.begin(), c.ids.end());
            d.coordinates.reserve(8);
            for (const Positions* x : {in.x_start, in.x_end})
                for (std::int64_t id : c.ids) d.coordinates.push_back(x->col(static_cast<Eigen::Index>(id)));
            d.time_of_impact = c.t;
            d.detail = describe(c);
        }
    }

    const CrossingFinderStats& stats() const { return m_finder.stats(); }

private:
    CrossingFinder m_finder;
    std::vector<Crossing> m_crossings;
    bool m_judged_any = false;  // a substep was judged before (t = 0 contacts were reported then)
};

}  // namespace

std::unique_ptr<Oracle> make_continuous_oracle() { return std::make_unique<ContinuousOracle>(); }

const CrossingFinderStats* continuous_oracle_stats(const Oracle& oracle)
{
    const auto* c = dynamic_cast<const ContinuousOracle*>(&oracle);
    return c ? &c->stats() : nullptr;
}

}  // namespace fixdec::oracle
