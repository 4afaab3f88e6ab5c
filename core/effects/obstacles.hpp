#pragma once
#include "core/effects/effect.hpp"
#include "core/scene/scene.hpp"

namespace fixdec {

// Static sphere obstacle. A particle closer than radius + thickness/2 to the centre is projected
// onto that surface; friction removes that fraction of the substep's tangential displacement.
class SphereObstacle final : public Effect {
public:
    explicit SphereObstacle(const EffectSpec& spec, std::string_view name = "sphere");
    std::string_view name() const override { return m_name; }
    unsigned phases() const override { return kPositions; }
    void positions(StepContext& ctx) override;

protected:
    Vec3 centre_at(double t) const;

private:
    std::string_view m_name;
    Vec3 m_centre, m_velocity;
    double m_radius, m_friction, m_start, m_stop;
};

// Half-space obstacle {y : (y - point) . normal >= 0}, same projection and friction rule.
class PlaneObstacle final : public Effect {
public:
    explicit PlaneObstacle(const EffectSpec& spec);
    std::string_view name() const override { return "plane"; }
    unsigned phases() const override { return kPositions; }
    void positions(StepContext& ctx) override;

private:
    Vec3 m_point, m_normal;
    double m_friction;
};

}  // namespace fixdec
