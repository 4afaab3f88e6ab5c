// Rigid impact zones (Provot 1997; Bridson, Fedkiw and Anderson 2002): particles of colliding
// pairs are merged into zones (union-find), and a zone's motion over the substep is replaced by
// the rigid motion with the same linear and angular momentum.
//
// Why a rigid zone cannot collide with itself along linear trajectories: the rigid displacement
// is u(x) = U + w x (x - c), so x(t) = x + t u(x) is an affine map whose linear part I + t [w]x
// has singular values sqrt(1 + t^2 |w|^2 sin^2) >= 1: every distance inside the zone (between
// points, and so between a point and a triangle or two segments, which are images of convex
// sets) is at least its distance at t = 0.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace fixdec {

class ZoneSets {
public:
    void reset(std::uint32_t n);
    std::uint32_t find(std::uint32_t p);
    // Returns true when a and b were in different sets.
    bool unite(std::uint32_t a, std::uint32_t b);

private:
    std::vector<std::uint32_t> m_parent;
    std::vector<std::uint32_t> m_rank;
};

// Replaces x1 - x0 of `members` by the rigid displacement of equal linear and angular momentum
// (masses `mass`, all > 0) about the members' centre of mass at x0. A zone of one particle, or of
// coincident particles, keeps its mean displacement; a collinear zone gets no spin about its line
// (it has no angular momentum about it).
void rigidify_zone(const Positions& x0, Positions& x1, const Eigen::VectorXd& mass,
                   std::span<const std::uint32_t> members);

// A zone with kinematic particles (inv_mass 0: pinned or driven; their x1 is their target and is
// kept). When every kinematic member has the same displacement u (x1 - x0, compared exactly) the
// zone moves rigidly with it: translation u and a spin about the kinematic members, fitted to the
// free members' angular momentum about the first kinematic one (any spin when the kinematic
// members coincide, a spin about their line when they are collinear, none otherwise). Returns
// false, changing nothing, when the kinematic displacements differ (no rigid motion fits: the
// caller freezes the zone). The motion is rigid in the sense above (x + t (u + w x (x - p))), so
// the zone cannot collide with itself; the kinematic members reach their targets exactly.
bool rigidify_kinematic_zone(const Positions& x0, Positions& x1, const Eigen::VectorXd& mass,
                             const Eigen::VectorXd& inv_mass, std::span<const std::uint32_t> members);

}  // namespace fixdec
