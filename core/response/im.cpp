#include "core/response/im.hpp"

#include "core/response/separation_direction.hpp"

namespace fixdec {

bool im_pair(Positions& x, const Positions& x_rest, const Eigen::VectorXd& w, std::uint32_t i, std::uint32_t j,
             double r)
{
    const double wsum = w[i] + w[j];
    if (wsum == 0.0) return false;
    // A pair at or beyond r does not move; most pairs after the first pass are, so that is
    // decided before any root or division: a squared distance above r^2 (1 + 1e-12) is
    // certainly not below r.
    const Vec3 d = x.col(j) - x.col(i);
    const double rr = r * r;
    if (rr > 0x1p-960 && d.squaredNorm() >= rr * (1.0 + 1e-12)) return false;  // (r^2 not near underflow)
    const double dist = d.norm();
    if (!(dist < r)) return false;
    const Vec3 n = separation_direction_of(d, dist, x_rest.col(i), x_rest.col(j), r);
    // (r - D) n is the separation still missing; with equal masses each side takes half of it,
    // which is the seed's C = 0.5 (1 - r / D)(x2 - x1) written without dividing by D.
    const Vec3 gap = (r - dist) * n;
    x.col(i) -= (w[i] / wsum) * gap;
    x.col(j) += (w[j] / wsum) * gap;
    return true;
}

void apply_im(Positions& x, const Positions& x_rest, const Eigen::VectorXd& w,
              const std::vector<ParticlePair>& contacts, double r, int iterations)
{
    for (int it = 0; it < iterations; ++it) {
        bool moved = false;
        for (const auto& c : contacts) moved |= im_pair(x, x_rest, w, c.i, c.j, r);
        if (!moved) break;
    }
}

}  // namespace fixdec
