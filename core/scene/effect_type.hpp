// The effect types of a scene and the choices inside them, as enums with one table each
// (core/enum_names.hpp). Adding an effect is one registration: an enumerator of EffectType and
// its row in effect_info() below; the compiler (-Werror=switch) then names each switch the new
// type must be handled in: its keys' parse (core/scene/effect_parser.cpp), its write
// (core/scene/scene_writer.cpp) and its construction (make_effect, core/engine/engine.cpp).
#pragma once

#include "core/enum_names.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace fixdec {

enum class EffectType : std::uint8_t {
    gravity,
    damping,
    springs,
    bending,
    wind,
    strain_limit,
    sphere,
    plane,
    push,
    twist,
    squeeze,
    self_collision,
};

// What the parser (and the fuzzer) needs to know of a type besides its own fields.
struct EffectTypeInfo {
    std::string_view name;                   // the `type` value in a scene file
    std::span<const std::string_view> keys;  // every key the type accepts, "type" included
    // At most one per scene: the engine reports the statistics of one self-collision and the
    // oracles check one broad phase. Every other type may repeat (strain limiting before and
    // after the response, several obstacles); the engine numbers the repeats in its timings.
    bool singleton = false;
    int default_iterations = 0;  // solver iterations when the file gives none; 0: no key
    int max_iterations = 0;
};

namespace effect_keys {
inline constexpr std::array<std::string_view, 2> gravity = {"type", "g"};
inline constexpr std::array<std::string_view, 2> damping = {"type", "coefficient"};
inline constexpr std::array<std::string_view, 2> iterations_only = {"type", "iterations"};
inline constexpr std::array<std::string_view, 5> wind = {"type", "direction", "strength", "turbulence", "frequency"};
inline constexpr std::array<std::string_view, 3> strain_limit = {"type", "iterations", "method"};
inline constexpr std::array<std::string_view, 4> sphere = {"type", "center", "radius", "friction"};
inline constexpr std::array<std::string_view, 4> plane = {"type", "point", "normal", "friction"};
inline constexpr std::array<std::string_view, 7> push = {"type",  "center", "radius",  "velocity",
                                                         "start", "stop",   "friction"};
inline constexpr std::array<std::string_view, 5> twist = {"type", "edge", "rate", "start", "stop"};
inline constexpr std::array<std::string_view, 6> squeeze = {"type", "edges", "speed", "min_gap", "start", "stop"};
inline constexpr std::array<std::string_view, 14> self_collision = {
    "type",       "broadphase",        "response",    "iterations", "k",
    "dense_k",    "centroid_stride",   "radius_mode", "threads",    "skin",
    "dbscan_eps", "dbscan_min_points", "restitution", "friction"};
}  // namespace effect_keys

// The one table of effect types (a switch without default: see the top of this file). Values
// outside the enumerators give an empty name, which enum_values uses to count them.
constexpr EffectTypeInfo effect_info(EffectType t)
{
    switch (t) {
    case EffectType::gravity: return {"gravity", effect_keys::gravity};
    case EffectType::damping: return {"damping", effect_keys::damping};
    case EffectType::springs: return {"springs", effect_keys::iterations_only, false, 4, 1000};
    case EffectType::bending: return {"bending", effect_keys::iterations_only, false, 1, 1000};
    case EffectType::wind: return {"wind", effect_keys::wind};
    case EffectType::strain_limit: return {"strain_limit", effect_keys::strain_limit, false, 50, 10000};
    case EffectType::sphere: return {"sphere", effect_keys::sphere};
    case EffectType::plane: return {"plane", effect_keys::plane};
    case EffectType::push: return {"push", effect_keys::push};
    case EffectType::twist: return {"twist", effect_keys::twist};
    case EffectType::squeeze: return {"squeeze", effect_keys::squeeze};
    case EffectType::self_collision: return {"self_collision", effect_keys::self_collision, true, 4, 1000};
    }
    return {};
}

constexpr std::string_view name_of(EffectType t) { return effect_info(t).name; }

// Self-collision response (seed Fig. 3 and Fig. 5): none, PCM in the velocities phase, IM in
// the positions phase; ccd: continuous collision with impulses and rigid impact zones, the last
// position change of every substep (core/response/ccd.hpp); proximity: a repulsion of pairs
// closer than the thickness, then ccd (core/response/proximity.hpp).
enum class Response : std::uint8_t { none, pcm, im, ccd, proximity };

constexpr std::string_view name_of(Response r)
{
    switch (r) {
    case Response::none: return "none";
    case Response::pcm: return "pcm";
    case Response::im: return "im";
    case Response::ccd: return "ccd";
    case Response::proximity: return "proximity";
    }
    return {};
}

// The rungs that claim an intersection-free substep (ccd, and proximity, which ends with ccd): the
// engine runs them last and the fuzzer judges them with the continuous oracle.
constexpr bool intersection_free(Response r) { return r == Response::ccd || r == Response::proximity; }

// Strain limiting: Provot's sequential pass, or PBD's Jacobi (averaged) pass.
enum class StrainLimitMethod : std::uint8_t { provot, pbd };

constexpr std::string_view name_of(StrainLimitMethod m)
{
    switch (m) {
    case StrainLimitMethod::provot: return "provot";
    case StrainLimitMethod::pbd: return "pbd";
    }
    return {};
}

}  // namespace fixdec
