// The enum tables of core/scene/effect_type.hpp and core/broadphase/broadphase.hpp: each name
// maps to one value and back, the lists are the documented ones in file order (the order the
// parser's error messages list them), and the writer writes every key the parser accepts for
// every effect type, so the two cannot drift apart.
#include "core/broadphase/broadphase.hpp"
#include "core/scene/effect_type.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/scene_writer.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace fixdec {
namespace {

template <class E>
std::vector<std::string> names_of()
{
    std::vector<std::string> out;
    for (const E e : enum_values<E>()) out.emplace_back(name_of(e));
    return out;
}

template <class E>
void expect_round_trip()
{
    std::set<std::string> seen;
    for (const E e : enum_values<E>()) {
        const std::string_view name = name_of(e);
        EXPECT_FALSE(name.empty());
        EXPECT_TRUE(seen.insert(std::string(name)).second) << name << " named twice";
        ASSERT_TRUE(enum_from_name<E>(name).has_value()) << name;
        EXPECT_EQ(*enum_from_name<E>(name), e) << name;
    }
    EXPECT_FALSE(enum_from_name<E>("").has_value());
    EXPECT_FALSE(enum_from_name<E>("no-such-value").has_value());
}

TEST(EffectTypeTable, NamesAreTheDocumentedOnesInOrder)
{
    EXPECT_EQ(names_of<EffectType>(),
              (std::vector<std::string>{"gravity", "damping", "springs", "bending", "wind", "strain_limit", "sphere",
                                        "plane", "push", "twist", "squeeze", "self_collision"}));
    EXPECT_EQ(names_of<Response>(), (std::vector<std::string>{"none", "pcm", "im", "ccd", "proximity"}));
    EXPECT_EQ(names_of<RadiusMode>(), (std::vector<std::string>{"fixed", "tight"}));
    EXPECT_EQ(names_of<StrainLimitMethod>(), (std::vector<std::string>{"provot", "pbd"}));
}

TEST(EffectTypeTable, EveryNameMapsToItsValueAndBack)
{
    expect_round_trip<EffectType>();
    expect_round_trip<Response>();
    expect_round_trip<RadiusMode>();
    expect_round_trip<StrainLimitMethod>();
    // Names are matched exactly: no case folding, no prefixes.
    EXPECT_FALSE(enum_from_name<Response>("IM").has_value());
    EXPECT_FALSE(enum_from_name<EffectType>("self").has_value());
}

TEST(EffectTypeTable, ValuesOutsideTheEnumeratorsHaveNoName)
{
    EXPECT_TRUE(name_of(static_cast<EffectType>(enum_values<EffectType>().size())).empty());
    EXPECT_TRUE(name_of(static_cast<Response>(255)).empty());
    EXPECT_TRUE(effect_info(static_cast<EffectType>(200)).keys.empty());
}

TEST(EffectTypeTable, ValidValueTextListsTheTable)
{
    EXPECT_EQ(enum_names_text<Response>(), "none, pcm, im, ccd or proximity");
    EXPECT_EQ(enum_names_text<Response>(", "), "none, pcm, im, ccd, proximity");
    EXPECT_EQ(enum_names_text<RadiusMode>(), "fixed or tight");
}

TEST(EffectTypeTable, EveryTypeAcceptsTypeAndOnlySelfCollisionIsASingleton)
{
    for (const EffectType t : enum_values<EffectType>()) {
        const EffectTypeInfo info = effect_info(t);
        SCOPED_TRACE(std::string(info.name));
        ASSERT_FALSE(info.keys.empty());
        EXPECT_EQ(info.keys.front(), "type");
        const std::set<std::string_view> keys(info.keys.begin(), info.keys.end());
        EXPECT_EQ(keys.size(), info.keys.size()) << "a key listed twice";
        // A type has iterations exactly when it has a default for them.
        EXPECT_EQ(keys.count("iterations") == 1, info.default_iterations > 0);
        if (info.default_iterations > 0) {
            EXPECT_GE(info.max_iterations, info.default_iterations);
        }
        EXPECT_EQ(info.singleton, t == EffectType::self_collision);
    }
    EXPECT_EQ(effect_info(EffectType::springs).default_iterations, 4);
    EXPECT_EQ(effect_info(EffectType::bending).default_iterations, 1);
    EXPECT_EQ(effect_info(EffectType::strain_limit).default_iterations, 50);
    EXPECT_EQ(effect_info(EffectType::self_collision).default_iterations, 4);
}

// The [[effects]] table of `toml` that follows its "type = ..." line: the keys written for it.
std::set<std::string> written_keys(const std::string& toml)
{
    const auto at = toml.find("[[effects]]");
    std::set<std::string> keys;
    std::size_t line = toml.find('\n', at) + 1;
    while (line < toml.size()) {
        const auto end = toml.find('\n', line);
        const std::string text = toml.substr(line, end - line);
        if (text.empty() || text.front() == '[') break;
        keys.insert(text.substr(0, text.find(" = ")));
        line = end + 1;
    }
    return keys;
}

// A scene with one effect of each type, written and parsed back: the writer writes every key of
// the type's schema (no more), and the parsed scene writes the same text.
TEST(EffectTypeTable, WriterWritesEveryKeyOfEveryType)
{
    for (const EffectType t : enum_values<EffectType>()) {
        const EffectTypeInfo info = effect_info(t);
        SCOPED_TRACE(std::string(info.name));
        Scene s;
        s.name = "one-effect";
        s.cloth.thickness = 0.01;  // as parsed: the parser resolves 0 to half the grid spacing
        EffectSpec e;
        e.type = t;
        e.iterations = info.default_iterations > 0 ? info.default_iterations + 1 : 0;
        e.radius = 0.25;                    // sphere, push: required, > 0
        e.edges = {"left", "right"};        // squeeze: required
        e.method = StrainLimitMethod::pbd;  // not the defaults, so a lost value shows
        e.response = Response::pcm;
        e.broadphase.radius_mode = RadiusMode::fixed;
        s.effects.push_back(e);
        const std::string text = scene_to_toml(s);
        const std::set<std::string> expected(info.keys.begin(), info.keys.end());
        EXPECT_EQ(written_keys(text), expected) << text;
        const Scene back = parse_scene(text, "written.toml");
        ASSERT_EQ(back.effects.size(), 1u);
        EXPECT_EQ(back.effects[0].type, t);
        EXPECT_EQ(back.effects[0].iterations, e.iterations);
        EXPECT_EQ(scene_to_toml(back), text);
        if (t == EffectType::strain_limit) {
            EXPECT_EQ(back.effects[0].method, StrainLimitMethod::pbd);
        }
        if (t == EffectType::self_collision) {
            EXPECT_EQ(back.effects[0].response, Response::pcm);
            EXPECT_EQ(back.effects[0].broadphase.radius_mode, RadiusMode::fixed);
        }
    }
}

}  // namespace
}  // namespace fixdec
