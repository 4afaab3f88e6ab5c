#include "core/geometry/exact_distance.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace fixdec {
namespace {

__extension__ typedef __int128 Int128;

// Independent exact reference: every input must be an integer multiple of 2^-g with magnitude
// below 2^56 units; the squared distance and r^2 are then exact in 128-bit integers.
int reference_compare(const Vec3& a, const Vec3& b, double r, int g)
{
    auto units = [g](double v) {
        const double scaled = std::ldexp(v, g);
        EXPECT_EQ(scaled, std::trunc(scaled)) << "not on the 2^-" << g << " grid: " << v;
        EXPECT_LT(std::fabs(scaled), 0x1p+56);
        return static_cast<Int128>(static_cast<std::int64_t>(scaled));
    };
    Int128 s = 0;
    for (int i = 0; i < 3; ++i) {
        const Int128 d = units(a[i]) - units(b[i]);
        s += d * d;
    }
    const Int128 rr = units(r) * units(r);
    return s < rr ? -1 : (s > rr ? 1 : 0);
}

// compare_distance in both argument orders must agree (the predicate is symmetric).
int both_orders(const Vec3& a, const Vec3& b, double r)
{
    const int ab = compare_distance(a, b, r);
    const int ba = compare_distance(b, a, r);
    EXPECT_EQ(ab, ba) << "asymmetric for a=" << a.transpose() << " b=" << b.transpose() << " r=" << r;
    EXPECT_EQ(closer_than(a, b, r), ab < 0);
    EXPECT_EQ(closer_than(b, a, r), ab < 0);
    return ab;
}

double on_grid(std::mt19937_64& rng, std::int64_t max_units, int g)
{
    std::uniform_int_distribution<std::int64_t> u(-max_units, max_units);
    return std::ldexp(static_cast<double>(u(rng)), -g);
}

TEST(ExactDistance, AxisAndDiagonalNearTiesAroundR)
{
    const double r = 0.005;
    const double below = r * (1.0 - 0x1p-40);
    const double above = r * (1.0 + 0x1p-40);
    const Vec3 origin(0.0, 0.0, 0.0);
    for (int axis = 0; axis < 3; ++axis) {
        Vec3 in = Vec3::Zero(), out = Vec3::Zero();
        in[axis] = below;
        out[axis] = above;
        EXPECT_EQ(both_orders(origin, in, r), -1) << "axis " << axis;
        EXPECT_EQ(both_orders(origin, out, r), 1) << "axis " << axis;
        EXPECT_EQ(both_orders(origin, -in, r), -1);
        EXPECT_EQ(both_orders(origin, -out, r), 1);
    }
    // Diagonals: each coordinate rounds by at most half an ulp (relative 2^-53), far below the
    // 2^-40 margin, so the represented points are still inside / outside.
    const Vec3 diag = Vec3(1.0, 1.0, 1.0) / std::sqrt(3.0);
    const Vec3 face = Vec3(1.0, -1.0, 0.0) / std::sqrt(2.0);
    for (const Vec3& dir : {diag, face, Vec3(-diag)}) {
        EXPECT_EQ(both_orders(origin, Vec3(dir * below), r), -1);
        EXPECT_EQ(both_orders(origin, Vec3(dir * above), r), 1);
    }
}

TEST(ExactDistance, ExactTiesAreNotContacts)
{
    // 3-4-5 triangles on a binary grid: the distance is exactly r.
    const double s = 0x1p-10;
    EXPECT_EQ(both_orders(Vec3(0, 0, 0), Vec3(3 * s, 4 * s, 0), 5 * s), 0);
    EXPECT_EQ(both_orders(Vec3(0, 0, 0), Vec3(0, -3 * s, 4 * s), 5 * s), 0);
    EXPECT_EQ(both_orders(Vec3(1, 2, 3), Vec3(1 + 2 * s, 2 + 3 * s, 3 + 6 * s), 7 * s), 0);  // 2-3-6-7
    EXPECT_FALSE(closer_than(Vec3(0, 0, 0), Vec3(3 * s, 4 * s, 0), 5 * s));
}

TEST(ExactDistance, TranslatedByTwoToTheThirteenOneUlpAroundR)
{
    // At 2^13 the coordinates are on a 2^-39 grid: offsets of r -+ one grid unit along axes and a
    // 3-4-0 diagonal, decided against the integer reference.
    const int g = 39;
    const double unit = 0x1p-39;
    const double m = 0x1p-9;
    const double r = 5 * m;
    const Vec3 p(0x1p+13, 0x1p+13, 0x1p+13);
    for (int axis = 0; axis < 3; ++axis) {
        for (double offset : {r - unit, r, r + unit}) {
            Vec3 q = p;
            q[axis] += offset;
            const int expected = offset < r ? -1 : (offset > r ? 1 : 0);
            EXPECT_EQ(reference_compare(p, q, r, g), expected);
            EXPECT_EQ(both_orders(p, q, r), expected) << "axis " << axis << " offset " << offset;
        }
    }
    for (int d = -2; d <= 2; ++d) {
        const Vec3 q = p + Vec3(3 * m, 4 * m + d * unit, 0.0);
        EXPECT_EQ(both_orders(p, q, r), reference_compare(p, q, r, g)) << "d = " << d;
    }
}

TEST(ExactDistance, MatchesIntegerReferenceOnRandomBinaryGrid)
{
    std::mt19937_64 rng(20240611);
    const int g = 20;
    int decided[3] = {0, 0, 0};
    for (int trial = 0; trial < 200000; ++trial) {
        // Coordinates up to 2^13 on the 2^-20 grid; partners close by so near-ties are common.
        const Vec3 a(on_grid(rng, std::int64_t{1} << 33, g), on_grid(rng, std::int64_t{1} << 33, g),
                     on_grid(rng, std::int64_t{1} << 33, g));
        const std::int64_t spread = trial % 2 == 0 ? 64 : 4096;
        Vec3 b = a + Vec3(on_grid(rng, spread, g), on_grid(rng, spread, g), on_grid(rng, spread, g));
        if (trial % 4 == 1) {
            // A 2-3-6-7 quadruple: integer distance, so r = 7k is an exact tie.
            const double k = std::ldexp(static_cast<double>(1 + trial % 500), -g);
            b = a + Vec3(2 * k, -3 * k, 6 * k);
        }
        const Vec3 d = (b - a) * 0x1p+20;
        // r on the grid, near the true distance: exact ties and one-unit misses happen often.
        const double true_units = std::sqrt(d.squaredNorm());
        std::uniform_int_distribution<int> jitter(-1, 1);
        const double r = std::ldexp(std::max(1.0, std::round(true_units) + jitter(rng)), -g);
        const int expected = reference_compare(a, b, r, g);
        ASSERT_EQ(both_orders(a, b, r), expected) << "trial " << trial;
        ++decided[expected + 1];
    }
    // The sample must exercise all three outcomes, ties included.
    EXPECT_GT(decided[0], 1000);
    EXPECT_GT(decided[1], 1000);
    EXPECT_GT(decided[2], 1000);
}

TEST(ExactDistance, NearTiesInsideTheFilterMarginMatchIntegerReference)
{
    // Points on the 2^-73 grid within 2^-20 of the origin, r = the rounded distance and its
    // neighbours: |s - r^2| / r^2 is about 2^-52, inside the filter's 2^-48 margin, and the
    // squares need up to 106 bits, so neither the plain double arithmetic nor a filter without
    // margin could decide these.
    std::mt19937_64 rng(4242);
    const int g = 73;
    const std::int64_t max_units = std::int64_t{1} << 53;
    int decided[3] = {0, 0, 0};
    for (int trial = 0; trial < 50000; ++trial) {
        const Vec3 a(on_grid(rng, max_units, g), on_grid(rng, max_units, g), on_grid(rng, max_units, g));
        const Vec3 b(on_grid(rng, max_units, g), on_grid(rng, max_units, g), on_grid(rng, max_units, g));
        const double d = distance(a, b);
        if (d < 0x1p-21) continue;  // r must stay on the 2^-73 grid
        for (double r : {std::nextafter(d, 0.0), d, std::nextafter(d, 1.0)}) {
            const int expected = reference_compare(a, b, r, g);
            ASSERT_EQ(both_orders(a, b, r), expected) << "trial " << trial;
            ++decided[expected + 1];
        }
    }
    EXPECT_GT(decided[0], 10000);
    EXPECT_GT(decided[2], 10000);
}

TEST(ExactDistance, ExactPathsAgreeOnRoundedDifferences)
{
    // Full 53-bit mantissas at unrelated exponents: a - b rounds (two-sum low parts nonzero) and
    // r = the rounded distance is a near-tie, so the sign depends on every low-order term.
    std::mt19937_64 rng(31337);
    std::uniform_int_distribution<int> exponent(-400, 400);
    std::uniform_int_distribution<int> spread(0, 60);
    std::uniform_int_distribution<std::int64_t> mantissa(-(std::int64_t{1} << 53) + 1, (std::int64_t{1} << 53) - 1);
    int compared = 0, nonzero_low = 0;
    for (int trial = 0; trial < 30000; ++trial) {
        const int e = exponent(rng);
        Vec3 a, b;
        for (int i = 0; i < 3; ++i) {
            a[i] = std::ldexp(static_cast<double>(mantissa(rng)), e - spread(rng) - 53);
            b[i] = std::ldexp(static_cast<double>(mantissa(rng)), e - spread(rng) - 53);
            if (a[i] - b[i] != 0.0 && (a[i] - b[i]) - a[i] != -b[i]) ++nonzero_low;
        }
        const double d = distance(a, b);
        for (double r : {std::nextafter(d, 0.0), d, std::nextafter(d, 1e308)}) {
            const int integer = detail::compare_distance_integer(a, b, r);
            const int expansion = detail::compare_distance_expansion(a, b, r);
            ASSERT_NE(expansion, 2) << "expansion path must apply at these magnitudes";
            ASSERT_EQ(expansion, integer) << "trial " << trial;
            ASSERT_EQ(both_orders(a, b, r), integer) << "trial " << trial;
            ++compared;
        }
    }
    EXPECT_GT(nonzero_low, 10000);
    EXPECT_EQ(compared, 90000);
}

TEST(ExactDistance, ExactPathsAgreeOnWideExponentRanges)
{
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> exponent(-1070, 1000);
    std::uniform_int_distribution<std::int64_t> mantissa(-(std::int64_t{1} << 53) + 1, (std::int64_t{1} << 53) - 1);
    auto random_double = [&](int e) { return std::ldexp(static_cast<double>(mantissa(rng)), e - 53); };
    int expansion_used = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const int e = exponent(rng);
        std::uniform_int_distribution<int> spread(0, trial % 3 == 0 ? 1100 : 40);
        Vec3 a, b;
        for (int i = 0; i < 3; ++i) {
            a[i] = random_double(e - spread(rng));
            b[i] = random_double(e - spread(rng));
        }
        const double r = std::fabs(random_double(e - spread(rng))) + std::numeric_limits<double>::denorm_min();
        const int integer = detail::compare_distance_integer(a, b, r);
        const int expansion = detail::compare_distance_expansion(a, b, r);
        if (expansion != 2) {
            ++expansion_used;
            ASSERT_EQ(expansion, integer) << "trial " << trial;
        }
        ASSERT_EQ(both_orders(a, b, r), integer) << "trial " << trial;
    }
    EXPECT_GT(expansion_used, 5000);
    // Exact ties at random scales: a 3-4-12-13 quadruple on a power-of-two step s, the points on
    // the grid of s (|coordinates| < 2^40 s, so every sum is exact).
    std::uniform_int_distribution<int> step_exponent(-1070, 950);
    std::uniform_int_distribution<std::int64_t> grid_units(-(std::int64_t{1} << 40), std::int64_t{1} << 40);
    for (int trial = 0; trial < 2000; ++trial) {
        const double s = std::ldexp(1.0, step_exponent(rng));
        const Vec3 a(grid_units(rng) * s, grid_units(rng) * s, grid_units(rng) * s);
        const Vec3 b = a + Vec3(3 * s, 4 * s, 12 * s);
        EXPECT_EQ(detail::compare_distance_integer(a, b, 13 * s), 0);
        EXPECT_EQ(both_orders(a, b, 13 * s), 0);
        EXPECT_EQ(both_orders(a, b, std::nextafter(13 * s, 0.0)), 1);
        EXPECT_EQ(both_orders(a, b, std::nextafter(13 * s, 1e308)), -1);
    }
}

TEST(ExactDistance, ScaleInvarianceTinyAndHuge)
{
    // Scaling every input by a power of two is exact here, so the answers must not change, even
    // where squares underflow (2^-1040: subnormal inputs) or would overflow (2^+990).
    std::mt19937_64 rng(99);
    const int g = 20;
    for (int trial = 0; trial < 5000; ++trial) {
        const Vec3 a(on_grid(rng, 1 << 20, g), on_grid(rng, 1 << 20, g), on_grid(rng, 1 << 20, g));
        const Vec3 b = a + Vec3(on_grid(rng, 50, g), on_grid(rng, 50, g), on_grid(rng, 50, g));
        const double r = std::ldexp(static_cast<double>(1 + trial % 80), -g);
        const int expected = reference_compare(a, b, r, g);
        for (int shift : {-1040, -1000, -600, 300, 600, 990}) {
            const Vec3 sa(std::ldexp(a.x(), shift), std::ldexp(a.y(), shift), std::ldexp(a.z(), shift));
            const Vec3 sb(std::ldexp(b.x(), shift), std::ldexp(b.y(), shift), std::ldexp(b.z(), shift));
            ASSERT_EQ(both_orders(sa, sb, std::ldexp(r, shift)), expected) << "shift " << shift;
        }
    }
}

TEST(ExactDistance, DocumentedExtremes)
{
    // 1e-300: the squares underflow in double, the exact path still decides.
    EXPECT_EQ(both_orders(Vec3(0, 0, 0), Vec3(1e-300, 0, 0), 2e-300), -1);
    EXPECT_EQ(both_orders(Vec3(0, 0, 0), Vec3(1e-300, 0, 0), 1e-300), 0);
    // sqrt(3) e-300 = 1.7320508e-300.
    EXPECT_EQ(both_orders(Vec3(1e-300, 1e-300, 0), Vec3(0, 0, 1e-300), 1.7321e-300), -1);
    EXPECT_EQ(both_orders(Vec3(1e-300, 1e-300, 0), Vec3(0, 0, 1e-300), 1.7320e-300), 1);
    // The smallest subnormal.
    const double tiny = std::numeric_limits<double>::denorm_min();
    EXPECT_EQ(both_orders(Vec3(0, 0, 0), Vec3(tiny, 0, 0), tiny), 0);
    EXPECT_EQ(both_orders(Vec3(0, 0, 0), Vec3(tiny, tiny, 0), 2 * tiny), -1);
    // 1e150: squares reach 1e300, no overflow; the difference 2e150 is exact.
    EXPECT_EQ(both_orders(Vec3(1e150, 0, 0), Vec3(-1e150, 0, 0), 2e150), 0);
    EXPECT_EQ(both_orders(Vec3(1e150, 0, 0), Vec3(-1e150, 0, 0), 2e150 * (1 + 0x1p-40)), -1);
    EXPECT_EQ(both_orders(Vec3(1e150, 1e150, 1e150), Vec3(0, 0, 0), 1.8e150), -1);
    // Near DBL_MAX: the difference itself overflows double and is still decided.
    EXPECT_EQ(both_orders(Vec3(DBL_MAX, 0, 0), Vec3(-DBL_MAX, 0, 0), DBL_MAX), 1);
    EXPECT_EQ(both_orders(Vec3(DBL_MAX, 0, 0), Vec3(DBL_MAX, 0, 0), DBL_MAX), -1);
    EXPECT_EQ(both_orders(Vec3(DBL_MAX, DBL_MAX, DBL_MAX), Vec3(0, 0, 0), DBL_MAX), 1);
    // A subnormal difference beside huge coordinates.
    EXPECT_EQ(both_orders(Vec3(1e300, tiny, 0), Vec3(1e300, 0, 0), tiny), 0);
    EXPECT_EQ(both_orders(Vec3(1e300, tiny, 0), Vec3(1e300, 0, 0), 2 * tiny), -1);
}

TEST(ExactDistance, EqualPointsAndDegenerateRadii)
{
    const Vec3 p(0.25, -3.5, 7.0);
    EXPECT_TRUE(closer_than(p, p, 1e-300));
    EXPECT_TRUE(closer_than(p, p, 1.0));
    EXPECT_EQ(compare_distance(p, p, 0.0), 0);
    EXPECT_FALSE(closer_than(p, p, 0.0));
    EXPECT_EQ(compare_distance(p, Vec3(0.25, -3.5, 7.5), 0.0), 1);
    EXPECT_FALSE(closer_than(p, p, -1.0));
    EXPECT_TRUE(closer_than(p, Vec3(1e300, 0, 0), std::numeric_limits<double>::infinity()));
    EXPECT_FALSE(closer_than(p, p, std::numeric_limits<double>::quiet_NaN()));
}

TEST(ExactDistance, NonFiniteCoordinatesAreNeverContacts)
{
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Vec3 p(0, 0, 0);
    for (const Vec3& q : {Vec3(nan, 0, 0), Vec3(0, inf, 0), Vec3(0, 0, -inf)}) {
        EXPECT_EQ(both_orders(p, q, 1.0), 1);
        EXPECT_EQ(both_orders(q, q, 1.0), 1);
        EXPECT_FALSE(closer_than(q, p, inf));
    }
}

TEST(ExactDistance, DistanceHelperNeverOverflowsOrReturnsNaN)
{
    EXPECT_DOUBLE_EQ(distance(Vec3(0, 0, 0), Vec3(3, 4, 0)), 5.0);
    EXPECT_DOUBLE_EQ(distance(Vec3(1e-300, 0, 0), Vec3(0, 1e-300, 0)), std::sqrt(2.0) * 1e-300);
    EXPECT_DOUBLE_EQ(distance(Vec3(1e200, 0, 0), Vec3(-1e200, 0, 0)), 2e200);
    EXPECT_EQ(distance(Vec3(DBL_MAX, 0, 0), Vec3(-DBL_MAX, 0, 0)), DBL_MAX);
    EXPECT_EQ(distance(Vec3(std::nan(""), 0, 0), Vec3(0, 0, 0)), DBL_MAX);
    EXPECT_EQ(distance(Vec3(0, 0, 0), Vec3(0, std::numeric_limits<double>::infinity(), 0)), DBL_MAX);
    EXPECT_EQ(distance(Vec3(1, 2, 3), Vec3(1, 2, 3)), 0.0);
}

}  // namespace
}  // namespace fixdec
