#pragma once
#include "core/effects/effect.hpp"
#include "core/scene/scene.hpp"

#include <vector>

namespace fixdec {

// Driven particles start from the initial configuration and have inverse mass 0: the solver never moves them, their position is a
// function of time set in the kinematics phase.

// Pins: grid nodes held at rest position + a piecewise-linear offset path (constant outside
// the path's time range).
class Pins final : public Effect {
public:
    Pins(const std::vector<PinSpec>& pins, Cloth& cloth);
    std::string_view name() const override { return "pins"; }
    unsigned phases() const override { return kKinematics; }
    void kinematics(StepContext& ctx) override;
    static Vec3 path_offset(const std::vector<PathKey>& path, double t);

private:
    struct Pin {
        std::uint32_t particle;
        Vec3 rest;
        std::vector<PathKey> path;
    };
    std::vector<Pin> m_pins;
};

// Grid-edge particle indices: top (j = 0), bottom (j = ny - 1), left (i = 0), right (i = nx - 1).
std::vector<std::uint32_t> edge_particles(const GridTopology& grid, const std::string& edge);

// Twist (wringing): the edge's particles rotate at `rate` about the cloth's centre line, the
// axis through the edge's midpoint perpendicular to the edge in the cloth's rest plane.
class Twist final : public Effect {
public:
    Twist(const EffectSpec& spec, Cloth& cloth);
    std::string_view name() const override { return "twist"; }
    unsigned phases() const override { return kKinematics; }
    void kinematics(StepContext& ctx) override;

private:
    std::vector<std::uint32_t> m_particles;
    std::vector<Vec3> m_rest;
    Vec3 m_pivot, m_axis;
    double m_rate, m_start, m_stop;
};

// Squeeze: two opposite edges move toward each other along the line joining their midpoints
// at `speed` each, until they are `min_gap` apart.
class Squeeze final : public Effect {
public:
    Squeeze(const EffectSpec& spec, Cloth& cloth);
    std::string_view name() const override { return "squeeze"; }
    unsigned phases() const override { return kKinematics; }
    void kinematics(StepContext& ctx) override;

private:
    std::vector<std::uint32_t> m_a, m_b;
    std::vector<Vec3> m_rest_a, m_rest_b;
    Vec3 m_dir;           // unit, from edge a toward edge b
    double m_max_travel;  // per edge
    double m_speed, m_start, m_stop;
};

}  // namespace fixdec
