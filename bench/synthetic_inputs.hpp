// The two inputs issue 17's broad-phase comparisons are measured on: the positions of
// crumpled_ball(n, 1) ("crumpled") and accordion_fold(n) ("accordion") from
// core/cloth/synthetic_configurations.hpp. Generated once per (name, n) and shared by every
// benchmark that times a broad phase on them (broadphase_bench, tuned_grid_bench).
#pragma once

#include "core/cloth/synthetic_configurations.hpp"

#include <map>
#include <memory>
#include <string>
#include <utility>

namespace fixdec::bench {

inline const SyntheticConfiguration& synthetic_configuration(const std::string& name, int n)
{
    static std::map<std::pair<std::string, int>, std::unique_ptr<SyntheticConfiguration>> cache;
    auto& slot = cache[{name, n}];
    if (!slot)
        slot = std::make_unique<SyntheticConfiguration>(name == "crumpled" ? crumpled_ball(n, 1) : accordion_fold(n));
    return *slot;
}

}  // namespace fixdec::bench
