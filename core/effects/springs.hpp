#pragma once
#include "core/effects/effect.hpp"
#include "core/scene/scene.hpp"

#include <cstdint>
#include <vector>

namespace fixdec {

// Elastic springs as XPBD distance constraints (compliance = 1 / stiffness), which stays stable
// for stiff springs at any time step, unlike explicit spring forces. Used for the stretch
// springs (structural stiffness on grid edges, shear stiffness on diagonals) and, as `bending`,
// for the springs two grid steps apart.
//
// Sweep order. The springs are projected Gauss-Seidel style, one after another, in colour
// classes: a greedy edge colouring (springs in their cloth order, each given the first class
// in which neither endpoint appears yet) puts springs that share no particle in one class, and
// the sweep runs class after class, each in cloth order. Consecutive projections then do not
// read what the previous one wrote, so they overlap in the processor instead of waiting on one
// another (in cloth order each spring shares a particle with the one before it). On a grid this
// is the red-black ordering of the structural, shear and bending springs (8 classes for stretch
// springs); it converges like the cloth order (tests/core/effects/springs_test.cpp compares the
// two) and is as deterministic. Inside a class two springs at a time are projected in SSE2
// lanes, each lane computing exactly what the scalar projection computes (no fused operations),
// so the result does not depend on which lane a spring lands in; where the processor has AVX,
// four springs at a time, the same way.
class XpbdSprings final : public Effect {
public:
    XpbdSprings(std::string_view name, const std::vector<Spring>& springs, const std::vector<double>& stiffness,
                int iterations);
    std::string_view name() const override { return m_name; }
    unsigned phases() const override { return kPositions; }
    void positions(StepContext& ctx) override;

    // The sweep order: indices into the spring list, class after class.
    const std::vector<std::uint32_t>& sweep_order() const { return m_order; }
    // Sweep positions where each colour class begins (one more entry: the end). Springs in one
    // class share no particle, except in the 64th class, which takes every spring left over if
    // 63 classes are not enough (no cloth grid needs more than 8).
    const std::vector<std::uint32_t>& class_begin() const { return m_class_begin; }
    // Four springs per step in AVX lanes (the default where the processor has AVX) instead of
    // two in SSE2 lanes: the same arithmetic per lane, so the same result to the bit. Turning it
    // on where the processor lacks AVX leaves it off. For the tests.
    void use_avx(bool on);
    bool uses_avx() const { return m_avx; }

private:
    struct Projection {
        std::uint32_t a, b;
        double rest, compliance;
    };
    std::string_view m_name;
    std::vector<std::uint32_t> m_order;
    std::vector<Projection> m_sweep;  // springs in sweep order (stiff ones only)
    std::vector<double> m_lambda;
    std::vector<std::uint32_t> m_class_begin;
    int m_iterations;
    bool m_avx = false;  // four springs per step (AVX) where the processor has it
};

}  // namespace fixdec
