// A scene as read from a TOML file (core/scene/scene_parser.cpp). Every field has the default
// documented in core/scene/FORMAT.md; the parser validates every key and range.
#pragma once

#include "core/broadphase/broadphase.hpp"
#include "core/scene/effect_type.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec {

// A cloth's initial shape (ClothSpec::shape); its positions are built in build_cloth
// (core/cloth/cloth.cpp), whose switch, like the writer's, names a new enumerator's omissions.
enum class ClothShape : std::uint8_t {
    flat,       // the grid plane
    accordion,  // folded along axis_u into fold_layers layers stacked along the normal
};

constexpr std::string_view name_of(ClothShape s)
{
    switch (s) {
    case ClothShape::flat: return "flat";
    case ClothShape::accordion: return "accordion";
    }
    return {};
}

struct ClothSpec {
    int nx = 32, ny = 32;                // particles along the two grid axes (>= 2 each)
    double width = 1.0, height = 1.0;    // physical size (m) along the two axes
    double mass = 1.0;                   // total mass (kg), spread evenly over the particles
    Vec3 origin = Vec3(0.0, 0.0, 0.0);   // position of grid node (0, 0)
    Vec3 axis_u = Vec3(1.0, 0.0, 0.0);   // unit direction of the i axis
    Vec3 axis_v = Vec3(0.0, -1.0, 0.0);  // unit direction of the j axis (default: hangs down)
    double k_structural = 5000.0;        // spring stiffness (N/m)
    double k_shear = 2000.0;
    double k_bend = 50.0;
    double thickness = 0.0;     // contact distance r (m); 0 means 0.5 x grid spacing
    double strain_limit = 0.1;  // s: SL_max = (1 + s) * rest length
    int neighbour_rings = 2;    // pairs within this Chebyshev grid distance never collide
    double jitter = 0.0;        // seeded random offset of the rest state (m), off the plane
    // Initial shape. flat: the grid plane. accordion: folded along axis_u into fold_layers
    // layers stacked along the normal, fold_gap apart (0: 0.6 x thickness), so layers start
    // closer than the thickness. Rest lengths are those of the flat grid either way.
    ClothShape shape = ClothShape::flat;
    int fold_layers = 8;
    double fold_gap = 0.0;
};

struct PathKey {
    double t = 0.0;              // time (s)
    Vec3 offset = Vec3::Zero();  // displacement from the pin's rest position (m)
};

struct PinSpec {
    int i = 0, j = 0;           // grid node (a named corner is resolved by the parser)
    std::vector<PathKey> path;  // piecewise-linear motion; empty: stays put
};

struct EffectSpec {
    EffectType type = EffectType::gravity;  // core/scene/effect_type.hpp lists the types
    // gravity
    Vec3 g = Vec3(0.0, -9.81, 0.0);
    // damping (1/s)
    double coefficient = 0.0;
    // springs, bending, strain_limit, self_collision (im): solver iterations
    int iterations = 0;
    // wind
    Vec3 direction = Vec3(0.0, 0.0, 1.0);
    double strength = 0.0;    // N/m^2 on each triangle, along its normal
    double turbulence = 0.0;  // relative amplitude of the seeded gusts, >= 0
    double frequency = 1.0;   // Hz of the gusts
    // strain_limit
    StrainLimitMethod method = StrainLimitMethod::provot;
    // sphere, plane, push: obstacles
    Vec3 center = Vec3::Zero();
    double radius = 0.0;
    Vec3 normal = Vec3(0.0, 1.0, 0.0);
    Vec3 point = Vec3::Zero();
    double friction = 0.0;             // 0..1, fraction of tangential velocity removed
    Vec3 velocity = Vec3::Zero();      // push: sphere moves with this velocity (m/s)
    double start = 0.0, stop = 1e300;  // push, twist, squeeze: active interval (s)
    // twist: rotate a pinned edge about its own line; squeeze: move two edges toward each other
    std::string edge = "top";        // twist: top | bottom | left | right
    double rate = 0.0;               // twist: rad/s
    std::vector<std::string> edges;  // squeeze: two opposite edges
    double speed = 0.0;              // squeeze: m/s of each edge toward the middle
    double min_gap = 0.0;            // squeeze: stop when the edges are this close (m)
    // self_collision
    BroadphaseConfig broadphase;
    Response response = Response::im;
    double restitution = 0.1;   // pcm
    double pcm_friction = 0.1;  // pcm
};

struct TimeSpec {
    double dt = 1.0 / 60.0;  // frame time (s)
    int substeps = 4;
    int frames = 100;
};

struct LimitSpec {
    std::int64_t max_particles = 1'000'000;
    int max_frames = 1'000'000;
    int max_substeps = 10'000;
};

// The `[gate]` table: CI thresholds for `fixdec run` (app/gate.cpp), which exits 1 when the
// oracles count more penetrations, missed contacts or crossings than allowed. A maximum left out
// stays unset: the metric is then gated (at 0) only when its oracle is enabled, while a maximum
// given gates its metric and needs its oracle. Command-line flags override the table (--gate turns
// it on, --max-penetrations / --max-missed-contacts / --max-crossings replace a maximum).
struct GateSpec {
    bool enabled = true;                              // default true once the table is declared
    std::optional<std::int64_t> max_penetrations;     // >= 0
    std::optional<std::int64_t> max_missed_contacts;  // >= 0
    std::optional<std::int64_t> max_crossings;        // >= 0
};

struct Scene {
    std::string name;
    std::string description;
    std::string source_path;  // file the scene came from
    std::uint64_t seed = 1;
    ClothSpec cloth;
    std::vector<PinSpec> pins;
    TimeSpec time;
    LimitSpec limits;
    std::vector<EffectSpec> effects;  // in declared order
    std::vector<std::string> oracles = {"cgal", "contacts", "continuous"};
    bool export_meshes = false;
    bool judge_detections = false;  // judge every broad-phase call, not only the end-of-frame one
    std::optional<GateSpec> gate;   // set when the file declares [gate]

    const EffectSpec* find_effect(EffectType type) const
    {
        for (const auto& e : effects)
            if (e.type == type) return &e;
        return nullptr;
    }
};

// Parses and validates a scene. Throws InputError with a message of the form
// "FILE:LINE:COL: key 'a.b': expected ..., got ..." on any problem.
Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& text, const std::string& source_name);

}  // namespace fixdec
