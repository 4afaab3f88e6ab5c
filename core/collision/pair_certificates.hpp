// Certificates that a candidate pair of a primitive broad phase (primitive_broadphase.hpp) is
// still farther apart than a threshold, kept from one call to the next so the pair is not tested
// again while its particles have not moved enough to matter.
//
// A certificate is a slack: when the pair was tested, its distance exceeded the threshold by at
// least `slack` (a certified bound). Every call adds to each particle's travel the larger of how
// far its x0 and its x1 moved since the previous call (rounded up). Every point of a primitive is
// a fixed convex combination of its corners, so while the travel of a pair's four particles since
// the certificate stays below the slack, each primitive moved by less than its corners' travel at
// every t and the pair is still farther apart than the threshold. The data is kept per pair of
// the broad phase's kept list; when the broad phase rebuilt that list, the certificates of the
// pairs it kept again are carried over (both lists in canonical order, merged; a list out of
// order starts every certificate over). Certificates and travel start over after 4096 calls
// (which bounds the rounding of the travel sums by 2e-12 of the sum, the allowance `holds` takes
// off).
//
// Distances do not change under a common translation, so a call may take one vector c_e off
// every particle's motion of each end e (x0, x1) before measuring it: with C_e the sum of those
// vectors since the certificate, the pair now is the certified configuration moved by C_e (no
// change of distance) plus per-corner displacements of at most the travel, and at every t of a
// call the common part (1 - t) C_0 + t C_1 is again one translation. Any c is sound; update
// takes the mean motion of each end when that makes the call's summed travel smaller (a cloth
// falling, swinging or carried by wind), and none otherwise (a few particles moved by impulses).
//
// Each slot also keeps the plane that proved its pair (axis(); set() replaces it): a hint only,
// which the ccd response re-checks on every new motion with plane_slack (swept_ccd.hpp) before it
// trusts it, so it needs no travel and no rounding argument of its own.
#pragma once

#include "core/collision/primitive_broadphase.hpp"
#include "core/collision/swept_ccd.hpp"
#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace fixdec {

class PairCertificates {
public:
    explicit PairCertificates(std::uint32_t particles);
    // After broadphase.find(x0, x1, ...): starts over if it rebuilt, else adds the motion since
    // the previous call to the travel.
    void update(const PrimitiveBroadphase& broadphase, const Positions& x0, const Positions& x1);
    // The travel sum of a pair's four particles.
    double travel(const std::array<std::uint32_t, 4>& ids) const
    {
        return m_travel[ids[0]] + m_travel[ids[1]] + m_travel[ids[2]] + m_travel[ids[3]];
    }
    // `source`: the pair's index in the broad phase's kept list (vertex_face_source() /
    // edge_edge_source()); `travel`: travel(ids) now.
    bool holds(PrimitivePair kind, std::uint32_t source, double travel) const
    {
        const Slot& s = slot(kind, source);
        return (travel - s.at) + 2e-12 * travel < s.slack;  // a NaN travel holds nothing
    }
    // The pair was tested now: `slack` > 0 certifies it (0 or less: no certificate). `axis`: the
    // plane that proved it (SweptCheck::axis; zero: none), kept for axis() while no later set()
    // replaces it.
    void set(PrimitivePair kind, std::uint32_t source, double slack, double travel, const Vec3& axis = Vec3::Zero())
    {
        Slot& s = slot(kind, source);
        s.slack = slack > 0.0 ? slack : 0.0;
        s.at = travel;
        for (int k = 0; k < 3; ++k) s.axis[k] = static_cast<float>(axis[k]);
    }
    // The x0 and x1 of the last update() (empty before the first).
    const Positions& previous_x0() const { return m_prev0; }
    const Positions& previous_x1() const { return m_prev1; }
    // The plane that last proved the pair apart (zero: none), rounded to float: still a valid
    // plane to try (plane_slack takes any normal as given).
    Vec3 axis(PrimitivePair kind, std::uint32_t source) const
    {
        const Slot& s = slot(kind, source);
        return {s.axis[0], s.axis[1], s.axis[2]};
    }

private:
    struct Slot {
        double slack = 0.0, at = 0.0;
        float axis[3] = {0.0f, 0.0f, 0.0f};
    };
    const Slot& slot(PrimitivePair kind, std::uint32_t source) const
    {
        return kind == PrimitivePair::vertex_face ? m_vf[source] : m_ee[source];
    }
    Slot& slot(PrimitivePair kind, std::uint32_t source)
    {
        return kind == PrimitivePair::vertex_face ? m_vf[source] : m_ee[source];
    }
    std::vector<double> m_travel;
    std::vector<double> m_step_plain, m_step_relative;  // this call's travel per particle, both ways
    Positions m_prev0, m_prev1;
    template <class Pair>
    static void carry_over(std::vector<Pair>& keys, bool& keys_sorted, std::vector<Slot>& slots,
                           const std::vector<Pair>& now, std::vector<Slot>& scratch);
    std::vector<Slot> m_vf, m_ee, m_scratch;
    std::vector<VertexFaceCandidate> m_vf_keys;  // the kept list the slots are for
    std::vector<EdgeEdgeCandidate> m_ee_keys;
    bool m_vf_keys_sorted = true, m_ee_keys_sorted = true;  // strictly ascending (carry_over)
    std::uint64_t m_seen_rebuilds = ~std::uint64_t{0};
    int m_updates = 4096;  // calls since the last start-over (the first call starts over)
};

}  // namespace fixdec
