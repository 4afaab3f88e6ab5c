// PCM, the particle collision method (seed Fig. 3): a velocity-level response only. For a pair
// closer than the thickness that approaches, the normal part of the relative velocity is
// reflected with restitution e and the tangential part damped by the friction factor; there is
// no position correction, so pairs may stay closer than r (the seed says so).
#pragma once

#include "core/types.hpp"

#include <vector>

namespace fixdec {

struct PcmParams {
    double thickness = 0.0;
    double restitution = 0.1;
    double friction = 0.1;
};

// One pair; symmetric: swapping (i, j) gives the same velocities.
void pcm_pair(const Positions& x, const Positions& x_rest, Positions& v, const Eigen::VectorXd& inv_mass,
              std::uint32_t i, std::uint32_t j, const PcmParams& params);

// All contacts in the given (canonical, sorted) order.
void apply_pcm(const Positions& x, const Positions& x_rest, Positions& v, const Eigen::VectorXd& inv_mass,
               const std::vector<ParticlePair>& contacts, const PcmParams& params);

}  // namespace fixdec
