#include "core/effects/strain_limit.hpp"

namespace fixdec {

namespace {
// Projecting to slightly inside the limit lets one pass of Gauss-Seidel settle chains of
// springs without oscillating on the boundary; 1e-6 relative is far below any visible effect.
constexpr double kInside = 1.0 - 1e-6;
} // namespace

StrainLimit::StrainLimit(const EffectSpec& spec, const Cloth& cloth)
    : m_iterations(spec.iterations), m_jacobi(spec.method == "pbd")
{
    m_limit.reserve(cloth.stretch.size());
    m_target.reserve(cloth.stretch.size());
    for (const auto& s : cloth.stretch) {
        m_limit.push_back((1.0 + cloth.strain_limit) * s.rest);
        m_target.push_back((1.0 + cloth.strain_limit) * s.rest * kInside);
    }
    if (m_jacobi) {
        m_delta = Positions::Zero(3, cloth.size());
        m_count = Eigen::VectorXi::Zero(cloth.size());
    }
}

bool StrainLimit::gauss_seidel_pass(Cloth& c) const
{
    bool violated = false;
    for (std::size_t s = 0; s < c.stretch.size(); ++s) {
        const Spring& sp = c.stretch[s];
        const double len = spring_length(c.x, sp);
        if (!(len > m_limit[s])) continue;
        violated = true;
        const double wa = c.inv_mass[sp.a], wb = c.inv_mass[sp.b];
        if (wa + wb == 0.0) continue;
        const Vec3 d = c.x.col(sp.b) - c.x.col(sp.a);
        const Vec3 corr = ((len - m_target[s]) / (len * (wa + wb))) * d;
        c.x.col(sp.a) += wa * corr;
        c.x.col(sp.b) -= wb * corr;
    }
    return violated;
}

bool StrainLimit::jacobi_pass(Cloth& c)
{
    bool violated = false;
    m_delta.setZero();
    m_count.setZero();
    for (std::size_t s = 0; s < c.stretch.size(); ++s) {
        const Spring& sp = c.stretch[s];
        const double len = spring_length(c.x, sp);
        if (!(len > m_limit[s])) continue;
        violated = true;
        const double wa = c.inv_mass[sp.a], wb = c.inv_mass[sp.b];
        if (wa + wb == 0.0) continue;
        const Vec3 d = c.x.col(sp.b) - c.x.col(sp.a);
        const Vec3 corr = ((len - m_target[s]) / (len * (wa + wb))) * d;
        m_delta.col(sp.a) += wa * corr;
        m_delta.col(sp.b) -= wb * corr;
        ++m_count[sp.a];
        ++m_count[sp.b];
    }
    for (std::uint32_t p = 0; p < c.size(); ++p)
        if (m_count[p] > 0) c.x.col(p) += m_delta.col(p) / m_count[p];
    return violated;
}

void StrainLimit::positions(StepContext& ctx)
{
    int pass = 0;
    // A pass that finds nothing over the limit ends the loop: that pass is the proof that every
    // stretch spring is at or below SL_max.
    while (pass < m_iterations) {
        ++pass;
        if (!(m_jacobi ? jacobi_pass(ctx.cloth) : gauss_seidel_pass(ctx.cloth))) break;
    }
    m_last_passes = pass;
}

} // namespace fixdec
