#include "oracle/continuous/separation_filter.hpp"

#include "oracle/continuous/rational_point.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

namespace fixdec::oracle {
namespace {

// Sign of (b - a) . u when certain, else 0. Rounding: each of the 3 subtractions, 3 products and
// 2 additions adds a relative error of at most 2^-53, so
// |fl(s) - s| <= 8 * 2^-53 * (1 + small) * sum_k (|a_k| + |b_k|) |u_k| < 1e-15 * that sum; the
// absolute 1e-290 covers underflow. Overflow cannot happen (see in_range).
int certain_sign(const Vec3& a, const Vec3& b, const Vec3& u)
{
    const double s = (b.x() - a.x()) * u.x() + (b.y() - a.y()) * u.y() + (b.z() - a.z()) * u.z();
    const double scale = (std::abs(a.x()) + std::abs(b.x())) * std::abs(u.x()) +
                         (std::abs(a.y()) + std::abs(b.y())) * std::abs(u.y()) +
                         (std::abs(a.z()) + std::abs(b.z())) * std::abs(u.z());
    const double err = 1e-15 * scale + 1e-290;
    if (s > err) return 1;
    if (s < -err) return -1;
    return 0;
}

// The filter only runs on coordinates of magnitude <= 1e75: its axes are cubic in the
// coordinates and the dot products quartic, so nothing can overflow (no FE_OVERFLOW either).
bool in_range(std::span<const Vec3> points)
{
    for (const auto& p : points)
        for (int k = 0; k < 3; ++k)
            if (!(std::abs(p[k]) <= 1e75)) return false;  // NaN fails too
    return true;
}

// Every point of B is strictly on one side of every point of A along u, at t = 0 and t = 1.
bool separated_along(std::span<const Vec3> a0, std::span<const Vec3> a1, std::span<const Vec3> b0,
                     std::span<const Vec3> b1, const Vec3& u)
{
    if (u.isZero(0.0)) return false;
    int side = 0;
    for (int time = 0; time < 2; ++time) {
        const auto& A = time == 0 ? a0 : a1;
        const auto& B = time == 0 ? b0 : b1;
        for (const auto& a : A)
            for (const auto& b : B) {
                const int s = certain_sign(a, b, u);
                if (s == 0 || (side != 0 && s != side)) return false;
                side = s;
            }
    }
    return true;
}

// The guessed axes, by index: vertex-face, for the face at t = 0 (0-3) then at t = 1 (4-7), its
// normal and its three in-plane edge normals, and (8) the vertex's offset from the face's
// centroid at t = 0; edge-edge, for the edges at t = 0 (0-5) then at t = 1 (6-11), their common
// normal, each edge's in-plane normal, the two directions and the offset of the midpoints.
Vec3 vertex_face_axis(int k, const Vec3& v_t0, const std::array<Vec3, 3>& t0, const std::array<Vec3, 3>& t1)
{
    if (k == 8) return v_t0 - (t0[0] + t0[1] + t0[2]) / 3.0;
    const std::array<Vec3, 3>& f = k < 4 ? t0 : t1;
    const Vec3 n = (f[1] - f[0]).cross(f[2] - f[0]);
    switch (k % 4) {
    case 0: return n;
    case 1: return n.cross(f[1] - f[0]);
    case 2: return n.cross(f[2] - f[1]);
    default: return n.cross(f[0] - f[2]);
    }
}

Vec3 edge_edge_axis(int k, const std::array<Vec3, 2>& a0, const std::array<Vec3, 2>& a1, const std::array<Vec3, 2>& b0,
                    const std::array<Vec3, 2>& b1)
{
    const auto& A = k < 6 ? a0 : a1;
    const auto& B = k < 6 ? b0 : b1;
    const Vec3 da = A[1] - A[0], db = B[1] - B[0];
    switch (k % 6) {
    case 0: return da.cross(db);
    case 1: return da.cross(da.cross(db));
    case 2: return db.cross(da.cross(db));
    case 3: return da;
    case 4: return db;
    default: return (B[0] + B[1] - A[0] - A[1]) / 2.0;
    }
}

// The first axis that separates, the hinted one `first` tried before the others; -1: none.
template <class Axis>
int first_separating(int count, int first, const Axis& separates)
{
    if (first >= 0 && first < count && separates(first)) return first;
    for (int k = 0; k < count; ++k)
        if (k != first && separates(k)) return k;
    return -1;
}

// The certified least gap between A and B along u / |u| (B on one side of A, the same for every
// pair), or 0. Per pair, side * fl(s) - err bounds side * s from below (certain_sign's err with
// room for the rounding of that subtraction, at most 2^-53 * |fl(s)| <= 2^-53 * scale * (1 +
// small)): err' = 1.5e-15 * scale + 1e-290. |u| <= sqrt(fl(u . u)) * (1 + 1e-15) (relative
// errors: 3 * 2^-53 in the dot product, half of it and 2^-53 more in the square root), for
// max_k |u_k| in [1e-100, 1e100] (no overflow; an underflowing square is below 1e-200 of the
// largest). The quotient's and the final product's roundings (2^-53 each) are covered by the
// factor 1 - 1e-15; a result below 1e-290 (near underflow) is dropped.
double gap_along(std::span<const Vec3> a, std::span<const Vec3> b, const Vec3& u)
{
    const double umax = u.cwiseAbs().maxCoeff();
    if (!(umax >= 1e-100 && umax <= 1e100)) return 0.0;
    int side = 0;
    double least = std::numeric_limits<double>::infinity();
    for (const auto& p : a)
        for (const auto& q : b) {
            const double s = (q.x() - p.x()) * u.x() + (q.y() - p.y()) * u.y() + (q.z() - p.z()) * u.z();
            const double scale = (std::abs(p.x()) + std::abs(q.x())) * std::abs(u.x()) +
                                 (std::abs(p.y()) + std::abs(q.y())) * std::abs(u.y()) +
                                 (std::abs(p.z()) + std::abs(q.z())) * std::abs(u.z());
            const int sign = s > 0.0 ? 1 : -1;
            if (side != 0 && sign != side) return 0.0;
            side = sign;
            const double lower = std::abs(s) - (1.5e-15 * scale + 1e-290);
            if (!(lower > 0.0)) return 0.0;
            least = std::min(least, lower);
        }
    const double norm = std::sqrt(u.squaredNorm()) * (1.0 + 1e-15);
    const double gap = least / norm * (1.0 - 1e-15);
    return gap >= 1e-290 ? gap : 0.0;
}

}  // namespace

double separation_margin_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                     const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1,
                                     int axis)
{
    const std::array<Vec3, 1> p1{v_t1};
    const std::array<Vec3, 3> t0{f0_t0, f1_t0, f2_t0}, t1{f0_t1, f1_t1, f2_t1};
    const std::array<Vec3, 1> p0{v_t0};
    if (axis < 0 || axis >= kVertexFaceAxes) return 0.0;
    if (!in_range(p0) || !in_range(p1) || !in_range(t0) || !in_range(t1)) return 0.0;
    return gap_along(p1, t1, vertex_face_axis(axis, v_t0, t0, t1));
}

double separation_margin_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                                   const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1,
                                   int axis)
{
    const std::array<Vec3, 2> a0{ea0_t0, ea1_t0}, a1{ea0_t1, ea1_t1};
    const std::array<Vec3, 2> b0{eb0_t0, eb1_t0}, b1{eb0_t1, eb1_t1};
    if (axis < 0 || axis >= kEdgeEdgeAxes) return 0.0;
    if (!in_range(a0) || !in_range(a1) || !in_range(b0) || !in_range(b1)) return 0.0;
    return gap_along(a1, b1, edge_edge_axis(axis, a0, a1, b0, b1));
}

int separating_axis_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1, int first)
{
    const std::array<Vec3, 1> p0{v_t0}, p1{v_t1};
    const std::array<Vec3, 3> t0{f0_t0, f1_t0, f2_t0}, t1{f0_t1, f1_t1, f2_t1};
    if (!in_range(p0) || !in_range(p1) || !in_range(t0) || !in_range(t1)) return -1;
    return first_separating(kVertexFaceAxes, first,
                            [&](int k) { return separated_along(p0, p1, t0, t1, vertex_face_axis(k, v_t0, t0, t1)); });
}

int separating_axis_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                              const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1, int first)
{
    const std::array<Vec3, 2> a0{ea0_t0, ea1_t0}, a1{ea0_t1, ea1_t1};
    const std::array<Vec3, 2> b0{eb0_t0, eb1_t0}, b1{eb0_t1, eb1_t1};
    if (!in_range(a0) || !in_range(a1) || !in_range(b0) || !in_range(b1)) return -1;
    return first_separating(kEdgeEdgeAxes, first,
                            [&](int k) { return separated_along(a0, a1, b0, b1, edge_edge_axis(k, a0, a1, b0, b1)); });
}

bool certainly_separated_vertex_face(const Vec3& v_t0, const Vec3& f0_t0, const Vec3& f1_t0, const Vec3& f2_t0,
                                     const Vec3& v_t1, const Vec3& f0_t1, const Vec3& f1_t1, const Vec3& f2_t1)
{
    return separating_axis_vertex_face(v_t0, f0_t0, f1_t0, f2_t0, v_t1, f0_t1, f1_t1, f2_t1, -1) >= 0;
}

bool certainly_separated_edge_edge(const Vec3& ea0_t0, const Vec3& ea1_t0, const Vec3& eb0_t0, const Vec3& eb1_t0,
                                   const Vec3& ea0_t1, const Vec3& ea1_t1, const Vec3& eb0_t1, const Vec3& eb1_t1)
{
    return separating_axis_edge_edge(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1, -1) >= 0;
}

}  // namespace fixdec::oracle
