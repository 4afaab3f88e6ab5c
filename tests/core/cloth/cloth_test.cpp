// max_strain (core/cloth/cloth.hpp) against its definition, the largest spring_length / rest - 1
// over the stretch springs (at least 0), evaluated spring by spring: equal to the last bit on
// random stretched, compressed and degenerate configurations.
#include "core/cloth/cloth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

namespace fixdec {
namespace {

double reference_max_strain(const Cloth& c)
{
    double m = 0.0;
    for (const auto& s : c.stretch) m = std::max(m, spring_length(c.x, s) / s.rest - 1.0);
    return m;
}

TEST(Cloth, MaxStrainIsItsDefinitionToTheLastBit)
{
    ClothSpec spec;
    spec.nx = 19;
    spec.ny = 11;
    Cloth c = build_cloth(spec, 3);
    std::mt19937 rng(5);
    for (double scale : {0.5, 0.999999999, 1.0, 1.0000000001, 1.05, 2.0}) {
        for (int trial = 0; trial < 20; ++trial) {
            std::uniform_real_distribution<double> jitter(-0.002, 0.002);
            for (int p = 0; p < static_cast<int>(c.size()); ++p)
                c.x.col(p) = scale * c.x_rest.col(p) + Vec3(jitter(rng), jitter(rng), jitter(rng)) * (trial % 3);
            ASSERT_EQ(max_strain(c), reference_max_strain(c)) << "scale " << scale << " trial " << trial;
        }
    }
    // Springs exactly at rest (strain 0 everywhere), coincident particles (strain -1), one huge
    // coordinate (an infinite squared length), one NaN (ignored by both, as std::max does).
    c.x = c.x_rest;
    EXPECT_EQ(max_strain(c), reference_max_strain(c));
    c.x.col(7) = c.x.col(8);
    EXPECT_EQ(max_strain(c), reference_max_strain(c));
    c.x(0, 30) = 1e300;
    EXPECT_EQ(max_strain(c), reference_max_strain(c));
    c.x(1, 40) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(max_strain(c), reference_max_strain(c));
}

}  // namespace
}  // namespace fixdec
