// Scene parser (core/scene/scene_parser.cpp, format in core/scene/FORMAT.md): every key reaches
// the struct, and defaults and resolved values are right. Errors and their positions:
// scene_parser_errors_test.cpp; files: scene_files_test.cpp; mutated documents:
// scene_parser_fuzz_test.cpp.
#include "core/scene/scene.hpp"
#include "full_scene.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace fixdec {
namespace {

using test::kFullScene;

void expect_vec(const Vec3& v, double x, double y, double z)
{
    EXPECT_DOUBLE_EQ(v.x(), x);
    EXPECT_DOUBLE_EQ(v.y(), y);
    EXPECT_DOUBLE_EQ(v.z(), z);
}

TEST(SceneParser, FullSceneRoundTripsEveryKey)
{
    const Scene s = parse_scene(kFullScene, "cases/full.toml");
    EXPECT_EQ(s.name, "full-scene");
    EXPECT_EQ(s.description, "every key");
    EXPECT_EQ(s.source_path, "cases/full.toml");
    EXPECT_EQ(s.seed, 42u);
    EXPECT_EQ(s.oracles, (std::vector<std::string>{"proximity", "fcl", "libccd"}));
    EXPECT_TRUE(s.export_meshes);

    const ClothSpec& c = s.cloth;
    EXPECT_EQ(c.nx, 12);
    EXPECT_EQ(c.ny, 9);
    EXPECT_DOUBLE_EQ(c.width, 2.5);
    EXPECT_DOUBLE_EQ(c.height, 1.5);
    EXPECT_DOUBLE_EQ(c.mass, 0.75);
    expect_vec(c.origin, 1.0, 2.5, -3.0);
    // Directions are kept as written; the engine normalises them where it uses them.
    expect_vec(c.axis_u, 3.0, 4.0, 0.0);
    expect_vec(c.axis_v, 0.0, 0.0, -2.0);
    EXPECT_DOUBLE_EQ(c.k_structural, 1234.5);
    EXPECT_DOUBLE_EQ(c.k_shear, 678.0);
    EXPECT_DOUBLE_EQ(c.k_bend, 9.5);
    EXPECT_DOUBLE_EQ(c.thickness, 0.02);
    EXPECT_DOUBLE_EQ(c.strain_limit, 0.25);
    EXPECT_EQ(c.neighbour_rings, 3);
    EXPECT_DOUBLE_EQ(c.jitter, 0.001);
    EXPECT_EQ(c.shape, ClothShape::accordion);
    EXPECT_EQ(c.fold_layers, 3);
    EXPECT_DOUBLE_EQ(c.fold_gap, 0.005);

    EXPECT_DOUBLE_EQ(s.time.dt, 0.01);
    EXPECT_EQ(s.time.substeps, 7);
    EXPECT_EQ(s.time.frames, 250);
    EXPECT_EQ(s.limits.max_particles, 5000);
    EXPECT_EQ(s.limits.max_frames, 1000);
    EXPECT_EQ(s.limits.max_substeps, 20);
    ASSERT_TRUE(s.gate.has_value());
    EXPECT_FALSE(s.gate->enabled);
    EXPECT_EQ(s.gate->max_penetrations, 3);
    EXPECT_EQ(s.gate->max_missed_contacts, 7);

    ASSERT_EQ(s.pins.size(), 2u);
    EXPECT_EQ(s.pins[0].i, 3);
    EXPECT_EQ(s.pins[0].j, 4);
    ASSERT_EQ(s.pins[0].path.size(), 2u);
    EXPECT_DOUBLE_EQ(s.pins[0].path[0].t, 0.5);
    expect_vec(s.pins[0].path[0].offset, 0.0, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(s.pins[0].path[1].t, 2.0);
    expect_vec(s.pins[0].path[1].offset, 0.1, -0.2, 0.3);
    EXPECT_EQ(s.pins[1].i, 11);  // bottom-right = (nx - 1, ny - 1)
    EXPECT_EQ(s.pins[1].j, 8);
    EXPECT_TRUE(s.pins[1].path.empty());

    ASSERT_EQ(s.effects.size(), 12u);
    const std::vector<std::string> order = {"gravity", "damping", "springs", "bending", "wind",    "strain_limit",
                                            "sphere",  "plane",   "push",    "twist",   "squeeze", "self_collision"};
    for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(name_of(s.effects[k].type), order[k]);
    const auto& e = s.effects;
    expect_vec(e[0].g, 0.0, 0.0, -1.62);
    EXPECT_DOUBLE_EQ(e[1].coefficient, 0.3);
    EXPECT_EQ(e[2].iterations, 12);
    EXPECT_EQ(e[3].iterations, 3);
    expect_vec(e[4].direction, 0.0, 2.0, 0.0);
    EXPECT_DOUBLE_EQ(e[4].strength, 1.5);
    EXPECT_DOUBLE_EQ(e[4].turbulence, 0.2);
    EXPECT_DOUBLE_EQ(e[4].frequency, 2.5);
    EXPECT_EQ(e[5].iterations, 77);
    EXPECT_EQ(e[5].method, StrainLimitMethod::pbd);
    expect_vec(e[6].center, 0.5, -0.5, 0.25);
    EXPECT_DOUBLE_EQ(e[6].radius, 0.3);
    EXPECT_DOUBLE_EQ(e[6].friction, 0.4);
    expect_vec(e[7].point, 0.0, -2.0, 0.0);
    expect_vec(e[7].normal, 0.0, 0.0, 5.0);
    EXPECT_DOUBLE_EQ(e[7].friction, 0.6);
    expect_vec(e[8].center, 0.2, 0.1, 1.0);
    EXPECT_DOUBLE_EQ(e[8].radius, 0.15);
    expect_vec(e[8].velocity, 0.0, 0.0, -0.5);
    EXPECT_DOUBLE_EQ(e[8].start, 0.25);
    EXPECT_DOUBLE_EQ(e[8].stop, 1.75);
    EXPECT_DOUBLE_EQ(e[8].friction, 0.05);
    EXPECT_EQ(e[9].edge, "left");
    EXPECT_DOUBLE_EQ(e[9].rate, -1.25);
    EXPECT_DOUBLE_EQ(e[9].start, 0.5);
    EXPECT_DOUBLE_EQ(e[9].stop, 3.0);
    EXPECT_EQ(e[10].edges, (std::vector<std::string>{"right", "left"}));
    EXPECT_DOUBLE_EQ(e[10].speed, 0.2);
    EXPECT_DOUBLE_EQ(e[10].min_gap, 0.1);
    EXPECT_DOUBLE_EQ(e[10].start, 1.0);
    EXPECT_DOUBLE_EQ(e[10].stop, 4.0);
    const EffectSpec& sc = e[11];
    EXPECT_EQ(sc.broadphase.backend, BroadphaseBackend::dbscan);
    EXPECT_EQ(sc.response, Response::pcm);
    EXPECT_EQ(sc.iterations, 9);
    EXPECT_EQ(sc.broadphase.k, 3);
    EXPECT_EQ(sc.broadphase.dense_k, 0);
    EXPECT_EQ(sc.broadphase.centroid_stride, 5);
    EXPECT_EQ(sc.broadphase.radius_mode, RadiusMode::fixed);
    EXPECT_EQ(sc.broadphase.threads, 2);
    EXPECT_DOUBLE_EQ(sc.broadphase.skin, 0.5);
    EXPECT_DOUBLE_EQ(sc.broadphase.dbscan_eps, 0.03);
    EXPECT_EQ(sc.broadphase.dbscan_min_points, 6);
    EXPECT_DOUBLE_EQ(sc.restitution, 0.35);
    EXPECT_DOUBLE_EQ(sc.pcm_friction, 0.45);
    EXPECT_EQ(s.find_effect(EffectType::self_collision), &sc);
}

// An empty document is a valid scene: every field at the default of scene.hpp, the name from
// the file stem and the thickness resolved from the default grid.
TEST(SceneParser, EmptyDocumentIsTheDefaultScene)
{
    for (const std::string doc : {"", "# only a comment\n", "\n\n"}) {
        const Scene s = parse_scene(doc, "some/dir/hanging-7.toml");
        const Scene d;
        EXPECT_EQ(s.name, "hanging-7");
        EXPECT_EQ(s.source_path, "some/dir/hanging-7.toml");
        EXPECT_EQ(s.description, d.description);
        EXPECT_EQ(s.seed, d.seed);
        EXPECT_EQ(s.oracles, d.oracles);
        EXPECT_EQ(s.export_meshes, d.export_meshes);
        EXPECT_EQ(s.cloth.nx, d.cloth.nx);
        EXPECT_EQ(s.cloth.ny, d.cloth.ny);
        EXPECT_EQ(s.cloth.width, d.cloth.width);
        EXPECT_EQ(s.cloth.height, d.cloth.height);
        EXPECT_EQ(s.cloth.mass, d.cloth.mass);
        EXPECT_EQ(s.cloth.origin, d.cloth.origin);
        EXPECT_EQ(s.cloth.axis_u, d.cloth.axis_u);
        EXPECT_EQ(s.cloth.axis_v, d.cloth.axis_v);
        EXPECT_EQ(s.cloth.k_structural, d.cloth.k_structural);
        EXPECT_EQ(s.cloth.k_shear, d.cloth.k_shear);
        EXPECT_EQ(s.cloth.k_bend, d.cloth.k_bend);
        EXPECT_DOUBLE_EQ(s.cloth.thickness, 0.5 / 31.0);  // 0.5 x (1 m / 31 intervals)
        EXPECT_EQ(s.cloth.strain_limit, d.cloth.strain_limit);
        EXPECT_EQ(s.cloth.neighbour_rings, d.cloth.neighbour_rings);
        EXPECT_EQ(s.cloth.jitter, d.cloth.jitter);
        EXPECT_EQ(s.cloth.shape, ClothShape::flat);
        EXPECT_EQ(s.cloth.fold_gap, d.cloth.fold_gap);
        EXPECT_EQ(s.time.dt, d.time.dt);
        EXPECT_EQ(s.time.substeps, d.time.substeps);
        EXPECT_EQ(s.time.frames, d.time.frames);
        EXPECT_EQ(s.limits.max_particles, d.limits.max_particles);
        EXPECT_EQ(s.limits.max_frames, d.limits.max_frames);
        EXPECT_EQ(s.limits.max_substeps, d.limits.max_substeps);
        EXPECT_TRUE(s.pins.empty());
        EXPECT_TRUE(s.effects.empty());
        EXPECT_FALSE(s.gate.has_value());
    }
}

// Declaring [gate] at all turns the gate on; absent maxima stay unset (not 0: a maximum given
// gates its metric, app/gate.cpp).
TEST(SceneParser, GateTableDefaultsOnceDeclared)
{
    const GateSpec d;
    for (const std::string doc : {"[gate]\n", "gate = {}\n", "[gate]\nenabled = true\n"}) {
        const Scene s = parse_scene(doc, "a.toml");
        ASSERT_TRUE(s.gate.has_value()) << doc;
        EXPECT_TRUE(s.gate->enabled) << doc;
        EXPECT_EQ(s.gate->max_penetrations, d.max_penetrations) << doc;
        EXPECT_EQ(s.gate->max_missed_contacts, d.max_missed_contacts) << doc;
        EXPECT_FALSE(s.gate->max_penetrations.has_value()) << doc;
        EXPECT_FALSE(s.gate->max_missed_contacts.has_value()) << doc;
        EXPECT_FALSE(s.gate->max_crossings.has_value()) << doc;
    }
    const Scene s = parse_scene("[gate]\nmax_missed_contacts = 5\n[cloth]\nnx = 4\n", "a.toml");
    ASSERT_TRUE(s.gate.has_value());
    EXPECT_TRUE(s.gate->enabled);
    EXPECT_FALSE(s.gate->max_penetrations.has_value());
    EXPECT_EQ(s.gate->max_missed_contacts, 5);
    EXPECT_EQ(parse_scene("[gate]\nmax_crossings = 0\n", "a.toml").gate->max_crossings, 0);
    EXPECT_FALSE(parse_scene("", "a.toml").judge_detections);
    EXPECT_TRUE(parse_scene("judge_detections = true\n", "a.toml").judge_detections);
    const Scene big = parse_scene("[gate]\nmax_penetrations = 9223372036854775807\n", "a.toml");
    EXPECT_EQ(big.gate->max_penetrations, std::numeric_limits<std::int64_t>::max());
    // After the arrays of tables too: [gate] is a top-level table wherever it is written.
    const Scene late = parse_scene("[[effects]]\ntype = \"gravity\"\n[gate]\nenabled = false\n", "a.toml");
    ASSERT_TRUE(late.gate.has_value());
    EXPECT_FALSE(late.gate->enabled);
    EXPECT_EQ(late.effects.size(), 1u);
}

TEST(SceneParser, NameFallsBackToScene)
{
    EXPECT_EQ(parse_scene("", "").name, "scene");
    EXPECT_EQ(parse_scene("", "dir/").name, "scene");
    EXPECT_EQ(parse_scene("", "x.y.toml").name, "x.y");
}

TEST(SceneParser, ZeroThicknessIsHalfTheSmallerSpacing)
{
    // spacings: u = 2 / 4 = 0.5, v = 1 / 10 = 0.1 -> r = 0.05
    const std::string grid = "[cloth]\nnx = 5\nny = 11\nwidth = 2\nheight = 1\n";
    EXPECT_DOUBLE_EQ(parse_scene(grid, "a.toml").cloth.thickness, 0.05);
    EXPECT_DOUBLE_EQ(parse_scene(grid + "thickness = 0\n", "a.toml").cloth.thickness, 0.05);
    // the other axis smaller: u = 1 / 9, v = 3 / 2 -> r = 1 / 18
    const std::string other = "[cloth]\nnx = 10\nny = 3\nwidth = 1\nheight = 3\n";
    EXPECT_DOUBLE_EQ(parse_scene(other, "a.toml").cloth.thickness, 1.0 / 18.0);
    EXPECT_DOUBLE_EQ(parse_scene(grid + "thickness = 0.3\n", "a.toml").cloth.thickness, 0.3);
}

TEST(SceneParser, AccordionFoldGapDefaultsToSixTenthsOfThickness)
{
    const Scene s = parse_scene("[cloth]\nthickness = 0.01\nshape = \"accordion\"\n", "a.toml");
    EXPECT_DOUBLE_EQ(s.cloth.fold_gap, 0.006);
    EXPECT_EQ(s.cloth.fold_layers, 8);
}

TEST(SceneParser, CornersResolveToGridNodes)
{
    const std::string grid = "[cloth]\nnx = 5\nny = 7\n";
    const std::vector<std::pair<std::string, std::pair<int, int>>> corners = {
        {"top-left", {0, 0}}, {"top-right", {4, 0}}, {"bottom-left", {0, 6}}, {"bottom-right", {4, 6}}};
    for (const auto& [name, node] : corners) {
        const Scene s = parse_scene(grid + "[[pins]]\ncorner = \"" + name + "\"\n", "a.toml");
        ASSERT_EQ(s.pins.size(), 1u);
        EXPECT_EQ(s.pins[0].i, node.first) << name;
        EXPECT_EQ(s.pins[0].j, node.second) << name;
    }
}

TEST(SceneParser, IterationDefaultsPerEffectType)
{
    const Scene s = parse_scene(R"([[effects]]
type = "springs"
[[effects]]
type = "bending"
[[effects]]
type = "strain_limit"
[[effects]]
type = "self_collision"
[[effects]]
type = "sphere"
radius = 1
)",
                                "a.toml");
    ASSERT_EQ(s.effects.size(), 5u);
    EXPECT_EQ(s.effects[0].iterations, 4);
    EXPECT_EQ(s.effects[1].iterations, 1);
    EXPECT_EQ(s.effects[2].iterations, 50);
    EXPECT_EQ(s.effects[2].method, StrainLimitMethod::provot);
    EXPECT_EQ(s.effects[3].iterations, 4);
    EXPECT_EQ(s.effects[3].response, Response::im);
    EXPECT_EQ(s.effects[3].broadphase.backend, BroadphaseBackend::fixdec);
    EXPECT_EQ(s.effects[4].stop, 1e300);
}

TEST(SceneParser, NumbersAndOracleLists)
{
    const Scene s = parse_scene("[cloth]\nwidth = 2\nmass = 1_000\n", "a.toml");
    EXPECT_EQ(s.cloth.width, 2.0);  // an integer where a float is expected
    EXPECT_EQ(s.cloth.mass, 1000.0);
    EXPECT_TRUE(parse_scene("oracles = [\"none\"]\n", "a.toml").oracles.empty());
    EXPECT_TRUE(parse_scene("oracles = []\n", "a.toml").oracles.empty());
    // The default: the exact static, contact and continuous oracles; libccd by its own name.
    const std::vector<std::string> defaults{"cgal", "contacts", "continuous"};
    EXPECT_EQ(s.oracles, defaults);
    EXPECT_EQ(parse_scene("oracles = [\"cgal\", \"contacts\", \"continuous\"]\n", "a.toml").oracles, defaults);
    EXPECT_EQ(parse_scene("oracles = [\"libccd\"]\n", "a.toml").oracles, std::vector<std::string>{"libccd"});
    // Tiny values are fine where nothing divides by them (a computed cos(pi / 2) axis component).
    const Scene tiny = parse_scene("[cloth]\naxis_v = [6.123233995736766e-17, -1, 0]\njitter = 1e-20\n"
                                   "k_bend = 0\n",
                                   "a.toml");
    EXPECT_EQ(tiny.cloth.axis_v.x(), 6.123233995736766e-17);
    EXPECT_EQ(tiny.cloth.jitter, 1e-20);
    EXPECT_EQ(tiny.cloth.k_bend, 0.0);
    // a later stop may be as large as the default, which means "never"
    EXPECT_EQ(parse_scene("[[effects]]\ntype = \"twist\"\nstop = 1e300\n", "a.toml").effects[0].stop, 1e300);
}

}  // namespace
}  // namespace fixdec
