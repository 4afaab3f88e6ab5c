// Provot strain limiting (core/effects/strain_limit.hpp): a spring exactly at SL_max is not a
// violation and one ulp longer is, whatever shortcut the pass takes before its square root; the
// passes that look only at marked springs give exactly what checking every spring gives.
#include "core/cloth/cloth.hpp"
#include "core/effects/strain_limit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>

namespace fixdec {
namespace {

// One call of the effect, as the engine makes it in a substep (h = 1/240 s).
void limit_strain(StrainLimit& sl, Cloth& c)
{
    Positions accel = Positions::Zero(3, c.size());
    StepContext ctx{c, accel, 0.0, 1.0 / 240.0, 0, 0};
    sl.positions(ctx);
}

TEST(StrainLimit, ASpringAtTheLimitPassesAndOneUlpLongerIsProjected)
{
    ClothSpec spec;
    spec.nx = spec.ny = 2;  // particles 0 (0, 0), 1 (1, 0), 2 (0, 1), 3 (1, 1); spacing 1
    Cloth c = build_cloth(spec, 1);
    const Spring& top = c.stretch[0];
    ASSERT_EQ(top.a, 0u);
    ASSERT_EQ(top.b, 1u);
    const double limit = (1.0 + c.strain_limit) * top.rest;
    EffectSpec e;
    e.type = EffectType::strain_limit;
    e.iterations = 100;
    for (const double length : {limit, std::nextafter(limit, 2.0 * limit)}) {
        // Rows 0 and 1 both stretched to `length` along x (the two horizontal springs at the
        // boundary, the vertical and diagonal ones well inside their limits).
        c.x.col(0) = Vec3(0.0, 0.0, 0.0);
        c.x.col(1) = Vec3(length, 0.0, 0.0);
        c.x.col(2) = Vec3(0.0, -1.0, 0.0);
        c.x.col(3) = Vec3(length, -1.0, 0.0);
        ASSERT_EQ(spring_length(c.x, top), length);
        const Positions before = c.x;
        StrainLimit sl(e, c);
        limit_strain(sl, c);
        if (length == limit) {
            EXPECT_EQ(sl.last_passes(), 1);  // the first pass found nothing over the limit
            EXPECT_EQ(c.x, before);
        } else {
            EXPECT_GE(sl.last_passes(), 2);
            EXPECT_LT(spring_length(c.x, top), limit);
            EXPECT_LE(max_strain(c), c.strain_limit);
        }
    }
}

// The tethers from driven particles (geodesic distance times 1 + s) decide on the square where it
// is certain and on the root otherwise: a particle exactly at its tether's length stays put, one
// ulp beyond is pulled back by the tether (not by the springs after it).
TEST(StrainLimit, ATetherAtItsLengthHoldsAndOneUlpLongerPulls)
{
    ClothSpec spec;
    spec.nx = 3;  // row 0: particles 0, 1, 2; row 1: 3, 4, 5; spacing 1
    spec.ny = 2;
    spec.width = 2.0;
    spec.height = 1.0;
    Cloth c = build_cloth(spec, 1);
    ASSERT_EQ(c.stretch[0].rest, 1.0);
    const double tether = (1.0 + c.strain_limit) * 2.0;  // from particle 0 to particle 2
    EffectSpec e;
    e.type = EffectType::strain_limit;
    e.iterations = 100;
    for (const double length : {tether, std::nextafter(tether, 2.0 * tether)}) {
        // Rows stretched along x so particle 2 is `length` from the driven particle 0 and the
        // structural springs of row 1 are exactly at their limit; every other spring and
        // tether is well inside.
        for (int row = 0; row < 2; ++row) {
            c.x.col(3 * row) = Vec3(0.0, -row, 0.0);
            c.x.col(3 * row + 1) = Vec3(tether / 2.0, -row, 0.0);
            c.x.col(3 * row + 2) = Vec3(row == 0 ? length : tether, -row, 0.0);
        }
        c.inv_mass.setOnes();
        c.inv_mass[0] = 0.0;
        const Positions before = c.x;
        StrainLimit sl(e, c);
        limit_strain(sl, c);
        if (length == tether) {
            EXPECT_EQ(sl.last_passes(), 1);
            EXPECT_TRUE(c.x == before);
        } else {
            // The tether alone puts particle 2 back at exactly `tether` (the scaled difference
            // rounds to it), so no spring is over its limit afterwards and the first pass finds
            // none: had the tether been skipped, the spring 1-2 would be one ulp over.
            EXPECT_EQ(c.x(0, 2), tether);
            EXPECT_EQ(sl.last_passes(), 1);
        }
    }
}

// The reference: Gauss-Seidel passes over every spring, alternating directions, SOR `omega` (1.9
// on every grid below 60 x 60), projected to 0.999 SL_max, until a pass finds none (the algorithm
// as documented in the header).
int reference_passes(Cloth& c, int iterations, double omega = 1.9)
{
    int pass = 0;
    while (pass < iterations) {
        ++pass;
        bool violated = false;
        const std::size_t n = c.stretch.size();
        for (std::size_t k = 0; k < n; ++k) {
            const Spring& sp = c.stretch[pass % 2 == 0 ? n - 1 - k : k];
            const double limit = (1.0 + c.strain_limit) * sp.rest;
            const double len = spring_length(c.x, sp);
            if (!(len > limit)) continue;
            violated = true;
            const double wa = c.inv_mass[sp.a], wb = c.inv_mass[sp.b];
            if (wa + wb == 0.0) continue;
            const Vec3 d = c.x.col(sp.b) - c.x.col(sp.a);
            const Vec3 corr = (omega * (len - limit * (1.0 - 1e-3)) / (len * (wa + wb))) * d;
            c.x.col(sp.a) += wa * corr;
            c.x.col(sp.b) -= wb * corr;
        }
        if (!violated) break;
    }
    return pass;
}

// The reference tethers: anchor by anchor (up to 8 driven particles spread along the driven set,
// in index order), every free particle clamped to (1 + s) x its rest geodesic distance, the
// length taken by the root.
void reference_tethers(Cloth& c)
{
    std::vector<std::uint32_t> anchors;
    for (std::uint32_t p = 0; p < c.size(); ++p)
        if (c.inv_mass[p] == 0.0) anchors.push_back(p);
    if (anchors.size() > 8) {
        std::vector<std::uint32_t> pick;
        for (std::size_t k = 0; k < 8; ++k) pick.push_back(anchors[k * (anchors.size() - 1) / 7]);
        anchors = pick;
    }
    const double diag = std::hypot(c.spacing_u, c.spacing_v);
    for (auto a : anchors)
        for (std::uint32_t p = 0; p < c.size(); ++p) {
            if (c.inv_mass[p] == 0.0) continue;
            const int di = std::abs(c.grid.col(p) - c.grid.col(a));
            const int dj = std::abs(c.grid.row(p) - c.grid.row(a));
            const int m = std::min(di, dj);
            const double limit = (1.0 + c.strain_limit) * (m * diag + (di - m) * c.spacing_u + (dj - m) * c.spacing_v);
            const Vec3 d = c.x.col(p) - c.x.col(a);
            const double len = d.norm();
            if (len > limit) c.x.col(p) = c.x.col(a) + (limit / len) * d;
        }
}

// With driven particles (one, a few, and more than the 8 anchors taken), the tethers and the
// passes after them give exactly the reference: anchor-by-anchor tethers, then passes over every
// spring.
TEST(StrainLimit, TethersAndPassesEqualTheReference)
{
    ClothSpec spec;
    spec.nx = 29;
    spec.ny = 17;
    Cloth c0 = build_cloth(spec, 4);
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-0.02, 0.02);
    EffectSpec e;
    e.type = EffectType::strain_limit;
    e.iterations = 1000;
    int pulled = 0;
    for (int driven : {1, 3, 29}) {
        for (int trial = 0; trial < 3; ++trial) {
            Cloth c = c0;
            c.inv_mass.setOnes();
            for (int k = 0; k < driven; ++k) c.inv_mass[static_cast<std::size_t>(k * 7 % c.size())] = 0.0;
            // Stretched up to 40% and sheared, so many tethers are over their length.
            const double stretch = 1.0 + 0.2 * trial;
            for (int p = 0; p < static_cast<int>(c.size()); ++p)
                c.x.col(p) = Vec3(stretch * c.x_rest(0, p), c.x_rest(1, p) * (1.0 + 0.1 * trial), c.x_rest(2, p)) +
                             Vec3(u(rng), u(rng), u(rng));
            Cloth ref = c;
            StrainLimit sl(e, c);
            limit_strain(sl, c);
            const Positions before = ref.x;
            reference_tethers(ref);
            if (!(ref.x == before)) ++pulled;
            const int want = reference_passes(ref, e.iterations);
            EXPECT_EQ(sl.last_passes(), want) << "driven " << driven << " trial " << trial;
            ASSERT_TRUE(c.x == ref.x) << "driven " << driven << " trial " << trial;
        }
    }
    EXPECT_GE(pulled, 6);  // the tethers moved particles in most configurations
}

TEST(StrainLimit, MarkedSpringPassesEqualCheckingEverySpring)
{
    ClothSpec spec;
    spec.nx = 37;  // 37 x 23: 3,094 stretch springs, not a multiple of 64
    spec.ny = 23;
    Cloth c = build_cloth(spec, 2);
    std::mt19937 rng(9);
    EffectSpec e;
    e.type = EffectType::strain_limit;
    int most_passes = 0;
    for (int iterations : {1, 3, 1000}) {
        e.iterations = iterations;
        StrainLimit sl(e, c);
        for (int trial = 0; trial < 6; ++trial) {
            // Rest shape stretched 0-30% with noise; some trials drive two particles, one trial
            // drives both ends of a spring (it stays violated: every pass runs).
            std::uniform_real_distribution<double> u(-0.01, 0.01);
            const double stretch = 1.0 + 0.06 * trial;
            for (int p = 0; p < static_cast<int>(c.size()); ++p)
                c.x.col(p) = stretch * c.x_rest.col(p) + Vec3(u(rng), u(rng), u(rng));
            c.inv_mass.setOnes();
            if (trial % 2 == 1) c.inv_mass[0] = c.inv_mass[36] = 0.0;
            if (trial == 5) c.inv_mass[1] = 0.0;  // spring 0-1: both driven
            Cloth ref = c;
            limit_strain(sl, c);
            const int want = reference_passes(ref, iterations);
            most_passes = std::max(most_passes, want);
            EXPECT_EQ(sl.last_passes(), want) << "iterations " << iterations << " trial " << trial;
            ASSERT_TRUE(c.x == ref.x) << "iterations " << iterations << " trial " << trial;
        }
    }
    EXPECT_GE(most_passes, 10);  // the comparison covered long runs of passes
}

// A correction marks its particles' springs a word of marks at a time (strain_limit.hpp): on
// cloths so narrow that a word holds several rows of springs, a particle's springs in one word, and
// so wide that they straddle words, the passes are still exactly those of checking every spring.
TEST(StrainLimit, WordMarksEqualCheckingEverySpringOnNarrowAndWideCloths)
{
    EffectSpec e;
    e.type = EffectType::strain_limit;
    e.iterations = 1000;
    int compared = 0;
    for (const auto& [nx, ny] : {std::pair{2, 60}, std::pair{5, 31}, std::pair{17, 9}, std::pair{70, 5}}) {
        ClothSpec spec;
        spec.nx = nx;
        spec.ny = ny;
        Cloth c = build_cloth(spec, 7);
        std::mt19937 rng(static_cast<unsigned>(31 * nx + ny));
        std::uniform_real_distribution<double> u(-0.01, 0.01);
        StrainLimit sl(e, c);
        for (int trial = 0; trial < 3; ++trial) {
            const double stretch = 1.1 + 0.1 * trial;
            for (int p = 0; p < static_cast<int>(c.size()); ++p)
                c.x.col(p) = stretch * c.x_rest.col(p) + Vec3(u(rng), u(rng), u(rng));
            c.inv_mass.setOnes();
            Cloth ref = c;
            limit_strain(sl, c);
            const int want = reference_passes(ref, e.iterations);
            ASSERT_GE(want, 3) << nx << " x " << ny;  // corrections marked springs for later passes
            EXPECT_EQ(sl.last_passes(), want) << nx << " x " << ny << " trial " << trial;
            ASSERT_TRUE(c.x == ref.x) << nx << " x " << ny << " trial " << trial;
            ++compared;
        }
    }
    EXPECT_EQ(compared, 12);
}

// The over-relaxation factor: 1.9 on every grid below 60 x 60 (the shipped cases keep their
// motion), Young's best SOR factor 2 / (1 + sqrt(1 - rho^2)), rho = (cos(pi / nx) + cos(pi / ny)) / 2,
// where that is larger (the figures computed in Python's double arithmetic); and the passes on a
// grid above it are those of the every-spring reference with that factor.
TEST(StrainLimit, OverRelaxesByTheGridsBestSorFactorFromSixtyBySixty)
{
    EffectSpec e;
    e.type = EffectType::strain_limit;
    e.iterations = 1000;
    const auto omega_for = [&](int nx, int ny) {
        ClothSpec spec;
        spec.nx = nx;
        spec.ny = ny;
        return StrainLimit(e, build_cloth(spec, 1)).omega();
    };
    for (const auto& [nx, ny] : {std::pair{12, 12}, std::pair{32, 32}, std::pair{59, 59}, std::pair{200, 40},
                                 std::pair{1, 500}, std::pair{2, 2}})
        EXPECT_EQ(omega_for(nx, ny), 1.9) << nx << " x " << ny;
    EXPECT_NEAR(omega_for(60, 60), 1.9005337488803573, 1e-12);
    EXPECT_NEAR(omega_for(128, 128), 1.9520932338500554, 1e-12);

    ClothSpec spec;
    spec.nx = spec.ny = 64;
    Cloth c = build_cloth(spec, 3);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-0.005, 0.005);
    for (int p = 0; p < static_cast<int>(c.size()); ++p)
        c.x.col(p) = 1.15 * c.x_rest.col(p) + Vec3(u(rng), u(rng), u(rng));
    c.inv_mass.setOnes();
    const double rho = 0.5 * (std::cos(std::numbers::pi / 64) + std::cos(std::numbers::pi / 64));
    const double omega = 2.0 / (1.0 + std::sqrt(1.0 - rho * rho));
    ASSERT_GT(omega, 1.9);
    Cloth ref = c;
    StrainLimit sl(e, c);
    limit_strain(sl, c);
    const int want = reference_passes(ref, e.iterations, omega);
    ASSERT_GE(want, 100);  // long enough that the factor shows: 161 passes here, 171 with 1.9
    EXPECT_EQ(sl.last_passes(), want);
    EXPECT_TRUE(c.x == ref.x);
    EXPECT_LE(max_strain(c), c.strain_limit);
}

}  // namespace
}  // namespace fixdec

namespace fixdec {
namespace {

// The contract the engine and FixDeC rely on: a call ends either with a pass that found every
// stretch spring within SL_max (then max_strain is at most the limit) or at its pass cap, and
// then says so (last_capped, take_capped_calls). A call that needs exactly `cap` passes ends with
// the proof on its last pass and is not capped; one pass fewer is.
TEST(StrainLimit, EndsWithinTheLimitOrReportsTheCap)
{
    ClothSpec spec;
    spec.nx = 21;
    spec.ny = 13;
    const Cloth c0 = build_cloth(spec, 3);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    EffectSpec e;
    e.type = EffectType::strain_limit;
    int checked = 0;
    for (int trial = 0; trial < 4; ++trial) {
        Cloth c = c0;
        c.inv_mass.setOnes();
        if (trial % 2 == 1) c.inv_mass[0] = 0.0;
        const double stretch = 1.15 + 0.1 * trial;  // every spring well over the 10% limit
        for (int p = 0; p < static_cast<int>(c.size()); ++p)
            c.x.col(p) = stretch * c.x_rest.col(p) + Vec3(u(rng), u(rng), u(rng));
        // The passes this configuration needs (the reference run proves it on its last pass).
        Cloth ref = c;
        reference_tethers(ref);
        const int needed = reference_passes(ref, 10000);
        ASSERT_LE(max_strain(ref), ref.strain_limit);
        ASSERT_GE(needed, 3);
        for (const int cap : {needed, needed - 1, 1}) {
            Cloth x = c;
            e.iterations = cap;
            StrainLimit sl(e, x);
            limit_strain(sl, x);
            EXPECT_EQ(sl.last_passes(), cap);
            const bool capped = cap < needed;
            EXPECT_EQ(sl.last_capped(), capped) << "trial " << trial << " cap " << cap;
            EXPECT_EQ(sl.take_capped_calls(), capped ? 1 : 0);
            EXPECT_EQ(sl.take_capped_calls(), 0);  // taken: reset
            if (!capped) {
                EXPECT_LE(max_strain(x), x.strain_limit);
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, 12);
}

// A spring between two driven particles pulled past its limit can never be fixed: every call
// runs to its cap and each one is counted.
TEST(StrainLimit, AnUnsatisfiableLimitIsCappedEveryCall)
{
    ClothSpec spec;
    spec.nx = 3;
    spec.ny = 2;
    Cloth c = build_cloth(spec, 1);
    ASSERT_EQ(c.stretch[0].a, 0u);
    ASSERT_EQ(c.stretch[0].b, 1u);
    c.inv_mass.setOnes();
    c.inv_mass[0] = c.inv_mass[1] = 0.0;  // spring 0-1: both ends driven
    EffectSpec e;
    e.type = EffectType::strain_limit;
    e.iterations = 7;
    StrainLimit sl(e, c);
    for (int call = 0; call < 3; ++call) {
        c.x = c.x_rest;
        c.x(0, 1) += 0.5 * c.stretch[0].rest;  // 50% strain on a spring nothing may move
        limit_strain(sl, c);
        EXPECT_EQ(sl.last_passes(), 7);
        EXPECT_TRUE(sl.last_capped());
    }
    EXPECT_EQ(sl.take_max_passes(), 7);
    EXPECT_EQ(sl.take_capped_calls(), 3);
    EXPECT_GT(max_strain(c), c.strain_limit);
}

}  // namespace
}  // namespace fixdec
