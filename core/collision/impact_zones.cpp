#include "core/collision/impact_zones.hpp"

#include <Eigen/Dense>

namespace fixdec {

void ZoneSets::reset(std::uint32_t n)
{
    m_parent.resize(n);
    m_rank.assign(n, 0);
    for (std::uint32_t p = 0; p < n; ++p) m_parent[p] = p;
}

std::uint32_t ZoneSets::find(std::uint32_t p)
{
    while (m_parent[p] != p) {
        m_parent[p] = m_parent[m_parent[p]];
        p = m_parent[p];
    }
    return p;
}

bool ZoneSets::unite(std::uint32_t a, std::uint32_t b)
{
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (m_rank[a] < m_rank[b]) std::swap(a, b);
    m_parent[b] = a;
    if (m_rank[a] == m_rank[b]) ++m_rank[a];
    return true;
}

void rigidify_zone(const Positions& x0, Positions& x1, const Eigen::VectorXd& mass,
                   std::span<const std::uint32_t> members)
{
    if (members.empty()) return;
    double m_total = 0.0;
    Vec3 c = Vec3::Zero(), p = Vec3::Zero();
    for (const std::uint32_t i : members) {
        m_total += mass[i];
        c += mass[i] * x0.col(i);
        p += mass[i] * (x1.col(i) - x0.col(i));
    }
    if (!(m_total > 0.0)) return;
    c /= m_total;
    const Vec3 u_lin = p / m_total;
    Vec3 l = Vec3::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (const std::uint32_t i : members) {
        const Vec3 r = x0.col(i) - c;
        l += mass[i] * r.cross(x1.col(i) - x0.col(i));
        inertia += mass[i] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    // The inertia tensor is symmetric positive semi-definite; its null space (a collinear zone's
    // line, or everything for coincident particles) carries no angular momentum, so the
    // pseudo-inverse gives the momentum-preserving spin.
    Vec3 w = Vec3::Zero();
    const double tr = inertia.trace();
    if (tr > 0.0 && std::isfinite(tr)) {
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(inertia);
        const Vec3 ev = es.eigenvalues();
        const Eigen::Matrix3d q = es.eigenvectors();
        for (int k = 0; k < 3; ++k)
            if (ev[k] > 1e-12 * tr) w += (q.col(k).dot(l) / ev[k]) * q.col(k);
    }
    if (!w.allFinite()) w.setZero();
    for (const std::uint32_t i : members) x1.col(i) = x0.col(i) + u_lin + w.cross(x0.col(i) - c);
}

}  // namespace fixdec
