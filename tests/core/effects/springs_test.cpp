// XPBD springs (core/effects/springs.hpp): the colour classes share no particle, the SSE2 lanes
// compute what a scalar sweep in the same order computes (bit for bit), the class order settles a
// hanging cloth as the cloth order does, and coincident or driven endpoints give no NaN.
#include "core/cloth/cloth.hpp"
#include "core/effects/springs.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include <cmath>
#include <random>
#include <set>

namespace fixdec {
namespace {

Cloth cloth_of(int nx, int ny, double jitter = 0.0)
{
    ClothSpec spec;
    spec.nx = nx;
    spec.ny = ny;
    spec.jitter = jitter;
    return build_cloth(spec, 7);
}

void sweep(XpbdSprings& springs, Cloth& c, double h)
{
    Positions accel = Positions::Zero(3, c.size());
    StepContext ctx{c, accel, 0.0, h, 0, 0};
    springs.positions(ctx);
}

TEST(XpbdSprings, ColourClassesShareNoParticleAndCoverEveryStiffSpring)
{
    const Cloth c = cloth_of(17, 13);
    for (const std::vector<Spring>* list : {&c.stretch, &c.bend}) {
        std::vector<double> k(list->size(), 100.0);
        k[3] = 0.0;  // a spring without stiffness exerts nothing: not swept
        XpbdSprings springs("s", *list, k, 1);
        const auto& order = springs.sweep_order();
        const auto& begin = springs.class_begin();
        ASSERT_EQ(order.size(), list->size() - 1);
        EXPECT_EQ(std::set<std::uint32_t>(order.begin(), order.end()).size(), order.size());
        EXPECT_EQ(std::count(order.begin(), order.end(), 3u), 0);
        ASSERT_GE(begin.size(), 2u);
        EXPECT_EQ(begin.back(), order.size());
        // A grid's stretch springs (degree 8) and bending springs (degree 4) need 8 and 4 classes.
        EXPECT_EQ(begin.size() - 1, list == &c.stretch ? 8u : 4u);
        for (std::size_t cls = 0; cls + 1 < begin.size(); ++cls) {
            std::set<std::uint32_t> seen;
            for (std::uint32_t s = begin[cls]; s < begin[cls + 1]; ++s) {
                const Spring& sp = (*list)[order[s]];
                EXPECT_TRUE(seen.insert(sp.a).second) << "class " << cls;
                EXPECT_TRUE(seen.insert(sp.b).second) << "class " << cls;
            }
        }
    }
}

// The reference: one spring at a time in sweep order, the textbook XPBD projection.
void reference_sweep(Cloth& c, const std::vector<Spring>& list, const std::vector<double>& k,
                     const std::vector<std::uint32_t>& order, int iterations, double h)
{
    std::vector<double> lambda(list.size(), 0.0);
    for (int it = 0; it < iterations; ++it)
        for (std::uint32_t s : order) {
            const Spring& sp = list[s];
            const double wa = c.inv_mass[sp.a], wb = c.inv_mass[sp.b];
            const double alpha = (1.0 / k[s]) / (h * h);
            const double dx = c.x(0, sp.b) - c.x(0, sp.a), dy = c.x(1, sp.b) - c.x(1, sp.a),
                         dz = c.x(2, sp.b) - c.x(2, sp.a);
            const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
            if (!(len > 1e-300) || wa + wb == 0.0) continue;
            const double dl = (-(len - sp.rest) - alpha * lambda[s]) / (wa + wb + alpha);
            lambda[s] += dl;
            const double f = dl / len;
            const double cx = f * dx, cy = f * dy, cz = f * dz;
            c.x(0, sp.a) -= wa * cx, c.x(1, sp.a) -= wa * cy, c.x(2, sp.a) -= wa * cz;
            c.x(0, sp.b) += wb * cx, c.x(1, sp.b) += wb * cy, c.x(2, sp.b) += wb * cz;
        }
}

// One lane width (SSE2 pairs, or AVX fours) against the reference sweep, bit for bit.
void expect_lanes_match_scalar_sweep(bool avx)
{
    Cloth c0 = cloth_of(23, 19, 0.01);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.02, 0.02);
    for (int p = 0; p < static_cast<int>(c0.size()); ++p) c0.x.col(p) += Vec3(u(rng), u(rng), u(rng));
    std::vector<double> k(c0.stretch.size());
    for (std::size_t s = 0; s < k.size(); ++s) k[s] = 50.0 + static_cast<double>(s % 7) * 300.0;
    c0.inv_mass[0] = 0.0;
    c0.inv_mass[5] = 0.0;
    c0.inv_mass[6] = 0.0;         // springs 5-6 join two driven particles: they never move
    c0.x.col(40) = c0.x.col(41);  // a coincident pair of neighbours: the spring between is skipped
    const double h = 1.0 / 240.0;
    Cloth c = c0, ref = c0;
    XpbdSprings springs("s", c.stretch, k, 5);
    springs.use_avx(avx);
    ASSERT_EQ(springs.uses_avx(), avx) << "the sweep did not take the " << (avx ? "AVX" : "SSE2") << " path";
    sweep(springs, c, h);
    reference_sweep(ref, ref.stretch, k, springs.sweep_order(), 5, h);
    ASSERT_TRUE(c.x.allFinite());
    for (int p = 0; p < static_cast<int>(c.size()); ++p)
        for (int a = 0; a < 3; ++a)
            ASSERT_EQ(c.x(a, p), ref.x(a, p)) << "avx " << avx << " particle " << p << " axis " << a;
    for (int p : {0, 5, 6}) EXPECT_EQ(c.x.col(p), c0.x.col(p)) << "driven particle " << p;
}

TEST(XpbdSprings, SseLanesComputeExactlyTheScalarSweep) { expect_lanes_match_scalar_sweep(false); }

// Skipped, visibly, only when the processor itself has no AVX (asked here, not of the springs):
// on an AVX machine a springs class that declines AVX fails this test.
TEST(XpbdSprings, AvxLanesComputeExactlyTheScalarSweep)
{
    if (!__builtin_cpu_supports("avx")) GTEST_SKIP() << "this processor has no AVX: the four-lane sweep is not tested";
    expect_lanes_match_scalar_sweep(true);
}

// A cloth hanging from two corners under gravity, springs only (4 iterations per substep, no
// strain limiting: the springs alone cannot hold it, so it sags far, which is what exposes a
// slower ordering). The class order must settle it at least as well: measured at 32 x 32 after
// 2 s, its mean strain is 0.90 of the cloth order's (0.99 at 64 x 64).
TEST(XpbdSprings, ClassOrderSettlesAHangingClothLikeTheClothOrder)
{
    auto hang = [](bool class_order) {
        Cloth c = cloth_of(32, 32);
        c.inv_mass[0] = 0.0;
        c.inv_mass[31] = 0.0;
        std::vector<double> k(c.stretch.size(), 1e4);
        XpbdSprings springs("s", c.stretch, k, 4);
        std::vector<std::uint32_t> cloth_order(c.stretch.size());
        for (std::uint32_t s = 0; s < cloth_order.size(); ++s) cloth_order[s] = s;
        const double h = 1.0 / 240.0;
        Positions v = Positions::Zero(3, c.size());
        for (int step = 0; step < 480; ++step) {
            const Positions start = c.x;
            for (int p = 0; p < static_cast<int>(c.size()); ++p)
                if (c.inv_mass[p] > 0.0) {
                    v(1, p) -= 9.81 * h;
                    c.x.col(p) += h * v.col(p);
                }
            if (class_order)
                sweep(springs, c, h);
            else
                reference_sweep(c, c.stretch, k, cloth_order, 4, h);
            v = (c.x - start) / h;
        }
        double mean = 0.0;
        for (const Spring& s : c.stretch) mean += std::abs(spring_length(c.x, s) / s.rest - 1.0);
        return mean / static_cast<double>(c.stretch.size());
    };
    const double cloth = hang(false), classes = hang(true);
    EXPECT_GT(cloth, 0.01);  // it did sag: the comparison is not between two resting sheets
    EXPECT_LT(classes / cloth, 1.02) << "cloth order " << cloth << ", class order " << classes;
}

TEST(XpbdSprings, CoincidentParticlesStayFinite)
{
    Cloth c = cloth_of(6, 6);
    for (int p = 0; p < static_cast<int>(c.size()); ++p) c.x.col(p) = Vec3(0.25, -0.5, 1.0);
    XpbdSprings springs("s", c.stretch, std::vector<double>(c.stretch.size(), 1e4), 3);
    sweep(springs, c, 1.0 / 240.0);
    ASSERT_TRUE(c.x.allFinite());
    for (int p = 0; p < static_cast<int>(c.size()); ++p) EXPECT_EQ(c.x.col(p), Vec3(0.25, -0.5, 1.0));
}

}  // namespace
}  // namespace fixdec
