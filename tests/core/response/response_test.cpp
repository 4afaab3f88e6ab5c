// PCM (seed Fig. 3) and IM (seed Fig. 5) on single pairs: symmetry in the pair's order,
// D = 0 without NaN, separation, momentum.
#include "core/response/im.hpp"
#include "core/response/pcm.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fixdec {
namespace {

struct Two {
    Positions x = Positions::Zero(3, 2);
    Positions rest = Positions::Zero(3, 2);
    Positions v = Positions::Zero(3, 2);
    Eigen::VectorXd w = Eigen::VectorXd::Ones(2);
    Two() { rest.col(1) = Vec3(1.0, 0.0, 0.0); }
};

TEST(Im, SeparatesPairToThickness)
{
    Two s;
    s.x.col(0) = Vec3(0.0, 0.0, 0.0);
    s.x.col(1) = Vec3(0.3, 0.4, 0.0);  // D = 0.5
    ASSERT_TRUE(im_pair(s.x, s.rest, s.w, 0, 1, 1.0));
    EXPECT_NEAR((s.x.col(1) - s.x.col(0)).norm(), 1.0, 1e-15);
    // Equal masses: the midpoint does not move (seed: x1 += C, x2 -= C).
    EXPECT_NEAR(((s.x.col(0) + s.x.col(1)) / 2 - Vec3(0.15, 0.2, 0.0)).norm(), 0.0, 1e-15);
    EXPECT_FALSE(im_pair(s.x, s.rest, s.w, 0, 1, 0.999));
}

// The squared-distance shortcut decides exactly what the distance would: a pair exactly r apart,
// or a hair beyond (inside the shortcut's 1e-12 margin), stays; one ulp closer than r moves.
TEST(Im, PairAtTheThicknessStaysAndOneUlpCloserMoves)
{
    const double r = 0.3;
    for (double d : {r, r * (1.0 + 1e-13), r * (1.0 + 1e-9)}) {
        Two s;
        s.x.col(1) = Vec3(d, 0.0, 0.0);
        const Positions before = s.x;
        EXPECT_FALSE(im_pair(s.x, s.rest, s.w, 0, 1, r)) << d;
        EXPECT_EQ(s.x, before);
    }
    Two s;
    s.x.col(1) = Vec3(std::nextafter(r, 0.0), 0.0, 0.0);
    EXPECT_TRUE(im_pair(s.x, s.rest, s.w, 0, 1, r));
    EXPECT_NEAR(s.x(0, 1) - s.x(0, 0), r, 1e-16);
}

// The smallest thickness the broad phases accept (2^-400): the squared shortcut stays exact.
TEST(Im, TinyThicknessStillSeparates)
{
    const double r = 0x1p-400;
    Two s;
    s.x.col(1) = Vec3(0.5 * r, 0.0, 0.0);
    EXPECT_TRUE(im_pair(s.x, s.rest, s.w, 0, 1, r));
    EXPECT_NEAR((s.x(0, 1) - s.x(0, 0)) / r, 1.0, 1e-12);
    EXPECT_FALSE(im_pair(s.x, s.rest, s.w, 0, 1, 0.5 * r));
}

TEST(Im, SymmetricInPairOrder)
{
    Two a, b;
    a.x.col(0) = b.x.col(0) = Vec3(0.1, 0.2, 0.3);
    a.x.col(1) = b.x.col(1) = Vec3(0.15, 0.1, 0.35);
    a.w[0] = b.w[0] = 0.5;
    im_pair(a.x, a.rest, a.w, 0, 1, 0.4);
    im_pair(b.x, b.rest, b.w, 1, 0, 0.4);
    EXPECT_EQ(a.x, b.x);
}

TEST(Im, CoincidentParticlesSeparateDeterministicallyWithoutNan)
{
    Two a, b;
    a.x.col(0) = a.x.col(1) = b.x.col(0) = b.x.col(1) = Vec3(0.2, 0.2, 0.2);
    ASSERT_TRUE(im_pair(a.x, a.rest, a.w, 0, 1, 0.5));
    ASSERT_TRUE(im_pair(b.x, b.rest, b.w, 1, 0, 0.5));
    EXPECT_TRUE(a.x.allFinite());
    EXPECT_EQ(a.x, b.x);
    EXPECT_NEAR((a.x.col(1) - a.x.col(0)).norm(), 0.5, 1e-15);
    // The direction comes from the rest configuration (+x here).
    EXPECT_GT(a.x(0, 1), a.x(0, 0));
}

TEST(Im, DrivenEndDoesNotMove)
{
    Two s;
    s.w[0] = 0.0;
    s.x.col(1) = Vec3(0.1, 0.0, 0.0);
    im_pair(s.x, s.rest, s.w, 0, 1, 1.0);
    EXPECT_EQ(Vec3(s.x.col(0)), Vec3::Zero());
    EXPECT_NEAR(s.x(0, 1), 1.0, 1e-15);
}

TEST(Pcm, ReflectsApproachingNormalVelocityAndConservesMomentum)
{
    Two s;
    s.x.col(1) = Vec3(0.5, 0.0, 0.0);
    s.v.col(0) = Vec3(1.0, 0.5, 0.0);
    s.v.col(1) = Vec3(-1.0, 0.0, 0.0);
    const Vec3 momentum = s.v.col(0) + s.v.col(1);
    PcmParams p{1.0, 0.5, 0.0};
    pcm_pair(s.x, s.rest, s.v, s.w, 0, 1, p);
    const Vec3 vrel = s.v.col(1) - s.v.col(0);
    EXPECT_NEAR(vrel.x(), 0.5 * 2.0, 1e-15);  // -e * (-2)
    EXPECT_NEAR(vrel.y(), -0.5, 1e-15);       // no friction: tangential kept
    EXPECT_NEAR((s.v.col(0) + s.v.col(1) - momentum).norm(), 0.0, 1e-15);
    // Positions untouched: PCM has no position correction.
    EXPECT_EQ(Vec3(s.x.col(1)), Vec3(0.5, 0.0, 0.0));
}

TEST(Pcm, SymmetricInPairOrderAndIgnoresSeparatingPairs)
{
    Two a, b;
    a.x.col(1) = b.x.col(1) = Vec3(0.3, 0.1, 0.0);
    a.v.col(0) = b.v.col(0) = Vec3(0.7, -0.2, 0.1);
    a.v.col(1) = b.v.col(1) = Vec3(-0.4, 0.3, 0.0);
    PcmParams p{0.5, 0.2, 0.3};
    pcm_pair(a.x, a.rest, a.v, a.w, 0, 1, p);
    pcm_pair(b.x, b.rest, b.v, b.w, 1, 0, p);
    EXPECT_EQ(a.v, b.v);
    const Positions before = a.v;
    pcm_pair(a.x, a.rest, a.v, a.w, 0, 1, p);  // now separating
    EXPECT_EQ(a.v, before);
}

TEST(Pcm, CoincidentParticlesGiveFiniteVelocities)
{
    Two s;
    s.v.col(0) = Vec3(1.0, 0.0, 0.0);
    pcm_pair(s.x, s.rest, s.v, s.w, 0, 1, PcmParams{0.5, 0.1, 0.1});
    EXPECT_TRUE(s.v.allFinite());
}

}  // namespace
}  // namespace fixdec
