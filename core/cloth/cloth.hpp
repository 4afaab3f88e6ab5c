// The cloth: particles on an nx x ny grid in structure-of-arrays form (3 x N Eigen matrices),
// two triangles per quad, and the springs that connect them.
#pragma once

#include "core/cloth/grid_topology.hpp"
#include "core/scene/scene.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <vector>

namespace fixdec {

struct Spring {
    std::uint32_t a = 0, b = 0;
    double rest = 0.0;
};

struct Cloth {
    GridTopology grid;
    double spacing_u = 0.0, spacing_v = 0.0;  // rest grid spacing along the two axes
    Positions x;                              // current positions
    Positions v;                              // velocities
    Positions x_start;                        // positions at the start of the current substep
    Positions x_rest;                         // rest (initial) positions
    Eigen::VectorXd mass;
    Eigen::VectorXd inv_mass;     // 0 for kinematic particles (pins, driven edges)
    std::vector<Spring> stretch;  // structural + shear: the springs strain limiting bounds
    std::vector<Spring> bend;     // two grid steps apart
    std::vector<Triangle> triangles;
    double thickness = 0.0;
    double strain_limit = 0.0;
    int neighbour_rings = 2;

    std::uint32_t size() const { return grid.size(); }
    // The longest rest length among stretch springs (the shear diagonal).
    double longest_rest() const;
    // SL_max of the longest stretch spring: (1 + s) * longest rest length. FixDeC's bound.
    double max_spring_length() const { return (1.0 + strain_limit) * longest_rest(); }
};

// Builds the rest configuration of a cloth from its spec (seeded jitter off the plane).
Cloth build_cloth(const ClothSpec& spec, std::uint64_t seed);

// Largest relative stretch max(|xa - xb| / rest) - 1 over the stretch springs (0 if none).
double max_strain(const Cloth& cloth);
double kinetic_energy(const Cloth& cloth);
// Length of a spring in the current configuration; the one function every strain check uses.
inline double spring_length(const Positions& x, const Spring& s) { return (x.col(s.a) - x.col(s.b)).norm(); }

}  // namespace fixdec
