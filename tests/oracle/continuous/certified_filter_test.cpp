// The certified filter in front of the exact continuous checks: never wrong on Sample-Queries
// (EXTERNAL ground truth), leaves touching, coplanar and within-rounding queries to the exact
// check, decides clear cases, and decides enough of Sample-Queries to meet the speed goal.
#include "oracle/continuous/certified_filter.hpp"

#include "ccd_test_support.hpp"
#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/sample_queries.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>

namespace fixdec::oracle {
namespace {

namespace fs = std::filesystem;
using namespace test_support;

FilterVerdict vf(const std::array<Vec3, 8>& d)
{
    return filter_vertex_face(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]);
}

FilterVerdict ee(const std::array<Vec3, 8>& d)
{
    return filter_edge_edge(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]);
}

// Static triangle (0,0,0), (1,0,0), (0,1,0) and a point moving from p0 to p1.
std::array<Vec3, 8> static_triangle(const Vec3& p0, const Vec3& p1)
{
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    return {p0, a, b, c, p1, a, b, c};
}

// Edge a fixed on the x axis from -1 to 1; edge b moves from (b0, b1) to (c0, c1).
std::array<Vec3, 8> fixed_a(const Vec3& b0, const Vec3& b1, const Vec3& c0, const Vec3& c1)
{
    const Vec3 a0(-1, 0, 0), a1(1, 0, 0);
    return {a0, a1, b0, b1, a0, a1, c0, c1};
}

std::array<Vec3, 8> time_reversed(const std::array<Vec3, 8>& d)
{
    return {d[4], d[5], d[6], d[7], d[0], d[1], d[2], d[3]};
}

TEST(CertifiedFilter, DecidesClearCases)
{
    // Far above the face, moving parallel to it; beside the face in its plane's projection.
    EXPECT_EQ(vf(static_triangle(Vec3(0.2, 0.2, 1), Vec3(0.3, 0.2, 2))), FilterVerdict::apart);
    EXPECT_EQ(vf(static_triangle(Vec3(2, 2, 1), Vec3(3, 2, -1))), FilterVerdict::apart);
    // Straight through the middle of the face, both time directions.
    const auto through = static_triangle(Vec3(0.25, 0.25, 1), Vec3(0.25, 0.25, -1));
    EXPECT_EQ(vf(through), FilterVerdict::collides);
    EXPECT_EQ(vf(time_reversed(through)), FilterVerdict::collides);
    // Edges: a crossing pass, a pass beyond a's end, parallel planes.
    const auto cross = fixed_a(Vec3(0, -1, 1), Vec3(0, 1, 1), Vec3(0, -1, -3), Vec3(0, 1, -3));
    EXPECT_EQ(ee(cross), FilterVerdict::collides);
    EXPECT_EQ(ee(time_reversed(cross)), FilterVerdict::collides);
    EXPECT_EQ(ee(fixed_a(Vec3(3, -1, 1), Vec3(3, 1, 1), Vec3(3, -1, -1), Vec3(3, 1, -1))), FilterVerdict::apart);
    EXPECT_EQ(ee(fixed_a(Vec3(-1, 0, 1), Vec3(1, 0, 1), Vec3(3, 2, 0.5), Vec3(5, 2, 0.5))), FilterVerdict::apart);
}

TEST(CertifiedFilter, LeavesTouchingCoplanarAndWithinRoundingToTheExactCheck)
{
    // Touching at t = 0 (resting in the face, then leaving) and reaching the face exactly at t = 1.
    EXPECT_EQ(vf(static_triangle(Vec3(0.25, 0.25, 0), Vec3(0.25, 0.25, 1))), FilterVerdict::undecided);
    EXPECT_EQ(vf(static_triangle(Vec3(0.25, 0.25, 1), Vec3(0.25, 0.25, 0))), FilterVerdict::undecided);
    // Always coplanar: sliding in the face's plane into the face.
    EXPECT_EQ(vf(static_triangle(Vec3(-1, 0.25, 0), Vec3(1, 0.25, 0))), FilterVerdict::undecided);
    // Crossing the plane one ulp beside the diagonal edge (0,0)-(1,1) of the face
    // (0,0,0), (1,1,0), (0,1,0), outside and inside: orient2 cancels to +-2^-54 against terms of
    // size 1/2, below the rounding bound.
    const Vec3 a(0, 0, 0), b(1, 1, 0), c(0, 1, 0);
    const double below = std::nextafter(0.5, 0.0), above = std::nextafter(0.5, 1.0);
    const std::array<Vec3, 8> outside{Vec3(0.5, below, 1), a, b, c, Vec3(0.5, below, -1), a, b, c};
    const std::array<Vec3, 8> inside{Vec3(0.5, above, 1), a, b, c, Vec3(0.5, above, -1), a, b, c};
    EXPECT_EQ(vf(outside), FilterVerdict::undecided);
    EXPECT_EQ(vf(inside), FilterVerdict::undecided);
    // ... and the entry point still answers exactly.
    EXPECT_FALSE(vertex_face_ccd(outside[0], a, b, c, outside[4], a, b, c));
    EXPECT_TRUE(vertex_face_ccd(inside[0], a, b, c, inside[4], a, b, c));
    // Stopping the smallest double short of the face: f(1) = 2^-1074, under the underflow bound.
    const double least = std::numeric_limits<double>::denorm_min();
    EXPECT_EQ(vf(static_triangle(Vec3(0.25, 0.25, 1), Vec3(0.25, 0.25, least))), FilterVerdict::undecided);
    // Edges: touching at t = 0, T junction reached at t = 1, coplanar sweep.
    EXPECT_EQ(ee(fixed_a(Vec3(0, -1, 0), Vec3(0, 1, 0), Vec3(0, -1, 1), Vec3(0, 1, 1))), FilterVerdict::undecided);
    EXPECT_EQ(ee(fixed_a(Vec3(0, 1, 1), Vec3(0, 1, 2), Vec3(0, 0, 0), Vec3(0, 0, 1))), FilterVerdict::undecided);
    EXPECT_EQ(ee(fixed_a(Vec3(3, -1, 0), Vec3(3, 1, 0), Vec3(-3, -1, 0), Vec3(-3, 1, 0))), FilterVerdict::undecided);
    // Out of range or non-finite input is never decided.
    EXPECT_EQ(vf(static_triangle(Vec3(0.25, 0.25, 1e80), Vec3(0.25, 0.25, -1e80))), FilterVerdict::undecided);
    EXPECT_EQ(vf(static_triangle(Vec3(0.25, 0.25, std::nan("")), Vec3(0.25, 0.25, -1))), FilterVerdict::undecided);
}

// Every decision on Sample-Queries agrees with gt; queries touching at t = 0 or t = 1 are never
// decided; and the filter decides at least 3/4 of the queries, the share the goal needs (exact
// check ~40 us per query, mean goal 10 us), in both directions.
TEST(CertifiedFilter, SampleQueriesDecisionsAreRightAndFrequent)
{
    FIXDEC_REQUIRE_DATA();
    std::size_t total = 0, apart = 0, collides = 0, touching = 0, wrong = 0;
    const fs::path root = test::data_dir() / "ccd_sample_queries";
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".csv") continue;
        const std::string dir = entry.path().parent_path().filename().string();
        if (dir != "vertex-face" && dir != "edge-edge") continue;
        const bool is_vf = dir == "vertex-face";
        for (const auto& q : read_sample_queries(entry.path())) {
            ASSERT_TRUE(q.exact_doubles) << entry.path().string() << ":" << q.line;
            ++total;
            const auto& d = q.doubles;
            const FilterVerdict v = is_vf ? vf(d) : ee(d);
            apart += v == FilterVerdict::apart;
            collides += v == FilterVerdict::collides;
            if ((v == FilterVerdict::collides) != q.expected && v != FilterVerdict::undecided) {
                ++wrong;
                ADD_FAILURE() << "filter wrong: " << entry.path().string() << ":" << q.line;
            }
            // Static contact at an end of the step, from the exact checks.
            const auto& p = q.points;
            const auto t0 = is_vf ? vertex_face_first_contact(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7])
                                  : edge_edge_first_contact(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
            const auto t1 = is_vf ? vertex_face_first_contact(p[4], p[5], p[6], p[7], p[0], p[1], p[2], p[3])
                                  : edge_edge_first_contact(p[4], p[5], p[6], p[7], p[0], p[1], p[2], p[3]);
            if ((t0 && *t0 == 0.0) || (t1 && *t1 == 0.0)) {
                ++touching;
                EXPECT_EQ(v, FilterVerdict::undecided)
                    << "touching at an end: " << entry.path().string() << ":" << q.line;
            }
        }
    }
    std::printf("  filter: %zu queries, %zu apart, %zu collides, %zu undecided; %zu touch at t = 0 or 1\n", total,
                apart, collides, total - apart - collides, touching);
    EXPECT_EQ(total, 3324u);
    EXPECT_EQ(wrong, 0u);
    EXPECT_GT(touching, 0u);
    EXPECT_GE(4 * (apart + collides), 3 * total);
    EXPECT_GT(apart, 0u);
    EXPECT_GT(collides, 0u);
}

}  // namespace
}  // namespace fixdec::oracle
