// Resizing a case keeps its pins in place relative to the grid and stays a valid scene.
#include "app/report/scene_resize.hpp"

#include "support/data_dir.hpp"

#include <gtest/gtest.h>

namespace fixdec::app::report {
namespace {

Scene hanging3() { return load_scene((test::source_dir() / "cases" / "hanging-3.toml").string()); }

TEST(SceneResize, PinsKeepTheirRelativePlace)
{
    const Scene s = hanging3();
    ASSERT_EQ(s.cloth.nx, 33);
    ASSERT_EQ(s.pins.size(), 3u);
    const Scene t = validated_scene(resize_scene(s, 17), "t");
    EXPECT_EQ(t.cloth.nx, 17);
    EXPECT_EQ(t.cloth.ny, 17);
    std::vector<std::pair<int, int>> pins;
    for (const auto& p : t.pins) pins.emplace_back(p.i, p.j);
    // Corners stay corners; the top middle node (16 of 0..32) becomes 8 of 0..16.
    EXPECT_EQ(pins, (std::vector<std::pair<int, int>>{{0, 0}, {8, 0}, {16, 0}}));
    EXPECT_EQ(t.effects.size(), s.effects.size());
    EXPECT_EQ(t.source_path, s.source_path);
}

TEST(SceneResize, ThicknessKeepsItsRatioToTheSpacing)
{
    Scene s = hanging3();
    // The case's thickness 0 is resolved by the parser to half the spacing (1 m / 32); on a
    // 17 x 17 grid it is half of 1 m / 16.
    EXPECT_DOUBLE_EQ(s.cloth.thickness, 0.5 / 32);
    EXPECT_DOUBLE_EQ(resize_scene(s, 17).cloth.thickness, 0.5 / 16);
    s.cloth.thickness = 0.01;
    // Spacing 1/32 -> 1/16: the thickness doubles.
    EXPECT_NEAR(resize_scene(s, 17).cloth.thickness, 0.02, 1e-15);
}

TEST(SceneResize, InvalidResultsAreInputErrors)
{
    const Scene s = hanging3();
    EXPECT_THROW(resize_scene(s, 1), InputError);
    // On a 2x2 grid the top-middle pin lands on a corner that is already pinned.
    EXPECT_THROW(validated_scene(resize_scene(s, 2), "t"), InputError);
}

}  // namespace
}  // namespace fixdec::app::report
