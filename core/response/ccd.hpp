// The ccd response: continuous collision handling of one substep's motion from x0 (the substep's
// start positions, assumed touch-free) to x1 (the predicted positions after every other position
// effect), in the order of Bridson, Fedkiw and Anderson 2002:
//   1. up to `iterations` passes of detection + inelastic impulses: every vertex-face and
//      edge-edge pair that the conservative swept check (collision/swept_ccd.hpp) finds closer
//      than the separation gets its end positions moved apart along the contact normal until
//      its normal distance at t = 1 is twice the separation, shared by inverse mass and the
//      barycentric weights of the closest points at the first unproven time;
//   2. the fail-safe, rigid impact zones: the particles of every remaining pair are merged into
//      zones, each zone moves rigidly with its linear and angular momentum (collision/
//      impact_zones.hpp), then detection runs again, and so on. A zone with kinematic (pinned
//      or driven) particles moves rigidly with them when they all have the same displacement
//      (a spin about them fitted to the free particles: rigidify_kinematic_zone); when they do
//      not, no rigid motion fits and the zone is frozen (x1 = x0 for all its particles, the
//      kinematic ones included: they catch up with their targets next substep); so is a zone
//      with a pair left inside it after a rigid motion (a false positive of the check, or
//      rounding), and a zone merged with a frozen one.
// Certificates (collision/pair_certificates.hpp): a pair the swept check proves apart by one
// plane over the whole motion comes with a slack (SweptCheck::slack); while its particles' travel
// since then stays below it, the pair is still farther apart than the separation and later
// detections do not test it again. When the travel has outgrown the slack, the plane that
// proved the pair (SweptCheck::axis, kept with the certificate) is tried first on the new motion
// (plane_slack: the coordinate-axes test's cost, no closest points); a pair it still separates by
// more than the separation gets a new certificate from it, any other one the swept check.
// Termination and the guarantee: a detection in the fail-safe skips only pairs whose four
// particles do not move at all (x1 == x0 exactly), which keep their touch-free start distance,
// pairs a certificate still proves apart,
// and pairs with no zone member, whose x1 did not change since a detection proved them apart
// (the fail-safe moves zone members only; likewise an impulse pass moves only particles of the
// pairs found, and the next detection tests only pairs with one of those).
// Every other pair found either joins two zones (fewer zones) or freezes a zone (fewer moving
// zones at the same number of zones), so the loop ends, at the latest with one frozen zone of
// every particle; when it ends the check proved every moving pair apart. So the substep's motion
// is touch-free whenever x0 is.
#pragma once

#include "core/collision/impact_zones.hpp"
#include "core/collision/pair_certificates.hpp"
#include "core/collision/primitive_broadphase.hpp"
#include "core/collision/swept_ccd.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <vector>

namespace fixdec {

struct CcdStats {
    std::uint64_t impulse_iterations = 0;         // detection + impulse passes run
    std::uint64_t colliding_pairs = 0;            // pairs found by the first detection
    std::uint64_t impact_zones = 0;               // zones formed by the fail-safe
    std::uint64_t impact_zones_frozen = 0;        // of which frozen (x1 = x0)
    std::uint64_t impact_zone_max_particles = 0;  // the largest zone
    std::uint64_t failsafe_rounds = 0;
};

// The minimum separation of the ccd response as a fraction of the cloth's thickness.
inline constexpr double kCcdSeparation = 0.1;

// The Verlet skin of the response's broad phase, as a fraction of the default
// (primitive_broadphase.hpp). Half the default keeps about half the pairs for a few more
// rebuilds (hanging-1 at 64 x 64, 100 frames: 128k kept pairs against 252k, 130 rebuilds against
// 120): the ccd step at 64 x 64 0.83-0.94x on six shipped cases, 1.01x on crumple-squeeze, and at
// 128 x 128 0.89-0.92x (crumple-squeeze, drop-on-sphere, hanging-1); a quarter cost more again
// (at 64 x 64 0.83-0.99x, crumple-squeeze 1.12x).
inline constexpr double kCcdSkinScale = 0.5;

struct CcdParams {
    double separation = 0.0;  // minimum separation (m), > 0
    int iterations = 4;       // impulse passes before the fail-safe
};

class CcdResponse {
public:
    CcdResponse(const std::vector<Triangle>& triangles, std::uint32_t particles, const CcdParams& params);
    // x1 is changed in place; stats are added to (counts summed, the largest zone maximised).
    void apply(const Positions& x0, Positions& x1, const Eigen::VectorXd& mass, const Eigen::VectorXd& inv_mass,
               CcdStats& stats);

    struct Hit {
        PrimitivePair kind = PrimitivePair::vertex_face;
        std::array<std::uint32_t, 4> ids{};
        double t = 0.0;
    };
    // Every candidate pair the swept check does not prove apart, in canonical order. With
    // `skip_still`, pairs whose four particles have x1 == x0 are left out; with `dirty` (one
    // flag per particle), pairs none of whose particles is flagged are left out (the caller
    // knows them proven apart: their corners did not change since a detection that did so); the
    // caller then also promises that no unflagged particle's x0 or x1 changed since the previous
    // detect call, so the broad phase filters only the pairs with a flagged particle.
    const std::vector<Hit>& detect(const Positions& x0, const Positions& x1, bool skip_still,
                                   const std::vector<std::uint8_t>* dirty = nullptr);

private:
    void impulse(const Hit& h, const Positions& x0, Positions& x1, const Eigen::VectorXd& inv_mass) const;
    // Fills m_by_zone with (root << 32 | particle) of every particle in a zone, sorted: each zone's
    // members contiguous.
    void group_by_zone(std::uint32_t n);
    // The call ended on a detection that found nothing, on the call's output: the next call may
    // start from that detection's motion (the certificates keep its x0 and x1).
    void keep_proven();

    CcdParams m_params;
    PrimitiveBroadphase m_broadphase;
    ZoneSets m_zones;
    std::vector<Hit> m_hits;
    std::vector<std::uint8_t> m_frozen;       // per particle: its zone is frozen
    std::vector<std::uint8_t> m_in_zone;      // per particle: member of a zone of two or more
    std::vector<std::uint8_t> m_dirty;        // per particle: in a pair of the last detection
    std::vector<std::uint64_t> m_by_zone;     // (root << 32 | particle) of zone members
    std::vector<std::uint32_t> m_members;     // one zone's members
    std::vector<std::uint8_t> m_zone_frozen;  // per root, scratch
    PairCertificates m_certificates;
    // A detection proved every pair of the previous call's output apart (m_proven) and is still
    // the last one (m_proven_at: no detect() call since moved the broad phase's or the
    // certificates' view, whose previous_x0/x1 are then that call's x0 and output); apply() then
    // tests only the pairs of particles moved since.
    bool m_proven = false;
    std::uint64_t m_detections = 0, m_proven_at = 0;
};

}  // namespace fixdec
