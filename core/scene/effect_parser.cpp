// The per-type keys of [[effects]] (core/scene/FORMAT.md "Effects"). The type and its schema
// of keys come from effect_info (core/scene/effect_type.hpp); read_effect's switch has no
// default, so a new EffectType does not compile until its keys are read here.
#include "core/scene/effect_parser.hpp"

#include <algorithm>

namespace fixdec::scene_detail {
namespace {

// `stop` may be written as large as its default, which means "never".
constexpr double kStopMaxMagnitude = 1e300;

const std::vector<std::string_view> kEdges = {"top", "bottom", "left", "right"};

void read_interval(const TableReader& r, EffectSpec& e)
{
    if (const auto v = r.real("start", real_non_negative())) e.start = *v;
    RealRange stop;
    stop.lo = e.start;
    stop.lo_open = true;
    stop.max_magnitude = kStopMaxMagnitude;
    stop.note = "(the effect's start)";
    if (const auto v = r.real("stop", stop)) e.stop = *v;
}

void read_obstacle_friction(const TableReader& r, EffectSpec& e)
{
    if (const auto v = r.real("friction", real_unit_interval())) e.friction = *v;
}

void read_required_radius(const TableReader& r, EffectSpec& e)
{
    if (!r.has("radius")) r.fail_missing("radius", std::string(name_of(e.type)) + " needs radius > 0");
    e.radius = *r.real("radius", real_positive());
}

void read_squeeze_edges(const TableReader& r, EffectSpec& e)
{
    if (!r.has("edges")) r.fail_missing("edges", "two opposite edges: [\"top\", \"bottom\"] or [\"left\", \"right\"]");
    const toml::node& n = *r.find("edges");
    const std::string key = r.qualified("edges");
    const toml::array* a = n.as_array();
    if (!a || a->size() != 2)
        r.errors().fail_key(position_of(n), key,
                            "expected an array of 2 edge names, got " +
                                (a ? "an array of " + std::to_string(a->size()) + " elements" : type_name(n)));
    const std::string first = read_choice(*a->get(0), key + "[0]", kEdges, r.errors());
    const std::string second = read_choice(*a->get(1), key + "[1]", kEdges, r.errors());
    const auto is_pair = [&](std::string_view x, std::string_view y) {
        return (first == x && second == y) || (first == y && second == x);
    };
    if (!is_pair("top", "bottom") && !is_pair("left", "right"))
        r.errors().fail_key(position_of(n), key,
                            "expected two opposite edges (top and bottom, or left and right), got " +
                                quote_string(first) + " and " + quote_string(second));
    e.edges = {first, second};
}

void read_self_collision(const TableReader& r, EffectSpec& e)
{
    BroadphaseConfig& b = e.broadphase;
    if (const auto v = read_enum<BroadphaseBackend>(r, "broadphase")) b.backend = *v;
    if (const auto v = read_enum<Response>(r, "response")) e.response = *v;
    if (const auto v = r.integer32("k", int_between(1, 64))) b.k = *v;
    if (const auto v = r.integer32("dense_k", int_between(0, 16))) b.dense_k = *v;
    if (const auto v = r.integer32("centroid_stride", int_at_least(0))) b.centroid_stride = *v;
    if (const auto v = read_enum<RadiusMode>(r, "radius_mode")) b.radius_mode = *v;
    if (const auto v = r.integer32("threads", int_between(1, 256))) b.threads = *v;
    if (const auto v = r.real("skin", real_unit_interval())) b.skin = *v;
    if (const auto v = r.real("dbscan_eps", real_non_negative())) b.dbscan_eps = *v;
    if (const auto v = r.integer32("dbscan_min_points", int_between(1, 1000))) b.dbscan_min_points = *v;
    if (const auto v = r.real("restitution", real_unit_interval())) e.restitution = *v;
    if (const auto v = r.real("friction", real_unit_interval())) e.pcm_friction = *v;
}

}  // namespace

EffectSpec read_effect(const TableReader& r)
{
    if (!r.has("type")) r.fail_missing("type", "one of " + join(enum_names<EffectType>()));
    EffectSpec e;
    e.type = *read_enum<EffectType>(r, "type");
    const EffectTypeInfo info = effect_info(e.type);
    r.reject_unknown_keys(std::vector<std::string_view>(info.keys.begin(), info.keys.end()),
                          "for type " + std::string(info.name));
    if (info.default_iterations > 0)
        e.iterations = r.integer32("iterations", int_between(1, info.max_iterations)).value_or(info.default_iterations);

    switch (e.type) {
    case EffectType::gravity:
        if (const auto v = r.vec3("g")) e.g = *v;
        break;
    case EffectType::damping:
        if (const auto v = r.real("coefficient", real_non_negative())) e.coefficient = *v;
        break;
    case EffectType::springs:
    case EffectType::bending: break;  // iterations only
    case EffectType::wind:
        if (const auto v = r.direction("direction")) e.direction = *v;
        if (const auto v = r.real("strength", real_non_negative())) e.strength = *v;
        if (const auto v = r.real("turbulence", real_non_negative())) e.turbulence = *v;
        if (const auto v = r.real("frequency", real_positive())) e.frequency = *v;
        break;
    case EffectType::strain_limit:
        if (const auto v = read_enum<StrainLimitMethod>(r, "method")) e.method = *v;
        break;
    case EffectType::sphere:
        if (const auto v = r.vec3("center")) e.center = *v;
        read_required_radius(r, e);
        read_obstacle_friction(r, e);
        break;
    case EffectType::plane:
        if (const auto v = r.vec3("point")) e.point = *v;
        if (const auto v = r.direction("normal")) e.normal = *v;
        read_obstacle_friction(r, e);
        break;
    case EffectType::push:
        if (const auto v = r.vec3("center")) e.center = *v;
        read_required_radius(r, e);
        if (const auto v = r.vec3("velocity")) e.velocity = *v;
        read_interval(r, e);
        read_obstacle_friction(r, e);
        break;
    case EffectType::twist:
        if (const auto v = r.choice("edge", kEdges)) e.edge = *v;
        if (const auto v = r.real("rate", real_any())) e.rate = *v;
        read_interval(r, e);
        break;
    case EffectType::squeeze:
        read_squeeze_edges(r, e);
        if (const auto v = r.real("speed", real_non_negative())) e.speed = *v;
        if (const auto v = r.real("min_gap", real_non_negative())) e.min_gap = *v;
        read_interval(r, e);
        break;
    case EffectType::self_collision: read_self_collision(r, e); break;
    }
    return e;
}

}  // namespace fixdec::scene_detail
