#include "core/collision/swept_ccd.hpp"

#include <algorithm>
#include <cmath>

namespace fixdec {

namespace {

// NaN goes to 0, so weights stay finite whatever the input.
double clamp01(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }

// Closest point of segment ab to p: parameter along ab.
double segment_param(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab = b - a;
    const double l2 = ab.squaredNorm();
    if (!(l2 > 0.0)) return 0.0;
    return clamp01((p - a).dot(ab) / l2);
}

// Barycentric weights (alpha, beta, gamma) of the point of triangle abc closest to p (Ericson,
// Real-Time Collision Detection 5.1.5); a triangle whose face region cannot be computed (zero
// area) is reduced to its closest edge.
std::array<double, 3> triangle_weights(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
    const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    const double sum = va + vb + vc;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0) {
        const double v = clamp01(d1 / (d1 - d3));
        return {1.0 - v, v, 0.0};
    }
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0) {
        const double w = clamp01(d2 / (d2 - d6));
        return {1.0 - w, 0.0, w};
    }
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0) {
        const double w = clamp01((d4 - d3) / ((d4 - d3) + (d5 - d6)));
        return {0.0, 1.0 - w, w};
    }
    if (sum > 0.0 && va >= 0.0 && vb >= 0.0 && vc >= 0.0) {
        const double v = vb / sum, w = vc / sum;
        if (std::isfinite(v) && std::isfinite(w)) return {1.0 - v - w, v, w};
    }
    // Degenerate (or a rounding corner case): the closest of the three edges.
    std::array<double, 3> best{1.0, 0.0, 0.0};
    double best_d = (p - a).squaredNorm();
    const auto edge = [&](int i, int j, const Vec3& u, const Vec3& v) {
        const double s = segment_param(p, u, v);
        const double d = (p - (u + s * (v - u))).squaredNorm();
        if (d < best_d) {
            best_d = d;
            best = {0.0, 0.0, 0.0};
            best[static_cast<std::size_t>(i)] = 1.0 - s;
            best[static_cast<std::size_t>(j)] = s;
        }
    };
    edge(0, 1, a, b);
    edge(0, 2, a, c);
    edge(1, 2, b, c);
    return best;
}

// Parameters (s, t) of the closest points of segments p1q1 and p2q2 (Ericson 5.1.9), with
// zero-length and parallel segments handled.
std::array<double, 2> segment_params(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2)
{
    const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    if (!(a > 0.0) && !(e > 0.0)) return {0.0, 0.0};
    if (!(a > 0.0)) return {0.0, clamp01(f / e)};
    const double c = d1.dot(r);
    if (!(e > 0.0)) return {clamp01(-c / a), 0.0};
    const double b = d1.dot(d2);
    const double denom = a * e - b * b;
    double s = denom > 0.0 ? clamp01((b * f - c * e) / denom) : 0.0;
    double t = (b * s + f) / e;
    if (!(t >= 0.0)) {
        t = 0.0;
        s = clamp01(-c / a);
    } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
    }
    return {s, clamp01(t)};
}

constexpr double kU = 0x1p-53;

// Rounding of the moving-axis test: each corner difference x_i - x_k at ta or tb is within
// 2 * 10 u M + u 2 M = 22 u M of exact per coordinate; a dot product with n adds 3 u (2 M) |n|_1
// plus the error of n's own rounding (n is used as computed: any n gives a valid plane); c1's
// sum and halving add u |c1| <= 2 u M |n|_1. So 40 u M max(|na|_1, |nb|_1) + 1e-300 bounds the
// error of each computed coefficient, the bound used by the fixed axes.
// Apart: returns a certified lower bound on the distance over the interval (> s); not proven: 0.
// An end of an interval: the closest-point difference and distance there.
struct End {
    Vec3 d;
    double dist;
};
End end_of(const ClosestPoints& c) { return {c.d, c.dist}; }

// ca, cb: the closest points of pa and pb.
double moving_axis_apart(std::size_t na, const PairCorners& pa, const PairCorners& pb, const End& ca, const End& cb,
                         double m, double s)
{
    if (!(ca.dist > 0.0) || !(cb.dist > 0.0)) return 0.0;
    const Vec3 n0 = ca.d / ca.dist, n1 = cb.d / cb.dist;
    if (!n0.allFinite() || !n1.allFinite()) return 0.0;
    const double norm = std::max(n0.norm(), n1.norm()) * (1.0 + 1e-14);
    const double l1 = std::max(n0.cwiseAbs().sum(), n1.cwiseAbs().sum());
    const double err = 40.0 * kU * m * l1 * (1.0 + 1e-12) + 1e-300;
    const double need = s * norm + err;
    double least = 1e300;
    for (std::size_t i = 0; i < na; ++i)
        for (std::size_t k = na; k < 4; ++k) {
            const Vec3 ra = pa[i] - pa[k], rb = pb[i] - pb[k];
            const double c0 = n0.dot(ra), c2 = n1.dot(rb);
            const double c1 = 0.5 * (n0.dot(rb) + n1.dot(ra));
            const double c = std::min({c0, c1, c2});
            if (!(c > need)) return 0.0;
            least = std::min(least, c);
        }
    // Every plane n(t).x = const separates by at least (least - err) / |n(t)|, |n(t)| <= norm.
    return (least - err) / norm * (1.0 - 1e-14);
}

// The slack of a distance bound `dist` (> sep, both certified or exact) against sep, rounded
// down: the subtraction's rounding is taken off.
double slack_of(double dist, double sep)
{
    const double d = dist - sep;
    return d > 0.0 ? d - 4.0 * kU * (dist + sep) : 0.0;
}

// A fixed plane n.x = const between the hulls of the corners at an interval's two ends (pa, pb;
// the first na corners the first primitive's, translated as in swept_check, extent m): the
// whether it proves the pair farther than s apart over the interval, and then in `bound` a
// certified lower bound on the distance (min over the first primitive's corners of n.x less max
// over the second's, less the rounding bound 40 u M |n|_1, divided by |n| rounded up). The fixed
// axes of swept_check and plane_slack.
bool fixed_plane_apart(std::size_t na, const PairCorners& pa, const PairCorners& pb, const Vec3& n, double m, double s,
                       double& bound)
{
    double min_a = 1e300, max_b = -1e300;
    for (std::size_t k = 0; k < 4; ++k) {
        const double ea = n.dot(pa[k]), eb = n.dot(pb[k]);
        if (k < na)
            min_a = std::min({min_a, ea, eb});
        else
            max_b = std::max({max_b, ea, eb});
    }
    const double gap = min_a - max_b;
    const double err = 40.0 * kU * m * n.cwiseAbs().sum() * (1.0 + 1e-12) + 1e-300;
    const double nn = n.norm() * (1.0 + 1e-14);
    if (!(gap - err > s * nn)) return false;
    bound = (gap - err) / nn * (1.0 - 1e-14);
    return true;
}

// An interval and the closest points at its ends when already computed (a parent's middle is
// its children's end: the same corner positions, the same numbers).
struct Node {
    double ta, tb;
    int depth;
    bool has_a, has_b;
    End ca, cb;  // valid when has_a / has_b
};

}  // namespace

ClosestPoints closest_points(PrimitivePair kind, const PairCorners& x)
{
    ClosestPoints r;
    if (kind == PrimitivePair::vertex_face) {
        const auto b = triangle_weights(x[0], x[1], x[2], x[3]);
        r.w = {1.0, -b[0], -b[1], -b[2]};
    } else {
        const auto st = segment_params(x[0], x[1], x[2], x[3]);
        r.w = {1.0 - st[0], st[0], -(1.0 - st[1]), -st[1]};
    }
    for (int k = 0; k < 4; ++k) r.d += r.w[static_cast<std::size_t>(k)] * x[static_cast<std::size_t>(k)];
    r.dist = r.d.norm();
    if (!std::isfinite(r.dist)) {
        r.d.setZero();
        r.dist = 0.0;
    }
    return r;
}

namespace {
// The corners translated by the first corner's t = 0 position (error of each difference <= u of
// its magnitude) and their extent m, the largest translated coordinate; false when a corner is
// NaN or Inf or the extent is over 1e150 (no proof is tried then).
bool translate_corners(const PairCorners& x0, const PairCorners& x1, PairCorners& a, PairCorners& b, double& m)
{
    for (std::size_t k = 0; k < 4; ++k)
        if (!x0[k].allFinite() || !x1[k].allFinite()) return false;
    m = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
        a[k] = x0[k] - x0[0];
        b[k] = x1[k] - x0[0];
        m = std::max({m, a[k].cwiseAbs().maxCoeff(), b[k].cwiseAbs().maxCoeff()});
    }
    return m <= 1e150;
}
}  // namespace

double plane_slack(PrimitivePair kind, const PairCorners& x0, const PairCorners& x1, double sep, const Vec3& axis)
{
    // The same translation, extent and bound as swept_check's fixed axes (n as given).
    const double n1 = axis.cwiseAbs().sum();
    if (!(n1 > 0.0) || !std::isfinite(n1) || !(sep >= 0.0) || !std::isfinite(sep)) return 0.0;
    PairCorners a, b;
    double m = 0.0;
    if (!translate_corners(x0, x1, a, b, m)) return 0.0;
    double bound = 0.0;
    const std::size_t na = kind == PrimitivePair::vertex_face ? 1 : 2;
    return fixed_plane_apart(na, a, b, axis, m, sep, bound) ? slack_of(bound, sep) : 0.0;
}

double swept_separation(PrimitivePair kind, const PairCorners& x0, double sep)
{
    PairCorners a;
    for (std::size_t k = 0; k < 4; ++k) a[k] = x0[k] - x0[0];
    return std::min(sep, 0.5 * closest_points(kind, a).dist);
}

SweptCheck swept_check(PrimitivePair kind, const PairCorners& x0, const PairCorners& x1, double sep)
{
    SweptCheck out;
    out.close = true;
    PairCorners a, b;
    double m = 0.0;
    // NaN, Inf or huge corners, or no valid separation: "close".
    if (!translate_corners(x0, x1, a, b, m) || !(sep >= 0.0) || !std::isfinite(sep)) return out;
    // The separation min(sep, dist0 / 2) is computed only when a first interval is not proven
    // farther than sep apart (most pairs are proven at once; an interval proven with the larger
    // value is proven with the smaller one).
    double s = sep;
    bool s_final = false;
    const std::size_t na = kind == PrimitivePair::vertex_face ? 1 : 2;  // corners of the first primitive

    // First the coordinate axes over the whole motion: the hulls' boxes more than sep apart on
    // one axis (exact projections; the translation's error is in the bound). Most candidates of
    // a broad phase are neighbours one ring away, which this proves without closest points.
    {
        const double err = 40.0 * kU * m * (1.0 + 1e-12) + 1e-300;
        for (int ax = 0; ax < 3; ++ax) {
            double lo_a = 1e300, hi_a = -1e300, lo_b = 1e300, hi_b = -1e300;
            for (std::size_t k = 0; k < 4; ++k) {
                const double e0 = a[k][ax], e1 = b[k][ax];
                if (k < na) {
                    lo_a = std::min({lo_a, e0, e1});
                    hi_a = std::max({hi_a, e0, e1});
                } else {
                    lo_b = std::min({lo_b, e0, e1});
                    hi_b = std::max({hi_b, e0, e1});
                }
            }
            const double gap = std::max(lo_a - hi_b, lo_b - hi_a) - err;
            if (gap > sep * (1.0 + 1e-14)) {
                out.close = false;
                out.nodes = 1;
                out.slack = slack_of(gap * (1.0 - 1e-14), sep);
                out.axis[ax] = lo_a - hi_b >= lo_b - hi_a ? 1.0 : -1.0;
                return out;
            }
        }
    }

    Node stack[2 * kSweptMaxDepth + 2];
    int top = 0;
    stack[top++] = {0.0, 1.0, 0, false, false, {Vec3::Zero(), 0.0}, {Vec3::Zero(), 0.0}};
    PairCorners pa, pb, pm;
    while (top > 0) {
        Node nd = stack[--top];
        if (++out.nodes > kSweptNodeBudget) {
            out.t = nd.ta;
            return out;
        }
        const double tm = 0.5 * (nd.ta + nd.tb);
        for (std::size_t k = 0; k < 4; ++k) {
            const Vec3 dk = b[k] - a[k];
            pa[k] = a[k] + nd.ta * dk;
            pb[k] = a[k] + nd.tb * dk;
            pm[k] = a[k] + tm * dk;
        }
        // Candidate axes, oriented from the second primitive towards the first.
        Vec3 axes[2];
        int n_axes = 0;
        const ClosestPoints cp = closest_points(kind, pm);
        if (cp.dist > 0.0) axes[n_axes++] = cp.d;
        Vec3 nrm = kind == PrimitivePair::vertex_face ? Vec3((pm[2] - pm[1]).cross(pm[3] - pm[1]))
                                                      : Vec3((pm[1] - pm[0]).cross(pm[3] - pm[2]));
        if (nrm.allFinite() && nrm.squaredNorm() > 0.0) {
            if (nrm.dot(cp.d) < 0.0) nrm = -nrm;
            axes[n_axes++] = nrm;
        }
        bool apart = false;
        double bound = 0.0;         // apart: a certified lower bound on the distance over the interval
        Vec3 proof = Vec3::Zero();  // apart by a fixed axis: that axis
        for (int q = 0; q < n_axes && !apart; ++q) {
            const double scale = axes[q].cwiseAbs().maxCoeff();
            if (!(scale > 0.0) || !std::isfinite(scale)) continue;
            const Vec3 n = axes[q] / scale;  // |n|_inf = 1 up to rounding
            apart = fixed_plane_apart(na, pa, pb, n, m, s, bound);
            if (apart) proof = n;
        }
        // The moving axis: the closest-point directions at ta and tb, interpolated linearly
        // (n(t) = (1 - s) na + s nb). For each pair of corners (i of the first primitive, k of
        // the second) g(s) = n(s).(x_i(s) - x_k(s)) is a quadratic in s whose Bernstein
        // coefficients on [ta, tb] are c0 = na.r_a, c1 = (na.r_b + nb.r_a) / 2, c2 = nb.r_b
        // (r = x_i - x_k), and g >= min(c0, c1, c2). When every g is above s |n(t)| (|n(t)| <=
        // max(|na|, |nb|) by convexity) the plane n(t).x = const separates the primitives by
        // more than s at every t of the interval. A shearing or rotating pair (the normal turns
        // during the interval, a sliver much longer than its distance) is proven here without
        // the subdivision the fixed axes need: for a rigid motion c1 = c0 to first order.
        if (!apart) {
            if (!nd.has_a) nd.ca = end_of(closest_points(kind, pa));
            if (!nd.has_b) nd.cb = end_of(closest_points(kind, pb));
            nd.has_a = nd.has_b = true;
            bound = moving_axis_apart(na, pa, pb, nd.ca, nd.cb, m, s);
            apart = bound > 0.0;
        }
        if (apart) {
            // One plane for the whole motion at the full separation: the certificate.
            if (nd.depth == 0 && s == sep) {
                out.slack = slack_of(bound, sep);
                out.axis = proof;  // zero when the moving axis proved it (no fixed plane to keep)
            }
            continue;
        }
        if (!s_final) {
            s_final = true;
            s = swept_separation(kind, a, sep);
            if (s < sep) {
                stack[top++] = nd;  // the same interval again, with the smaller separation
                continue;
            }
        }
        if (nd.depth >= kSweptMaxDepth) {
            out.t = nd.ta;
            return out;
        }
        // Earliest half on top of the stack.
        stack[top++] = {tm, nd.tb, nd.depth + 1, true, nd.has_b, end_of(cp), nd.cb};
        stack[top++] = {nd.ta, tm, nd.depth + 1, nd.has_a, true, nd.ca, end_of(cp)};
    }
    out.close = false;
    return out;
}

}  // namespace fixdec
