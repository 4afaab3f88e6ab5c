// Semi-static filters for CGAL::orientation: in 3D, orientation(p, q, r, s) with the triangle (p, q, r) prepared
// once: the plain double determinant with CGAL's own static error bound (the
// Filtered_kernel/internal/Static_filters/Orientation_3.h filter of Epick: the same translated
// differences, the same 3x3 evaluation tree, the same epsilon 5.1107127829973299e-15 * maxx *
// maxy * maxz and the same underflow and overflow guards). It answers only when that bound
// certifies the sign, so a +1 or -1 is the exact sign of the orientation of the given doubles;
// 0 means undecided (the exact sign may be anything, zero included), never "coplanar".
//
// The determinant is expanded along the s row, s - p dotted with (q - p) x (r - p): the same
// tree shape as CGAL::determinant (three products of an entry with a 2x2 minor, summed left to
// right), whose error bound does not depend on which entries play which role.
//
// In 2D, filtered_orientation_2 is CGAL's Orientation_2 static filter of Epick
// (Filtered_kernel/internal/Static_filters/Orientation_2.h): the same differences, the same
// determinant (q - p).x (r - p).y - (r - p).x (q - p).y, epsilon 8.8872057372592798e-16 * maxx *
// maxy and the same guards; +1 / -1 only when certified, 0 undecided.
//
// Both require IEEE double arithmetic in round-to-nearest without fast-math or contraction
// (the project's options forbid both).
#pragma once

#include <algorithm>
#include <cmath>

namespace fixdec::oracle {

struct FilteredPlane {
    double px = 0, py = 0, pz = 0;  // the first vertex p
    double nx = 0, ny = 0, nz = 0;  // (q - p) x (r - p), rounded
    double mx = 0, my = 0, mz = 0;  // max(|q - p|, |r - p|) per axis, rounded differences
};

inline FilteredPlane filtered_plane(double px, double py, double pz, double qx, double qy, double qz, double rx,
                                    double ry, double rz)
{
    FilteredPlane f;
    f.px = px;
    f.py = py;
    f.pz = pz;
    const double pqx = qx - px, pqy = qy - py, pqz = qz - pz;
    const double prx = rx - px, pry = ry - py, prz = rz - pz;
    f.nx = pqy * prz - pqz * pry;
    f.ny = pqz * prx - pqx * prz;
    f.nz = pqx * pry - pqy * prx;
    f.mx = std::max(std::fabs(pqx), std::fabs(prx));
    f.my = std::max(std::fabs(pqy), std::fabs(pry));
    f.mz = std::max(std::fabs(pqz), std::fabs(prz));
    return f;
}

// +1 / -1: certainly CGAL::POSITIVE / NEGATIVE for orientation(p, q, r, s); 0: undecided.
inline int filtered_orientation(const FilteredPlane& f, double sx, double sy, double sz)
{
    const double psx = sx - f.px, psy = sy - f.py, psz = sz - f.pz;
    const double maxx = std::max(f.mx, std::fabs(psx));
    const double maxy = std::max(f.my, std::fabs(psy));
    const double maxz = std::max(f.mz, std::fabs(psz));
    const double det = psx * f.nx + psy * f.ny + psz * f.nz;
    const double eps = 5.1107127829973299e-15 * maxx * maxy * maxz;
    const double lo = std::min({maxx, maxy, maxz});
    const double hi = std::max({maxx, maxy, maxz});
    // Underflow of eps (CGAL: cbrt(min_double / eps)) and overflow of det (cbrt(max_double / 4)):
    // undecided, as in CGAL, which then falls back to its dynamic filter. NaN fails both tests.
    if (!(lo >= 1e-97 && hi < 1e102)) return 0;
    if (det > eps) return 1;
    if (det < -eps) return -1;
    return 0;
}

// +1 / -1: certainly CGAL::LEFT_TURN / RIGHT_TURN for orientation((px, py), (qx, qy), (rx, ry));
// 0: undecided.
inline int filtered_orientation_2(double px, double py, double qx, double qy, double rx, double ry)
{
    const double pqx = qx - px, pqy = qy - py, prx = rx - px, pry = ry - py;
    const double det = pqx * pry - prx * pqy;
    double lo = std::max(std::fabs(pqx), std::fabs(prx));
    double hi = std::max(std::fabs(pqy), std::fabs(pry));
    if (lo > hi) std::swap(lo, hi);
    // CGAL's guards: underflow of eps (sqrt(min_double / eps)) and overflow of det; NaN fails.
    if (!(lo >= 1e-146 && hi < 1e153)) return 0;
    const double eps = 8.8872057372592798e-16 * lo * hi;
    if (det > eps) return 1;
    if (det < -eps) return -1;
    return 0;
}

}  // namespace fixdec::oracle
