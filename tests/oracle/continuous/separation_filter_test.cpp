// The certified separation filter may only say "separated" when the exact check finds no contact.
#include "oracle/continuous/separation_filter.hpp"

#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>

namespace fixdec::oracle {
namespace {

using Q = std::array<Vec3, 8>;

// Random queries: half on a coarse grid (exact contacts, coplanarity), half with random doubles
// at random scales, including nearly-touching ones (a vertex placed on the face at t = 1 up to
// rounding).
Q random_query(std::mt19937& rng, int k)
{
    std::uniform_int_distribution<int> grid(-2, 2);
    std::uniform_real_distribution<double> real(-1.0, 1.0);
    Q q;
    const double scale = k % 3 == 0 ? 1e-7 : (k % 3 == 1 ? 1.0 : 1e6);
    for (auto& p : q) p = k % 2 ? Vec3(grid(rng), grid(rng), grid(rng)) : Vec3(real(rng), real(rng), real(rng)) * scale;
    if (k % 4 == 0) q[4] = (q[5] + q[6] + q[7]) / 3.0;
    return q;
}

TEST(SeparationFilter, NeverRejectsAContact)
{
    std::mt19937 rng(11);
    int vf_contacts = 0, ee_contacts = 0, vf_rejected = 0, ee_rejected = 0;
    for (int k = 0; k < 1500; ++k) {
        const Q q = random_query(rng, k);
        const bool vf = vertex_face_ccd(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
        const bool vf_sep = certainly_separated_vertex_face(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
        EXPECT_FALSE(vf && vf_sep) << "vertex-face query " << k;
        const bool ee = edge_edge_ccd(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
        const bool ee_sep = certainly_separated_edge_edge(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
        EXPECT_FALSE(ee && ee_sep) << "edge-edge query " << k;
        vf_contacts += vf;
        ee_contacts += ee;
        vf_rejected += vf_sep;
        ee_rejected += ee_sep;
    }
    // Both sides occur, so the check above compared something.
    EXPECT_GT(vf_contacts, 25);
    EXPECT_GT(ee_contacts, 25);
    EXPECT_GT(vf_rejected, 150);
    EXPECT_GT(ee_rejected, 150);
    std::printf("  contacts vf %d ee %d, certified separations vf %d ee %d\n", vf_contacts, ee_contacts, vf_rejected,
                ee_rejected);
}

TEST(SeparationFilter, CertifiesClearSeparationOnlyWithMargin)
{
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    // Above the face at both times (normal axis), or beside it in its plane (edge-normal axis).
    EXPECT_TRUE(certainly_separated_vertex_face(Vec3(0.2, 0.2, 1), a, b, c, Vec3(0.3, 0.2, 2), a, b, c));
    EXPECT_TRUE(certainly_separated_vertex_face(Vec3(2, 2, 0), a, b, c, Vec3(3, 2, 0), a, b, c));
    // Touching or within rounding of touching: not certified.
    EXPECT_FALSE(certainly_separated_vertex_face(Vec3(0.2, 0.2, 1), a, b, c, Vec3(0.2, 0.2, 0), a, b, c));
    EXPECT_FALSE(certainly_separated_vertex_face(Vec3(0.5, 0, 0), a, b, c, Vec3(0.5, 0, 0), a, b, c));
    // A tiny but exact gap is a separation (the differences are computed without error here).
    EXPECT_TRUE(certainly_separated_vertex_face(Vec3(0.2, 0.2, 1e-20), a, b, c, Vec3(0.2, 0.2, 1e-20), a, b, c));
    // Overflowing magnitudes never certify (and do not produce NaN verdicts).
    const Vec3 big(1e308, 1e308, 1e308);
    EXPECT_FALSE(certainly_separated_vertex_face(big, a, b, c, -big, a, b, c));
    EXPECT_TRUE(certainly_separated_edge_edge(a, b, Vec3(0, 0, 1), Vec3(0, 1, 1), a, b, Vec3(0, 0, 2), Vec3(0, 1, 2)));
    EXPECT_FALSE(
        certainly_separated_edge_edge(a, b, Vec3(0, -1, 1), Vec3(0, 1, 1), a, b, Vec3(0, -1, -1), Vec3(0, 1, -1)));
    EXPECT_FALSE(certainly_separated_edge_edge(a, b, big, -big, a, b, big, -big));
}

// The certified gap along the separating axis at t = 1 (separation_margin_*): at most the true
// distance along the axis, close to it, and a motion that stays below it never meets.
TEST(SeparationFilter, MarginBoundsTheGapAlongTheAxis)
{
    // A face with edges of length 3 (its normal has length 9: the gap is normalized).
    const Vec3 a(0, 0, 0), b(3, 0, 0), c(0, 3, 0);
    const Vec3 down(0, 0, -1);
    // A vertex 0.5 above the face: the normal axis, gap 0.5.
    const Vec3 v(0.2, 0.2, 0.5);
    const int k = separating_axis_vertex_face(v, a, b, c, v, a, b, c, -1);
    ASSERT_GE(k, 0);
    const double m = separation_margin_vertex_face(v, a, b, c, v, a, b, c, k);
    EXPECT_LE(m, 0.5);
    EXPECT_GE(m, 0.5 * (1 - 1e-12));
    EXPECT_FALSE(vertex_face_ccd(v, a, b, c, v + 0.999 * m * down, a, b, c));
    EXPECT_TRUE(vertex_face_ccd(v, a, b, c, v + 0.5001 * down, a, b, c));  // the bound is tight
    // The vertex and the face share the motion budget: each moves half of it towards the other.
    EXPECT_FALSE(vertex_face_ccd(v, a, b, c, v + 0.4995 * m * down, a - 0.4995 * m * down, b - 0.4995 * m * down,
                                 c - 0.4995 * m * down));
    // Beside the face in its plane, off the hypotenuse x + y = 3 by 1 / sqrt(2).
    const Vec3 w(2, 2, 0);
    const int kw = separating_axis_vertex_face(w, a, b, c, w, a, b, c, -1);
    ASSERT_GE(kw, 0);
    const double mw = separation_margin_vertex_face(w, a, b, c, w, a, b, c, kw);
    EXPECT_LE(mw, std::sqrt(0.5));
    EXPECT_GE(mw, std::sqrt(0.5) * (1 - 1e-12));
    const Vec3 in(-std::sqrt(0.5), -std::sqrt(0.5), 0);
    EXPECT_FALSE(vertex_face_ccd(w, a, b, c, w + 0.999 * mw * in, a, b, c));
    // Not a separating axis at t = 1, or no axis: 0.
    EXPECT_EQ(separation_margin_vertex_face(v, a, b, c, Vec3(0.2, 0.2, 0), a, b, c, 0), 0.0);
    EXPECT_EQ(separation_margin_vertex_face(v, a, b, c, v, a, b, c, -1), 0.0);
    // The normal at t = 1 (tried for pairs found never coplanar), the face tilted at t = 1: the
    // vertex's height over the tilted plane through a, b' = b + (0, 0, 3), c.
    const Vec3 bt = b + Vec3(0, 0, 3);
    const double mt = separation_margin_vertex_face(v, a, b, c, v, a, bt, c, kVertexFaceNormalAtEnd);
    const double height = (0.5 - 0.2) / std::sqrt(2.0);  // plane z = x, normal (-1, 0, 1) / sqrt(2)
    EXPECT_LE(mt, height);
    EXPECT_GE(mt, height * (1 - 1e-12));
    EXPECT_EQ(separation_margin_vertex_face(v, a, b, c, v, a, b, c, kVertexFaceAxes), 0.0);
    // Edges 2 apart along z (common normal of length 9): gap 2.
    const Vec3 p(0, 0, 2), q(0, 3, 2);
    const int ke = separating_axis_edge_edge(a, b, p, q, a, b, p, q, -1);
    ASSERT_GE(ke, 0);
    const double me = separation_margin_edge_edge(a, b, p, q, a, b, p, q, ke);
    EXPECT_LE(me, 2.0);
    EXPECT_GE(me, 2.0 * (1 - 1e-12));
    EXPECT_FALSE(edge_edge_ccd(a, b, p, q, a, b, p + 0.999 * me * down, q + 0.999 * me * down));
    EXPECT_TRUE(edge_edge_ccd(a, b, p, q, a, b, p + 2.0 * down, q + 2.0 * down));
    EXPECT_EQ(separation_margin_edge_edge(a, b, p, q, a, b, p, q, kEdgeEdgeAxes), 0.0);
    // Out of range: never a margin.
    const Vec3 big(1e308, 1e308, 1e308);
    EXPECT_EQ(separation_margin_vertex_face(big, a, b, c, big, a, b, c, 0), 0.0);
}

// Random separated queries: whatever motion of total length below the margin follows t = 1
// (each point moved along a random direction, or all straight towards one another along the
// line of their centroids), the exact check finds no contact.
TEST(SeparationFilter, MotionBelowTheMarginNeverMeets)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), share(0.0, 1.0);
    int vf_checked = 0, ee_checked = 0;
    for (int k = 0; k < 3000; ++k) {
        const Q q = random_query(rng, k);
        for (int kind = 0; kind < 2; ++kind) {
            // The separating axis, or (every third query) the normal at t = 1 whether or not it
            // separates at t = 0.
            const int axis = k % 3 == 2 ? (kind == 0 ? kVertexFaceNormalAtEnd : kEdgeEdgeNormalAtEnd)
                             : kind == 0
                                 ? separating_axis_vertex_face(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], -1)
                                 : separating_axis_edge_edge(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], -1);
            if (axis < 0) continue;
            const double m = kind == 0
                                 ? separation_margin_vertex_face(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], axis)
                                 : separation_margin_edge_edge(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], axis);
            if (!(m > 0.0)) continue;
            // The points at t = 1 and their moves: lengths sharing 0.999 m.
            std::array<Vec3, 4> start{q[4], q[5], q[6], q[7]}, end;
            std::array<double, 4> w{};
            double sum = 0.0;
            for (double& x : w) sum += (x = share(rng));
            const int group = kind == 0 ? 1 : 2;  // the first primitive's points
            Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
            for (int i = 0; i < 4; ++i) (i < group ? ca : cb) += start[i] / (i < group ? group : 4 - group);
            const Vec3 towards = (cb - ca).normalized();
            for (int i = 0; i < 4; ++i) {
                Vec3 d = k % 2 ? Vec3(unit(rng), unit(rng), unit(rng)).normalized() : (i < group ? towards : -towards);
                end[i] = start[i] + 0.999 * m * (w[i] / sum) * d;
            }
            const bool meets =
                kind == 0 ? vertex_face_ccd(start[0], start[1], start[2], start[3], end[0], end[1], end[2], end[3])
                          : edge_edge_ccd(start[0], start[1], start[2], start[3], end[0], end[1], end[2], end[3]);
            EXPECT_FALSE(meets) << "query " << k << " kind " << kind << " margin " << m;
            (kind == 0 ? vf_checked : ee_checked) += 1;
        }
    }
    EXPECT_GT(vf_checked, 200);
    EXPECT_GT(ee_checked, 200);
    std::printf("  margins checked vf %d ee %d\n", vf_checked, ee_checked);
}

}  // namespace
}  // namespace fixdec::oracle
