// Provot strain limiting (core/effects/strain_limit.hpp): a spring exactly at SL_max is not a
// violation and one ulp longer is, whatever shortcut the pass takes before its square root.
#include "core/cloth/cloth.hpp"
#include "core/effects/strain_limit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fixdec {
namespace {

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
    e.type = "strain_limit";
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
        Positions accel = Positions::Zero(3, c.size());
        StepContext ctx{c, accel, 0.0, 1.0 / 240.0, 0, 0};
        sl.positions(ctx);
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

} // namespace
} // namespace fixdec
