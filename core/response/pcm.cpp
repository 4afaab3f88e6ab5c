#include "core/response/pcm.hpp"

#include "core/response/separation_direction.hpp"

namespace fixdec {

void pcm_pair(const Positions& x, const Positions& x_rest, Positions& v, const Eigen::VectorXd& w, std::uint32_t i,
              std::uint32_t j, const PcmParams& prm)
{
    const double wsum = w[i] + w[j];
    if (wsum == 0.0) return;
    double dist = 0.0;
    const Vec3 n = separation_direction(x.col(i), x.col(j), x_rest.col(i), x_rest.col(j), prm.thickness, dist);
    if (!(dist < prm.thickness)) return;
    const Vec3 vrel = v.col(j) - v.col(i);
    const double vn = vrel.dot(n);
    if (!(vn < 0.0)) return;  // separating already: nothing to do
    const Vec3 vt = vrel - vn * n;
    // seed Fig. 3: v_n = -e v_n, v_t = (1 - friction) v_t, applied to the relative velocity and
    // shared by inverse mass so momentum is conserved.
    const Vec3 dv = (-(1.0 + prm.restitution) * vn) * n - prm.friction * vt;
    v.col(i) -= (w[i] / wsum) * dv;
    v.col(j) += (w[j] / wsum) * dv;
}

void apply_pcm(const Positions& x, const Positions& x_rest, Positions& v, const Eigen::VectorXd& w,
               const std::vector<ParticlePair>& contacts, const PcmParams& prm)
{
    for (const auto& c : contacts) pcm_pair(x, x_rest, v, w, c.i, c.j, prm);
}

}  // namespace fixdec
