// The certified separation filter may only say "separated" when the exact check finds no contact.
#include "oracle/continuous/separation_filter.hpp"

#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"

#include <gtest/gtest.h>

#include <array>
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

}  // namespace
}  // namespace fixdec::oracle
