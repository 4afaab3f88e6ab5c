// max_strain (core/cloth/cloth.hpp) against its definition, the largest spring_length / rest - 1
// over the stretch springs (at least 0), evaluated spring by spring: equal to the last bit on
// random stretched, compressed and degenerate configurations; and the initial shapes.
#include "core/cloth/cloth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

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

// The initial shape (ClothShape): flat is the grid plane; accordion stacks fold_layers layers
// fold_gap apart along the normal, with the flat grid's rest lengths, and neighbouring columns
// stay within one spacing of each other (the zigzag), so no spring starts stretched.
TEST(Cloth, EachShapeBuildsItsInitialPositions)
{
    ClothSpec spec;
    spec.nx = 12;
    spec.ny = 3;
    spec.width = 1.1;  // spacing 0.1 along u, so layer widths are easy to read
    spec.thickness = 0.05;
    spec.fold_layers = 3;
    spec.fold_gap = 0.02;
    const Cloth flat = build_cloth(spec, 1);
    EXPECT_TRUE((flat.x.array() == flat.x_rest.array()).all());
    const Vec3 normal = spec.axis_u.cross(spec.axis_v).normalized();
    for (int p = 0; p < static_cast<int>(flat.size()); ++p) EXPECT_EQ(flat.x.col(p).dot(normal), 0.0) << p;

    spec.shape = ClothShape::accordion;
    const Cloth folded = build_cloth(spec, 1);
    EXPECT_TRUE((folded.x_rest.array() == flat.x_rest.array()).all()) << "rest lengths are the flat grid's";
    EXPECT_TRUE((folded.x_start.array() == folded.x.array()).all());
    std::vector<int> per_layer(spec.fold_layers, 0);
    double max_u = 0.0;
    for (int j = 0; j < spec.ny; ++j)
        for (int i = 0; i < spec.nx; ++i) {
            const Vec3 x = folded.x.col(folded.grid.index(i, j));
            const double layer = x.dot(normal) / spec.fold_gap;
            const int l = static_cast<int>(std::lround(layer));
            ASSERT_NEAR(layer, l, 1e-12) << i << ", " << j;
            ASSERT_TRUE(l >= 0 && l < spec.fold_layers) << l;
            ++per_layer[l];
            max_u = std::max(max_u, x.dot(spec.axis_u));
            if (i + 1 < spec.nx) {
                const double d = (folded.x.col(folded.grid.index(i + 1, j)) - x).norm();
                EXPECT_LE(d, folded.spacing_u * (1 + 1e-12)) << "columns " << i << " and " << i + 1;
            }
        }
    for (int l = 0; l < spec.fold_layers; ++l) EXPECT_EQ(per_layer[l], 4 * spec.ny) << "layer " << l;
    EXPECT_NEAR(max_u, 3 * folded.spacing_u, 1e-12) << "each layer is 4 columns wide";
}

}  // namespace
}  // namespace fixdec
