#include "oracle/details/plane_filter.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fixdec::oracle {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

int exact_orientation(const double* p, const double* q, const double* r, const double* s)
{
    const auto o = CGAL::orientation(EK::Point_3(p[0], p[1], p[2]), EK::Point_3(q[0], q[1], q[2]),
                                     EK::Point_3(r[0], r[1], r[2]), EK::Point_3(s[0], s[1], s[2]));
    return o == CGAL::POSITIVE ? 1 : o == CGAL::NEGATIVE ? -1 : 0;
}

int filtered(const double* p, const double* q, const double* r, const double* s)
{
    return filtered_orientation(filtered_plane(p[0], p[1], p[2], q[0], q[1], q[2], r[0], r[1], r[2]), s[0], s[1], s[2]);
}

// Whenever the filter answers, it is the exact sign; it answers for generic input.
TEST(PlaneFilter, AnswersOnlyWithTheExactSign)
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int answered = 0, wrong = 0, zero_answered = 0, generic = 0, generic_answered = 0;
    for (int it = 0; it < 20000; ++it) {
        double p[3], q[3], r[3], s[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = u(rng);
            q[k] = u(rng);
            r[k] = u(rng);
        }
        const int mode = it % 4;
        const double t = u(rng), w = u(rng);
        for (int k = 0; k < 3; ++k) {
            // 0: generic; 1: on the plane up to rounding; 2: a tiny offset off it; 3: scaled tiny.
            s[k] = mode == 0 ? u(rng) : p[k] + t * (q[k] - p[k]) + w * (r[k] - p[k]);
        }
        if (mode == 2) s[2] = std::nextafter(s[2], 2.0);
        if (mode == 3)
            for (double* v : {p, q, r, s})
                for (int k = 0; k < 3; ++k) v[k] *= 1e-90;
        const int e = exact_orientation(p, q, r, s), f = filtered(p, q, r, s);
        if (f != 0) {
            ++answered;
            wrong += f != e;
            zero_answered += e == 0;
        }
        if (mode == 0) {
            ++generic;
            generic_answered += f != 0;
        }
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(zero_answered, 0);
    EXPECT_GT(answered, 5000);
    EXPECT_GT(generic_answered, generic * 99 / 100);
}

TEST(PlaneFilter, ExactlyCoplanarAndOutOfRangeAreUndecided)
{
    const double p[3] = {0, 0, 0}, q[3] = {1, 0, 0}, r[3] = {0, 1, 0}, s[3] = {0.3, 0.3, 0};
    EXPECT_EQ(filtered(p, q, r, s), 0);
    const double up[3] = {0.3, 0.3, 1};
    EXPECT_EQ(filtered(p, q, r, up), exact_orientation(p, q, r, up));
    EXPECT_NE(filtered(p, q, r, up), 0);
    // Differences below 1e-97 or above 1e102 along an axis: undecided (CGAL's guards).
    const double tiny[3] = {0.3, 0.3, 1e-98};
    EXPECT_EQ(filtered(p, q, r, tiny), 0);
    const double huge[3] = {1e103, 0.3, 1};
    EXPECT_EQ(filtered(p, q, r, huge), 0);
    const double nan[3] = {std::nan(""), 0.3, 1};
    EXPECT_EQ(filtered(p, q, r, nan), 0);
}

int exact_orientation_2(const double* p, const double* q, const double* r)
{
    const auto o = CGAL::orientation(EK::Point_2(p[0], p[1]), EK::Point_2(q[0], q[1]), EK::Point_2(r[0], r[1]));
    return o == CGAL::LEFT_TURN ? 1 : o == CGAL::RIGHT_TURN ? -1 : 0;
}

int filtered_2(const double* p, const double* q, const double* r)
{
    return filtered_orientation_2(p[0], p[1], q[0], q[1], r[0], r[1]);
}

// The 2D filter, the same way: whenever it answers, the exact sign; it answers for generic input
// and not for points collinear up to rounding or one ulp off the line.
TEST(PlaneFilter, Orientation2AnswersOnlyWithTheExactSign)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int answered = 0, wrong = 0, zero_answered = 0, generic = 0, generic_answered = 0, near = 0, near_answered = 0;
    for (int it = 0; it < 20000; ++it) {
        double p[2], q[2], r[2];
        for (int k = 0; k < 2; ++k) {
            p[k] = u(rng);
            q[k] = u(rng);
        }
        const int mode = it % 4;
        const double t = u(rng);
        // 0: generic; 1: on the line up to rounding; 2: one ulp off it; 3: scaled tiny.
        for (int k = 0; k < 2; ++k) r[k] = mode == 0 ? u(rng) : p[k] + t * (q[k] - p[k]);
        if (mode == 2) r[1] = std::nextafter(r[1], 2.0);
        if (mode == 3)
            for (double* v : {p, q, r})
                for (int k = 0; k < 2; ++k) v[k] *= 1e-140;
        const int e = exact_orientation_2(p, q, r), f = filtered_2(p, q, r);
        if (f != 0) {
            ++answered;
            wrong += f != e;
            zero_answered += e == 0;
        }
        if (mode == 0) {
            ++generic;
            generic_answered += f != 0;
        }
        if (mode == 1 || mode == 2) {
            ++near;
            near_answered += f != 0;
        }
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(zero_answered, 0);
    EXPECT_GT(generic_answered, generic * 99 / 100);
    EXPECT_LT(near_answered, near / 10);
    EXPECT_GT(answered, 5000);
    // Exactly collinear, and differences outside CGAL's guards: undecided.
    const double a[2] = {0, 0}, b[2] = {1, 1}, c[2] = {0.5, 0.5}, left[2] = {0, 1};
    EXPECT_EQ(filtered_2(a, b, c), 0);
    EXPECT_EQ(filtered_2(a, b, left), 1);
    EXPECT_EQ(filtered_2(b, a, left), -1);
    const double tiny[2] = {1e-147, 1e-147}, tiny_left[2] = {0, 1e-147};
    EXPECT_EQ(filtered_2(a, tiny, tiny_left), 0);
    const double huge[2] = {1e154, 0}, nan[2] = {std::nan(""), 1};
    EXPECT_EQ(filtered_2(a, huge, left), 0);
    EXPECT_EQ(filtered_2(a, b, nan), 0);
}

}  // namespace
}  // namespace fixdec::oracle
