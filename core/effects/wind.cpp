#include "core/effects/wind.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace fixdec {

Wind::Wind(const EffectSpec& spec, std::uint64_t seed)
    : m_direction(spec.direction.normalized()),
      m_strength(spec.strength),
      m_turbulence(spec.turbulence),
      m_frequency(spec.frequency)
{
    std::mt19937_64 rng(seed ^ 0x77696e64ull);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
    for (int k = 0; k < 3; ++k) {
        m_wave[k] = Vec3(normal(rng), normal(rng), normal(rng)) * (2.0 + k);
        m_phase[k] = phase(rng);
    }
}

double Wind::gust(double t, const Vec3& p) const
{
    double g = 0.0;
    for (int k = 0; k < 3; ++k)
        g += std::sin(2.0 * std::numbers::pi * m_frequency * (k + 1) * t + m_wave[k].dot(p) + m_phase[k]) / (k + 1);
    return 1.0 + m_turbulence * g / 1.8333333333333333;
}

void Wind::forces(StepContext& ctx)
{
    Cloth& c = ctx.cloth;
    for (const auto& tri : c.triangles) {
        const Vec3 a = c.x.col(tri[0]), b = c.x.col(tri[1]), d = c.x.col(tri[2]);
        const Vec3 cross = (b - a).cross(d - a);  // |cross| = 2 area, direction = normal
        // (area * (dir . n)) n = (dir . cross) cross / (2 |cross|); a degenerate triangle
        // (|cross| = 0) catches no wind.
        const double len = cross.norm();
        if (!(len > 0.0)) continue;
        const Vec3 centroid = (a + b + d) / 3.0;
        const double pressure = m_strength * gust(ctx.t, centroid);
        const Vec3 f = (pressure * m_direction.dot(cross) / (2.0 * len * 3.0)) * cross;
        for (auto p : tri) ctx.accel.col(p) += c.inv_mass[p] * f;
    }
}

}  // namespace fixdec
