// scene_to_toml writes what load_scene reads back to the same scene.
#include "core/scene/scene.hpp"
#include "core/scene/scene_writer.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

#include <string>

namespace fixdec {
namespace {

TEST(SceneWriter, EveryCaseRoundTripsExactly)
{
    int cases = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(test::source_dir() / "cases")) {
        if (entry.path().extension() != ".toml") continue;
        ++cases;
        const Scene a = load_scene(entry.path().string());
        const std::string text = scene_to_toml(a);
        const Scene b = parse_scene(text, "written.toml");
        EXPECT_EQ(scene_to_toml(b), text) << entry.path();
        EXPECT_EQ(b.cloth.thickness, a.cloth.thickness);
        EXPECT_EQ(b.cloth.origin, a.cloth.origin);
        ASSERT_EQ(b.effects.size(), a.effects.size());
        for (std::size_t k = 0; k < a.effects.size(); ++k) EXPECT_EQ(b.effects[k].type, a.effects[k].type);
        EXPECT_EQ(b.gate.has_value(), a.gate.has_value()) << entry.path();
        ASSERT_EQ(b.pins.size(), a.pins.size());
        for (std::size_t k = 0; k < a.pins.size(); ++k) {
            EXPECT_EQ(b.pins[k].i, a.pins[k].i);
            EXPECT_EQ(b.pins[k].j, a.pins[k].j);
        }
    }
    EXPECT_GE(cases, 7);
}

TEST(SceneWriter, AwkwardDoublesRoundTrip)
{
    Scene s;
    s.name = "awkward";
    s.cloth.width = 0.1 + 0.2;
    s.cloth.origin = Vec3(1.0 / 3.0, -2e-7, 123456.789);
    s.time.dt = 1.0 / 240.0;
    EffectSpec g;
    g.type = EffectType::gravity;
    g.g = Vec3(0.0, -9.80665, 1e-9);
    s.effects.push_back(g);
    const Scene b = parse_scene(scene_to_toml(s), "awkward.toml");
    EXPECT_EQ(b.cloth.width, s.cloth.width);
    EXPECT_EQ(b.cloth.origin, s.cloth.origin);
    EXPECT_EQ(b.time.dt, s.time.dt);
    EXPECT_EQ(b.effects.at(0).g, g.g);
}

// [gate] is written back exactly when declared, with every key, and reads back to the same
// GateSpec; a scene without it stays without it.
TEST(SceneWriter, GateTableRoundTrips)
{
    const std::vector<std::string> docs = {
        "",
        "[gate]\n",
        "[gate]\nenabled = false\n",
        "[gate]\nmax_penetrations = 12\nmax_missed_contacts = 9223372036854775807\n",
        "[[effects]]\ntype = \"gravity\"\n[gate]\nenabled = false\nmax_missed_contacts = 4\n",
        "judge_detections = true\n[gate]\nmax_crossings = 0\n",
    };
    for (const std::string& doc : docs) {
        SCOPED_TRACE(doc);
        const Scene a = parse_scene(doc, "gate.toml");
        const std::string text = scene_to_toml(a);
        EXPECT_EQ(text.find("[gate]") != std::string::npos, a.gate.has_value()) << text;
        const Scene b = parse_scene(text, "written.toml");
        EXPECT_EQ(scene_to_toml(b), text);
        ASSERT_EQ(b.gate.has_value(), a.gate.has_value());
        if (!a.gate) continue;
        EXPECT_EQ(b.gate->enabled, a.gate->enabled);
        EXPECT_EQ(b.gate->max_penetrations, a.gate->max_penetrations);
        EXPECT_EQ(b.gate->max_missed_contacts, a.gate->max_missed_contacts);
        EXPECT_EQ(b.gate->max_crossings, a.gate->max_crossings);
        EXPECT_EQ(b.judge_detections, a.judge_detections);
    }
    // Set in code (as the fuzz campaign would), not parsed: the values survive too.
    Scene s;
    s.name = "gate";
    s.gate = GateSpec{false, 5, 6, 7};
    s.judge_detections = true;
    const Scene b = parse_scene(scene_to_toml(s), "written.toml");
    ASSERT_TRUE(b.gate.has_value());
    EXPECT_FALSE(b.gate->enabled);
    EXPECT_EQ(b.gate->max_penetrations, 5);
    EXPECT_EQ(b.gate->max_missed_contacts, 6);
    EXPECT_EQ(b.gate->max_crossings, 7);
    EXPECT_TRUE(b.judge_detections);
}

// Every backend and every shape is written under its name and read back as itself.
TEST(SceneWriter, EveryBackendAndShapeRoundTrips)
{
    for (const BroadphaseBackend backend : enum_values<BroadphaseBackend>()) {
        Scene s;
        s.name = "backend";
        EffectSpec e;
        e.type = EffectType::self_collision;
        e.iterations = 4;
        e.broadphase.backend = backend;
        s.effects.push_back(e);
        const std::string text = scene_to_toml(s);
        EXPECT_NE(text.find("broadphase = \"" + std::string(name_of(backend)) + "\"\n"), std::string::npos) << text;
        const Scene b = parse_scene(text, "written.toml");
        ASSERT_EQ(b.effects.size(), 1u);
        EXPECT_EQ(b.effects[0].broadphase.backend, backend) << name_of(backend);
    }
    for (const ClothShape shape : enum_values<ClothShape>()) {
        Scene s;
        s.name = "shape";
        s.cloth.thickness = 0.01;
        s.cloth.shape = shape;
        const std::string text = scene_to_toml(s);
        EXPECT_NE(text.find("shape = \"" + std::string(name_of(shape)) + "\"\n"), std::string::npos) << text;
        // The fold keys are written only for the fold (the parser refuses them on a flat cloth).
        EXPECT_EQ(text.find("fold_layers") != std::string::npos, shape == ClothShape::accordion) << text;
        EXPECT_EQ(parse_scene(text, "written.toml").cloth.shape, shape) << name_of(shape);
    }
}

}  // namespace
}  // namespace fixdec
