// The proximity stage of the proximity rung (Bridson, Fedkiw and Anderson 2002, section 7.1, in
// this position-based engine): before the continuous check, every vertex-face and edge-edge pair
// (the same candidates and exclusions as ccd, core/collision/primitive_broadphase.hpp, found with
// the FixDeC tile cull, PrimitiveCull::tiles, in the canonical pair order) whose
// predicted positions x1 are closer than the thickness h gets
//   - an inelastic impulse: the approach along the contact normal n over the substep
//     (n . (d(x1) - d(x0)) < 0, d the closest-point difference with x1's weights) is removed;
//   - a spring-like push within the thickness: a further (h - dist) / 4, at most 0.1 h a call,
//     so the repulsion cannot throw a pair apart faster than a fraction of the overlap a substep;
// shared by inverse mass and barycentric weights (linear momentum kept). n is the closest-point
// direction at x1, or at x0 when the pair (nearly) touches at x1. One Gauss-Seidel pass in
// candidate order (canonical), over the candidates found at the pass's start. It proves nothing: response = "proximity" runs ccd (core/response/ccd.hpp)
// right after it, which keeps the guarantee; the stage keeps most pairs from colliding at all.
// A pair found farther than h (by its floating-point closest points) is certified with the
// excess less 1e-9 of its coordinates' magnitude (collision/pair_certificates.hpp) and not
// measured again while the travel of its particles stays below that, unless one of them was
// moved earlier in the same pass.
#pragma once

#include "core/collision/pair_certificates.hpp"
#include "core/collision/primitive_broadphase.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <vector>

namespace fixdec {

// The margin of the stage's broad-phase boxes as a fraction of the thickness h: a pair closer
// than h is closer than h on every axis, so the boxes of its primitives grown by h / 2 overlap (a
// margin of h, the boxes' own definition, would also keep pairs up to 2 h apart on every axis:
// on crumple-squeeze 32 the pass then ran closest_points on about twice the pairs, for the same
// trajectory).
inline constexpr double kProximityBoxMargin = 0.5;

// The Verlet skin of the stage's broad phase, as a fraction of the default
// (primitive_broadphase.hpp): the stage's margin (h / 2) is large beside its motion per substep,
// and a thinner skin keeps fewer pairs for the same number of rebuilds. A quarter since the
// partial rebuilds go through the tiles (session 18; against a half, the proximity rung at
// 64 x 64 took 0.87-0.975x on six shipped cases and 1.02x on crumple-squeeze, min of 2
// interleaved, the same trajectories; the ccd stage's skin stays a half: 0.35 measured 0.96x and
// 0.99x on drop-on-sphere and hanging-1 and 1.025x on crumple-twist, single runs).
inline constexpr double kProximitySkinScale = 0.25;

struct ProximityStats {
    std::uint64_t pairs = 0;  // pairs closer than the thickness, over the frame's substeps
};

class ProximityResponse {
public:
    ProximityResponse(const std::vector<Triangle>& triangles, std::uint32_t particles, double thickness);
    void apply(const Positions& x0, Positions& x1, const Eigen::VectorXd& inv_mass, ProximityStats& stats);

private:
    double m_thickness;
    PrimitiveBroadphase m_broadphase;
    PairCertificates m_certificates;
    std::vector<std::uint8_t> m_moved;       // per particle: moved by this pass
    std::vector<std::uint32_t> m_moved_ids;  // the particles flagged in m_moved
};

}  // namespace fixdec
