#pragma once
#include "core/effects/effect.hpp"
#include "core/scene/scene.hpp"

#include <vector>

namespace fixdec {

// Elastic springs as XPBD distance constraints (compliance = 1 / stiffness), which stays stable
// for stiff springs at any time step, unlike explicit spring forces. Used for the stretch
// springs (structural stiffness on grid edges, shear stiffness on diagonals) and, as `bending`,
// for the springs two grid steps apart.
class XpbdSprings final : public Effect {
public:
    XpbdSprings(std::string_view name, const std::vector<Spring>& springs,
                const std::vector<double>& stiffness, int iterations);
    std::string_view name() const override { return m_name; }
    unsigned phases() const override { return kPositions; }
    void positions(StepContext& ctx) override;

private:
    std::string_view m_name;
    const std::vector<Spring>& m_springs;
    std::vector<double> m_compliance;
    std::vector<double> m_lambda;
    int m_iterations;
};

} // namespace fixdec
