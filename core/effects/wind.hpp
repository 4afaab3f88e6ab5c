#pragma once
#include "core/effects/effect.hpp"
#include "core/scene/scene.hpp"

#include <array>
#include <cstdint>

namespace fixdec {

// Wind pressure on each triangle along its normal, f = strength * area * (d . n) n, shared by
// the triangle's three particles, modulated by seeded gusts: three sinusoids in time and space
// whose phases and directions come from the scene seed (same seed, same wind).
class Wind final : public Effect {
public:
    Wind(const EffectSpec& spec, std::uint64_t seed);
    std::string_view name() const override { return "wind"; }
    unsigned phases() const override { return kForces; }
    void forces(StepContext& ctx) override;
    double gust(double t, const Vec3& p) const;

private:
    Vec3 m_direction;
    double m_strength, m_turbulence, m_frequency;
    std::array<Vec3, 3> m_wave;
    std::array<double, 3> m_phase;
};

}  // namespace fixdec
