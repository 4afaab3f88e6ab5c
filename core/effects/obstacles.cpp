#include "core/effects/obstacles.hpp"

#include <algorithm>

namespace fixdec {

namespace {
// Moves x to `surface` and removes `friction` of the tangential part of the substep motion.
void project_with_friction(Cloth& c, std::uint32_t p, const Vec3& surface, const Vec3& n, double friction)
{
    c.x.col(p) = surface;
    if (friction > 0.0) {
        const Vec3 motion = c.x.col(p) - c.x_start.col(p);
        const Vec3 tangential = motion - motion.dot(n) * n;
        c.x.col(p) -= friction * tangential;
    }
}
}  // namespace

SphereObstacle::SphereObstacle(const EffectSpec& spec, std::string_view name)
    : m_name(name),
      m_centre(spec.center),
      m_velocity(name == "push" ? spec.velocity : Vec3::Zero()),
      m_radius(spec.radius),
      m_friction(spec.friction),
      m_start(spec.start),
      m_stop(spec.stop)
{}

Vec3 SphereObstacle::centre_at(double t) const
{
    const double active = std::clamp(t, m_start, m_stop) - m_start;
    return m_centre + active * m_velocity;
}

void SphereObstacle::positions(StepContext& ctx)
{
    Cloth& c = ctx.cloth;
    const Vec3 centre = centre_at(ctx.t + ctx.h);
    const double reach = m_radius + 0.5 * c.thickness;
    const double reach2 = reach * reach;
    for (std::uint32_t p = 0; p < c.size(); ++p) {
        if (c.inv_mass[p] == 0.0) continue;
        const Vec3 d = c.x.col(p) - centre;
        const double d2 = d.squaredNorm();
        if (!(d2 < reach2)) continue;
        const double len = std::sqrt(d2);
        // A particle exactly at the centre has no outward direction: push it along +y.
        const Vec3 n = len > 1e-12 * reach ? Vec3(d / len) : Vec3(0.0, 1.0, 0.0);
        project_with_friction(c, p, centre + reach * n, n, m_friction);
    }
}

PlaneObstacle::PlaneObstacle(const EffectSpec& spec)
    : m_point(spec.point), m_normal(spec.normal.normalized()), m_friction(spec.friction)
{}

void PlaneObstacle::positions(StepContext& ctx)
{
    Cloth& c = ctx.cloth;
    const double offset = 0.5 * c.thickness;
    for (std::uint32_t p = 0; p < c.size(); ++p) {
        if (c.inv_mass[p] == 0.0) continue;
        const double depth = (c.x.col(p) - m_point).dot(m_normal) - offset;
        if (!(depth < 0.0)) continue;
        project_with_friction(c, p, c.x.col(p) - depth * m_normal, m_normal, m_friction);
    }
}

}  // namespace fixdec
