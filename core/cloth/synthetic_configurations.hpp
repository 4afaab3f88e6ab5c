// Deterministic cloth configurations for the broad-phase tests, the benchmark and the fuzzer
// (the two configurations of design/measurements.md): positions on an n x n particle grid with
// spacing h, contact radius r = 0.5 h, and a spring bound SL_max that holds for every structural
// and shear spring, so FixDeC's bound "Chebyshev distance k => within k * SL_max" is true.
#pragma once

#include "core/cloth/grid_topology.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <string>

namespace fixdec {

struct SyntheticConfiguration {
    std::string name;
    Positions x;
    GridTopology grid;
    double h = 0.0;          // rest spacing of the grid
    double thickness = 0.0;  // contact distance r = 0.5 h
    int neighbour_rings = 2;
    double max_spring_length = 0.0;  // SL_max: max((1 + s) sqrt(2) h, longest actual spring)
};

// Strain-limit slack s of SL_max = (1 + s) * shear rest length.
inline constexpr double kSyntheticStrainSlack = 0.1;
// Grid spacing of every synthetic configuration.
inline constexpr double kSyntheticSpacing = 0.01;

// An n x n grid folded along its rows into `layers` flat layers (a zig-zag stack) whose planes are
// gap_ratio * r apart: every particle touches the one above and below it in the neighbouring
// layers, except near the folds where those are grid neighbours. Throws InputError when n < 2,
// layers < 1 or gap_ratio is not positive and finite.
SyntheticConfiguration accordion_fold(int n, int layers = 8, double gap_ratio = 0.6);

// A crumpled, compressed sheet: the grid compressed in its plane and wrinkled in 3D by a smooth
// random field of plane waves (wavelengths 6-16 h, so its statistics do not depend on n), then
// strain-limited (Provot projection of the structural and shear springs onto SL_max). About two
// true contact pairs per particle at every n. Deterministic for a given (n, seed). Throws
// InputError when n < 2.
SyntheticConfiguration crumpled_ball(int n, std::uint64_t seed);

// A flat, unstretched n x n sheet: no contacts at all.
SyntheticConfiguration flat_sheet(int n);

// Longest structural (grid edge) or shear (quad diagonal) spring of a configuration.
double max_structural_shear_spring(const Positions& x, const GridTopology& grid);

}  // namespace fixdec
