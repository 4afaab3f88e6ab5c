#pragma once
#include "core/effects/effect.hpp"
#include "core/scene/scene.hpp"

namespace fixdec {

// Uniform gravitational acceleration on every free particle.
class Gravity final : public Effect {
public:
    explicit Gravity(const EffectSpec& spec) : m_g(spec.g) {}
    std::string_view name() const override { return "gravity"; }
    unsigned phases() const override { return kForces; }
    void forces(StepContext& ctx) override { ctx.accel.colwise() += m_g; }

private:
    Vec3 m_g;
};

// Linear velocity damping a -= c v (c in 1/s).
class Damping final : public Effect {
public:
    explicit Damping(const EffectSpec& spec) : m_c(spec.coefficient) {}
    std::string_view name() const override { return "damping"; }
    unsigned phases() const override { return kForces; }
    void forces(StepContext& ctx) override { ctx.accel -= m_c * ctx.cloth.v; }

private:
    double m_c;
};

}  // namespace fixdec
