#include "core/collision/impact_zones.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace fixdec {

namespace {

// The spin w with I w = l on the range of the inertia tensor I (symmetric positive
// semi-definite): its null space (a collinear zone's line, or everything for coincident
// particles) carries no angular momentum, so the pseudo-inverse gives the momentum-preserving
// spin. 0 when I is 0 or not finite.
Vec3 momentum_spin(const Eigen::Matrix3d& inertia, const Vec3& l)
{
    Vec3 w = Vec3::Zero();
    const double tr = inertia.trace();
    if (!(tr > 0.0 && std::isfinite(tr))) return w;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(inertia);
    const Vec3 ev = es.eigenvalues();
    const Eigen::Matrix3d q = es.eigenvectors();
    for (int k = 0; k < 3; ++k)
        if (ev[k] > 1e-12 * tr) w += (q.col(k).dot(l) / ev[k]) * q.col(k);
    return w;
}

}  // namespace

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
    Vec3 w = momentum_spin(inertia, l);
    if (!w.allFinite()) w.setZero();
    for (const std::uint32_t i : members) x1.col(i) = x0.col(i) + u_lin + w.cross(x0.col(i) - c);
}

bool rigidify_kinematic_zone(const Positions& x0, Positions& x1, const Eigen::VectorXd& mass,
                             const Eigen::VectorXd& inv_mass, std::span<const std::uint32_t> members)
{
    // The first kinematic member and the common displacement.
    std::size_t first = members.size();
    for (std::size_t i = 0; i < members.size() && first == members.size(); ++i)
        if (!(inv_mass[members[i]] > 0.0)) first = i;
    if (first == members.size()) return false;
    const Vec3 p = x0.col(members[first]);
    const Vec3 u = x1.col(members[first]) - p;
    if (!u.allFinite()) return false;
    // The kinematic members' spread about p: the axis to the farthest, and whether they are
    // collinear with it (relative 1e-9: a rounding-level miss only moves a target by rounding,
    // and the caller's check judges the result anyway).
    Vec3 axis = Vec3::Zero();
    double far2 = 0.0;
    for (const std::uint32_t i : members)
        if (!(inv_mass[i] > 0.0)) {
            if (!(x1.col(i) - x0.col(i) == u)) return false;
            const Vec3 r = x0.col(i) - p;
            if (r.squaredNorm() > far2) {
                far2 = r.squaredNorm();
                axis = r;
            }
        }
    bool collinear = true;
    if (far2 > 0.0) {
        axis /= std::sqrt(far2);
        for (const std::uint32_t i : members)
            if (!(inv_mass[i] > 0.0)) {
                const Vec3 r = x0.col(i) - p;
                collinear = collinear && r.cross(axis).squaredNorm() <= 1e-18 * far2;
            }
    }
    // Angular momentum and inertia of the free members about p, in the motion relative to u.
    Vec3 l = Vec3::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (const std::uint32_t i : members) {
        if (!(inv_mass[i] > 0.0)) continue;
        const Vec3 r = x0.col(i) - p;
        l += mass[i] * r.cross(x1.col(i) - x0.col(i) - u);
        inertia += mass[i] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    Vec3 w = Vec3::Zero();
    const double tr = inertia.trace();
    if (tr > 0.0 && std::isfinite(tr) && collinear) {
        if (far2 > 0.0) {
            const double ia = axis.dot(inertia * axis);
            if (ia > 1e-12 * tr) w = (axis.dot(l) / ia) * axis;
        } else {
            w = momentum_spin(inertia, l);
        }
    }
    if (!w.allFinite()) w.setZero();
    for (const std::uint32_t i : members)
        if (inv_mass[i] > 0.0) x1.col(i) = x0.col(i) + u + w.cross(x0.col(i) - p);
    return true;
}

}  // namespace fixdec
