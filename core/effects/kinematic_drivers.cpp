#include "core/effects/kinematic_drivers.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace fixdec {

Pins::Pins(const std::vector<PinSpec>& pins, Cloth& cloth)
{
    for (const auto& p : pins) {
        const auto id = cloth.grid.index(p.i, p.j);
        cloth.inv_mass[id] = 0.0;
        m_pins.push_back({id, cloth.x.col(id), p.path});
    }
}

Vec3 Pins::path_offset(const std::vector<PathKey>& path, double t)
{
    if (path.empty()) return Vec3::Zero();
    if (t <= path.front().t) return path.front().offset;
    for (std::size_t k = 1; k < path.size(); ++k)
        if (t < path[k].t) {
            const double a = (t - path[k - 1].t) / (path[k].t - path[k - 1].t);
            return (1.0 - a) * path[k - 1].offset + a * path[k].offset;
        }
    return path.back().offset;
}

void Pins::kinematics(StepContext& ctx)
{
    for (const auto& p : m_pins) ctx.cloth.x.col(p.particle) = p.rest + path_offset(p.path, ctx.t + ctx.h);
}

std::vector<std::uint32_t> edge_particles(const GridTopology& g, const std::string& edge)
{
    std::vector<std::uint32_t> ids;
    if (edge == "top" || edge == "bottom") {
        const int j = edge == "top" ? 0 : g.ny - 1;
        for (int i = 0; i < g.nx; ++i) ids.push_back(g.index(i, j));
    } else {
        const int i = edge == "left" ? 0 : g.nx - 1;
        for (int j = 0; j < g.ny; ++j) ids.push_back(g.index(i, j));
    }
    return ids;
}

namespace {
Vec3 mean_of(const Positions& x, const std::vector<std::uint32_t>& ids)
{
    Vec3 m = Vec3::Zero();
    for (auto p : ids) m += x.col(p);
    return m / static_cast<double>(ids.size());
}
}  // namespace

Twist::Twist(const EffectSpec& spec, Cloth& cloth)
    : m_particles(edge_particles(cloth.grid, spec.edge)), m_rate(spec.rate), m_start(spec.start), m_stop(spec.stop)
{
    for (auto p : m_particles) {
        cloth.inv_mass[p] = 0.0;
        m_rest.push_back(cloth.x.col(p));
    }
    m_pivot = mean_of(cloth.x, m_particles);
    // The axis points from the edge's midpoint toward the cloth's centroid, which is
    // perpendicular to the edge on a flat rest state.
    std::vector<std::uint32_t> all(cloth.size());
    for (std::uint32_t p = 0; p < cloth.size(); ++p) all[p] = p;
    const Vec3 towards = mean_of(cloth.x, all) - m_pivot;
    m_axis = towards.norm() > 0.0 ? Vec3(towards.normalized()) : Vec3(0.0, 1.0, 0.0);
}

void Twist::kinematics(StepContext& ctx)
{
    const double active = std::clamp(ctx.t + ctx.h, m_start, m_stop) - m_start;
    const Eigen::AngleAxisd rot(m_rate * active, m_axis);
    for (std::size_t k = 0; k < m_particles.size(); ++k)
        ctx.cloth.x.col(m_particles[k]) = m_pivot + rot * (m_rest[k] - m_pivot);
}

Squeeze::Squeeze(const EffectSpec& spec, Cloth& cloth)
    : m_a(edge_particles(cloth.grid, spec.edges.at(0))),
      m_b(edge_particles(cloth.grid, spec.edges.at(1))),
      m_speed(spec.speed),
      m_start(spec.start),
      m_stop(spec.stop)
{
    for (auto p : m_a) {
        cloth.inv_mass[p] = 0.0;
        m_rest_a.push_back(cloth.x.col(p));
    }
    for (auto p : m_b) {
        cloth.inv_mass[p] = 0.0;
        m_rest_b.push_back(cloth.x.col(p));
    }
    const Vec3 gap = mean_of(cloth.x, m_b) - mean_of(cloth.x, m_a);
    const double len = gap.norm();
    m_dir = len > 0.0 ? Vec3(gap / len) : Vec3(1.0, 0.0, 0.0);
    m_max_travel = std::max(0.0, 0.5 * (len - spec.min_gap));
}

void Squeeze::kinematics(StepContext& ctx)
{
    const double active = std::clamp(ctx.t + ctx.h, m_start, m_stop) - m_start;
    const double travel = std::min(m_speed * active, m_max_travel);
    for (std::size_t k = 0; k < m_a.size(); ++k) ctx.cloth.x.col(m_a[k]) = m_rest_a[k] + travel * m_dir;
    for (std::size_t k = 0; k < m_b.size(); ++k) ctx.cloth.x.col(m_b[k]) = m_rest_b[k] - travel * m_dir;
}

}  // namespace fixdec
