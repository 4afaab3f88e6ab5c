#pragma once
#include "core/effects/effect.hpp"
#include "core/scene/scene.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace fixdec {

// Provot-style strain limiting (seed Fig. 3 text, reference [9]): every stretch spring longer
// than SL_max = (1 + s) * rest is shortened to 0.999 SL_max (the slack lets
// neighbouring corrections settle), repeated until a whole pass
// finds no spring over the limit or `iterations` passes have run. The pass that finds none is
// the guarantee FixDeC's cull relies on; when the limit cannot be met (both ends driven, or a
// pin pulled away) the engine reports the strain it saw and FixDeC reports bound violations.
// Before the local passes, long-range attachments (Kim, Chentanez and Mueller 2012) clamp each
// free particle to within (1 + s) x its rest geodesic distance of each driven particle: a
// necessary condition of the limit that removes the global sag in one pass, so the local passes
// only clean up (without it a cloth hanging from one corner needs hundreds of passes).
//   provot: Gauss-Seidel, springs in grid order, each correction over-relaxed (omega()) and
//           applied at once (a pass looks only at springs whose particles moved since they were
//           last found within the limit: the same corrections and passes as looking at all,
//           tested against that reference).
//   pbd:    Jacobi, corrections of one pass averaged per particle (order-independent).
class StrainLimit final : public Effect {
public:
    StrainLimit(const EffectSpec& spec, const Cloth& cloth);
    std::string_view name() const override { return "strain_limit"; }
    unsigned phases() const override { return kPositions; }
    void positions(StepContext& ctx) override;
    int last_passes() const { return m_last_passes; }
    // The last call stopped at its pass cap: every pass, the last included, found a spring over
    // the limit, so nothing proves the limit holds.
    bool last_capped() const { return m_last_capped; }
    // The over-relaxation factor of the Gauss-Seidel passes: 1.9, or SOR's best factor for the
    // cloth's grid where that is larger (from 60 x 60; 1.952 at 128 x 128; strain_limit.cpp).
    double omega() const { return m_omega; }
    int take_max_passes() override { return std::exchange(m_max_passes, 0); }
    int take_capped_calls() override { return std::exchange(m_capped_calls, 0); }

private:
    bool gauss_seidel_pass(Cloth& c, bool backward);
    void mark_dirty(std::uint32_t particle);
    void mark_unclear_springs(const Cloth& c);
    bool jacobi_pass(Cloth& c);
    int m_iterations;
    bool m_jacobi;
    double m_omega;
    void attachment_pass(Cloth& c) const;
    // Tethers, particle by particle: free particle m_tethered[t] is held within
    // m_tether_limit[t * A + k] ((1 + s) x rest geodesic distance) of driven particle
    // m_anchors[k], k < A = m_anchors.size(); m_tether_clear as m_clear_sq. A tether moves only
    // its free particle, so the pass can take them particle by particle (each particle's tethers
    // in anchor order): the same corrections as anchor by anchor.
    // Rows are m_tether_stride long (A rounded up to even; padding lanes have a clear square of
    // +inf), so a particle's tethers are checked two at a time.
    static constexpr std::size_t kTetherLanes = 8;  // at most 8 anchors (even)
    std::vector<std::uint32_t> m_anchors, m_tethered;
    std::vector<double> m_tether_limit, m_tether_clear;
    std::size_t m_tether_stride = 0;
    std::vector<double> m_limit;  // SL_max per stretch spring
    // clear_square(m_limit) (strain_limit.cpp): a squared length at or below it is certainly not
    // over the limit, so the first pass's marks are set without roots, as the roots would set them.
    std::vector<double> m_clear_sq;
    // What a Gauss-Seidel pass reads of a spring, in one place: its particles, SL_max and the
    // length a violation is projected to.
    struct LimitSpring {
        std::uint32_t a, b;
        double limit, target;
    };
    std::vector<LimitSpring> m_springs;
    // The springs at each particle as bits of m_dirty to set (m_marks[m_mark_begin[p] ..
    // m_mark_begin[p + 1]], one entry per word), and one bit per spring: may be over the limit
    // (see gauss_seidel_pass).
    struct DirtyMark {
        std::uint32_t word;
        std::uint64_t bits;
    };
    std::vector<std::uint32_t> m_mark_begin;
    std::vector<DirtyMark> m_marks;
    std::vector<std::uint64_t> m_dirty;
    std::vector<double> m_target;  // the length a violating spring is projected to
    Positions m_delta;
    Eigen::VectorXi m_count;
    int m_last_passes = 0;
    int m_max_passes = 0;    // since the last take_max_passes()
    int m_capped_calls = 0;  // since the last take_capped_calls()
    bool m_last_capped = false;
    bool m_tethers_built = false;
};

}  // namespace fixdec
