#include "oracle/continuous/certified_filter.hpp"

#include <cmath>

namespace fixdec::oracle {
namespace {

// See the header for the derivation of these bounds.
constexpr double kRelative = 2e-15;
constexpr double kCubicUnderflow = 1e-240;
constexpr double kQuadraticUnderflow = 1e-300;
constexpr double kRange = 1e75;

// Beyond kRange (or NaN, or infinite) nothing is decided.
bool in_range(const Vec3& p)
{
    return std::abs(p.x()) <= kRange && std::abs(p.y()) <= kRange && std::abs(p.z()) <= kRange;
}

int certain_sign(double value, double err)
{
    if (value > err) return 1;
    if (value < -err) return -1;
    return 0;
}

// A blossom value being accumulated: the computed sum and the permanent (sum of |terms|).
struct Sum {
    double value = 0.0;
    double permanent = 0.0;
};

// Adds det(x, y, z) (x, y, z rounded differences) to s.
void add_det3(const Vec3& x, const Vec3& y, const Vec3& z, Sum& s)
{
    const double p0 = y.y() * z.z(), q0 = y.z() * z.y();
    const double p1 = y.z() * z.x(), q1 = y.x() * z.z();
    const double p2 = y.x() * z.y(), q2 = y.y() * z.x();
    s.value += x.x() * (p0 - q0) + x.y() * (p1 - q1) + x.z() * (p2 - q2);
    s.permanent += std::abs(x.x()) * (std::abs(p0) + std::abs(q0)) +
                   std::abs(x.y()) * (std::abs(p1) + std::abs(q1)) +
                   std::abs(x.z()) * (std::abs(p2) + std::abs(q2));
}

int cubic_sign(const Sum& s) { return certain_sign(s.value, kRelative * s.permanent + 3 * kCubicUnderflow); }

// The four Bernstein coefficient signs (0: uncertain) of f(t) = det(e1(t), e2(t), e3(t)) on
// [0, 1], e_i(t) = (1 - t) e_i[0] + t e_i[1]; the middle two are scaled by 3 (signs unchanged).
struct CubicSigns {
    int b[4];
};

CubicSigns coplanarity_signs(const Vec3 (&e1)[2], const Vec3 (&e2)[2], const Vec3 (&e3)[2])
{
    Sum b0, b1, b2, b3;
    add_det3(e1[0], e2[0], e3[0], b0);
    add_det3(e1[1], e2[0], e3[0], b1);
    add_det3(e1[0], e2[1], e3[0], b1);
    add_det3(e1[0], e2[0], e3[1], b1);
    add_det3(e1[0], e2[1], e3[1], b2);
    add_det3(e1[1], e2[0], e3[1], b2);
    add_det3(e1[1], e2[1], e3[0], b2);
    add_det3(e1[1], e2[1], e3[1], b3);
    return {{cubic_sign(b0), cubic_sign(b1), cubic_sign(b2), cubic_sign(b3)}};
}

bool one_strict_sign(const CubicSigns& s)
{
    return s.b[0] != 0 && s.b[0] == s.b[1] && s.b[0] == s.b[2] && s.b[0] == s.b[3];
}

// f(0) and f(1) certainly of opposite signs: f has a root in (0, 1).
bool certain_root(const CubicSigns& s) { return s.b[0] * s.b[3] < 0; }

// The dropped axis of a coordinate projection in which `normal` is not foreshortened much (any
// choice is correct; a poor one only decides less).
int dominant_axis(const Vec3& normal)
{
    const Vec3 a = normal.cwiseAbs();
    if (a.x() >= a.y() && a.x() >= a.z()) return 0;
    return a.y() >= a.z() ? 1 : 2;
}

// A 2D orientation in the projection that drops axis k.
class Projection {
public:
    explicit Projection(int k) : u_((k + 1) % 3), v_((k + 2) % 3) {}

    // The sign of orient2(q(t), r(t), s(t)) for EVERY t in [0, 1] when its three quadratic
    // Bernstein coefficients certainly share it, else 0. Arrays hold the t = 0 and t = 1 points.
    int sign_throughout(const Vec3 (&q)[2], const Vec3 (&r)[2], const Vec3 (&s)[2]) const
    {
        double x[2][2], y[2][2];
        for (int t = 0; t < 2; ++t) {
            x[t][0] = r[t][u_] - q[t][u_];
            x[t][1] = r[t][v_] - q[t][v_];
            y[t][0] = s[t][u_] - q[t][u_];
            y[t][1] = s[t][v_] - q[t][v_];
        }
        Sum g0, g1, g2;
        add_det2(x[0], y[0], g0);
        add_det2(x[0], y[1], g1);
        add_det2(x[1], y[0], g1);
        add_det2(x[1], y[1], g2);
        const int s0 = quadratic_sign(g0);
        if (s0 == 0 || quadratic_sign(g2) != s0 || quadratic_sign(g1) != s0) return 0;
        return s0;
    }

private:
    static void add_det2(const double (&x)[2], const double (&y)[2], Sum& s)
    {
        const double p = x[0] * y[1], q = x[1] * y[0];
        s.value += p - q;
        s.permanent += std::abs(p) + std::abs(q);
    }
    static int quadratic_sign(const Sum& s)
    {
        return certain_sign(s.value, kRelative * s.permanent + 2 * kQuadraticUnderflow);
    }
    int u_, v_;
};

bool all_in_range(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, const Vec3& f,
                  const Vec3& g, const Vec3& h)
{
    return in_range(a) && in_range(b) && in_range(c) && in_range(d) && in_range(e) && in_range(f) &&
           in_range(g) && in_range(h);
}

} // namespace

FilterVerdict filter_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                 const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1)
{
    if (!all_in_range(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1)) return FilterVerdict::undecided;
    const Vec3 e1[2] = {f1_t0 - f0_t0, f1_t1 - f0_t1};
    const Vec3 e2[2] = {f2_t0 - f0_t0, f2_t1 - f0_t1};
    const Vec3 e3[2] = {v_t0 - f0_t0, v_t1 - f0_t1};
    const CubicSigns f = coplanarity_signs(e1, e2, e3);
    if (one_strict_sign(f)) return FilterVerdict::apart;

    const Projection proj(dominant_axis((e1[0] + e1[1]).cross(e2[0] + e2[1])));
    const Vec3 p[2] = {v_t0, v_t1}, a[2] = {f0_t0, f0_t1}, b[2] = {f1_t0, f1_t1}, c[2] = {f2_t0, f2_t1};
    const int s_ab = proj.sign_throughout(a, b, p);
    const int s_bc = proj.sign_throughout(b, c, p);
    const int s_ca = proj.sign_throughout(c, a, p);
    // Strictly inside the projected triangle throughout (the three signs agree; their sum is the
    // triangle's own orientation, so it is non-degenerate) and a certain coplanarity root.
    if (s_ab != 0 && s_ab == s_bc && s_ab == s_ca) return certain_root(f) ? FilterVerdict::collides
                                                                           : FilterVerdict::undecided;
    // Strictly beyond one edge's line, on the side away from the triangle, throughout.
    if (s_ab != 0 || s_bc != 0 || s_ca != 0) {
        const int s_abc = proj.sign_throughout(a, b, c);
        if (s_abc != 0 && (s_ab == -s_abc || s_bc == -s_abc || s_ca == -s_abc)) return FilterVerdict::apart;
    }
    return FilterVerdict::undecided;
}

FilterVerdict filter_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                               const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    if (!all_in_range(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1))
        return FilterVerdict::undecided;
    const Vec3 da[2] = {ea1_t0 - ea0_t0, ea1_t1 - ea0_t1};
    const Vec3 db[2] = {eb1_t0 - eb0_t0, eb1_t1 - eb0_t1};
    const Vec3 e[2] = {eb0_t0 - ea0_t0, eb0_t1 - ea0_t1};
    const CubicSigns f = coplanarity_signs(da, db, e);
    if (one_strict_sign(f)) return FilterVerdict::apart;

    const Projection proj(dominant_axis((da[0] + da[1]).cross(db[0] + db[1])));
    const Vec3 a0[2] = {ea0_t0, ea0_t1}, a1[2] = {ea1_t0, ea1_t1};
    const Vec3 b0[2] = {eb0_t0, eb0_t1}, b1[2] = {eb1_t0, eb1_t1};
    const int s_a0 = proj.sign_throughout(b0, b1, a0);
    const int s_a1 = proj.sign_throughout(b0, b1, a1);
    // Edge a strictly on one side of b's line throughout.
    if (s_a0 != 0 && s_a0 == s_a1) return FilterVerdict::apart;
    const int s_b0 = proj.sign_throughout(a0, a1, b0);
    const int s_b1 = proj.sign_throughout(a0, a1, b1);
    if (s_b0 != 0 && s_b0 == s_b1) return FilterVerdict::apart;
    // The projected segments strictly cross throughout (so they are not parallel) and a certain
    // coplanarity root.
    if (s_a0 * s_a1 < 0 && s_b0 * s_b1 < 0 && certain_root(f)) return FilterVerdict::collides;
    return FilterVerdict::undecided;
}

} // namespace fixdec::oracle
