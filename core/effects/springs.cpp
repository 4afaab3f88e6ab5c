#include "core/effects/springs.hpp"

#include <algorithm>
#include <limits>

namespace fixdec {

XpbdSprings::XpbdSprings(std::string_view name, const std::vector<Spring>& springs,
                         const std::vector<double>& stiffness, int iterations)
    : m_name(name), m_springs(springs), m_compliance(springs.size()), m_lambda(springs.size()),
      m_iterations(iterations)
{
    for (std::size_t s = 0; s < springs.size(); ++s)
        m_compliance[s] = stiffness[s] > 0.0 ? 1.0 / stiffness[s] : std::numeric_limits<double>::max();
}

void XpbdSprings::positions(StepContext& ctx)
{
    Positions& x = ctx.cloth.x;
    const auto& w = ctx.cloth.inv_mass;
    const double inv_h2 = 1.0 / (ctx.h * ctx.h);
    std::fill(m_lambda.begin(), m_lambda.end(), 0.0);
    for (int it = 0; it < m_iterations; ++it)
        for (std::size_t s = 0; s < m_springs.size(); ++s) {
            const Spring& sp = m_springs[s];
            const double wsum = w[sp.a] + w[sp.b];
            if (wsum == 0.0 || m_compliance[s] == std::numeric_limits<double>::max()) continue;
            const Vec3 d = x.col(sp.b) - x.col(sp.a);
            const double len = d.norm();
            // Coincident endpoints give no direction; the spring is skipped for this pass
            // (deliberately: any direction would be arbitrary, and no NaN may leave here).
            if (!(len > 1e-300)) continue;
            const double alpha = m_compliance[s] * inv_h2;
            const double dl = (-(len - sp.rest) - alpha * m_lambda[s]) / (wsum + alpha);
            m_lambda[s] += dl;
            const Vec3 corr = (dl / len) * d;
            x.col(sp.a) -= w[sp.a] * corr;
            x.col(sp.b) += w[sp.b] * corr;
        }
}

} // namespace fixdec
