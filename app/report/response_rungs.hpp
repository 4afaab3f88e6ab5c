// The self-collision responses of the accuracy ladder (design/algorithms.md), cheapest first.
// This is the one list the report reads: every sweep, table and verdict iterates over it. It is
// the engine's own Response enum (core/scene/effect_type.hpp) in enumerator order, with the
// report's label of each value; a new response is added there and labelled in rung_label below
// (a switch without default: it does not compile until the new value has a label).
#pragma once

#include "core/scene/effect_type.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace fixdec::app::report {

struct ResponseRung {
    std::string name;   // the scene's `response` value
    std::string label;  // how the report names it
};

constexpr std::string_view rung_label(Response r)
{
    switch (r) {
    case Response::none: return "no self-collision response";
    case Response::pcm: return "PCM (seed Fig. 3)";
    case Response::im: return "IM (seed Fig. 5)";
    case Response::ccd: return "CCD + rigid impact zones";
    case Response::proximity: return "proximity repulsion, then CCD";
    }
    return {};
}

// Every rung, in the enum's order.
const std::vector<ResponseRung>& response_rungs();

std::vector<std::string> response_rung_names();

// The label of a rung, or the name itself when it is not on the ladder.
std::string response_label(const std::string& name);

}  // namespace fixdec::app::report
