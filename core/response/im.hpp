// IM, the seed's improvement method (seed Figs. 4-5): a pair with D = |x2 - x1| < r is pushed
// apart along the pair direction until it is r apart,
//     C = 0.5 (1 - r / D) (x2 - x1);  x1 += C;  x2 -= C
// (the paper prints '+' twice; the sign that separates is meant), shared by inverse mass when
// the masses differ or one end is driven, and repeated for a number of iterations like a PBD
// inequality constraint. Velocities follow from positions.
#pragma once

#include "core/types.hpp"

#include <vector>

namespace fixdec {

// One pair; symmetric in (i, j). Returns true when it moved the pair.
bool im_pair(Positions& x, const Positions& x_rest, const Eigen::VectorXd& inv_mass, std::uint32_t i, std::uint32_t j,
             double thickness);

// `iterations` Gauss-Seidel passes over the contacts in the given (canonical, sorted) order;
// stops early after a pass that moved nothing.
void apply_im(Positions& x, const Positions& x_rest, const Eigen::VectorXd& inv_mass,
              const std::vector<ParticlePair>& contacts, double thickness, int iterations);

}  // namespace fixdec
