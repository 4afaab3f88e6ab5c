// The self-collision responses of the accuracy ladder (design/algorithms.md), cheapest first.
// This is the one list the report reads: every sweep, table and verdict iterates over it, so a
// new rung is added here and nowhere else in the report. The engine's own list is the parser's
// `response` choice (core/scene/scene_parser.cpp); tests/app/report/response_rungs_test.cpp fails
// when the two differ.
#pragma once

#include <string>
#include <vector>

namespace fixdec::app::report {

struct ResponseRung {
    std::string name;   // the scene's `response` value
    std::string label;  // how the report names it
};

inline const std::vector<ResponseRung>& response_rungs()
{
    static const std::vector<ResponseRung> rungs = {
        {"none", "no self-collision response"},
        {"pcm", "PCM (seed Fig. 3)"},
        {"im", "IM (seed Fig. 5)"},
    };
    return rungs;
}

inline std::vector<std::string> response_rung_names()
{
    std::vector<std::string> names;
    for (const auto& r : response_rungs()) names.push_back(r.name);
    return names;
}

// The label of a rung, or the name itself when it is not on the ladder.
inline std::string response_label(const std::string& name)
{
    for (const auto& r : response_rungs())
        if (r.name == name) return r.label;
    return name;
}

} // namespace fixdec::app::report
