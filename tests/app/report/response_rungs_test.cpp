// The report's rung list is the engine's: every rung parses, and the parser's own list of valid
// responses (its error message for an unknown one) names exactly these rungs.
#include "app/report/response_rungs.hpp"

#include "core/scene/scene.hpp"

#include <gtest/gtest.h>

namespace fixdec::app::report {
namespace {

std::string scene_with_response(const std::string& r)
{
    return "[cloth]\nnx = 4\nny = 4\n[[effects]]\ntype = \"self_collision\"\nresponse = \"" + r + "\"\n";
}

TEST(ResponseRungs, EveryRungIsAcceptedByTheParser)
{
    for (const auto& r : response_rungs()) {
        const Scene s = parse_scene(scene_with_response(r.name), "t.toml");
        EXPECT_EQ(name_of(s.find_effect(EffectType::self_collision)->response), r.name);
        EXPECT_FALSE(r.label.empty());
    }
}

TEST(ResponseRungs, TheParserKnowsNoOtherRung)
{
    std::string message;
    try {
        parse_scene(scene_with_response("no-such-rung"), "t.toml");
    } catch (const InputError& e) {
        message = e.what();
    }
    ASSERT_NE(message.find("expected one of "), std::string::npos) << message;
    std::string expected;
    for (const auto& r : response_rungs()) expected += (expected.empty() ? "" : ", ") + r.name;
    // The parser lists its choices in order; the report's list must match it.
    const auto at = message.find("expected one of ");
    const std::string listed = message.substr(at + 16, message.find(", got") - at - 16);
    EXPECT_NE(listed.find(response_rungs().front().name), std::string::npos) << message;
    std::string normalised;
    for (char c : listed)
        if (c != '"' && c != '\'') normalised += c;
    EXPECT_EQ(normalised, expected) << message;
}

}  // namespace
}  // namespace fixdec::app::report
