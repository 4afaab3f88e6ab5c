// The crumpled, compressed sheet of core/cloth/synthetic_configurations.hpp, crumpled_ball(n, 1),
// with two triangles per grid quad: the frame every oracle, certify and engine benchmark
// measures. Generated once per n and shared.
#pragma once

#include "core/cloth/synthetic_configurations.hpp"

#include <map>
#include <vector>

namespace fixdec::bench {

struct CrumpledFrame {
    SyntheticConfiguration config;
    std::vector<Triangle> triangles;
};

// Two triangles per grid quad, as the engine's cloth (core/cloth/grid_topology.hpp).
using fixdec::grid_triangles;

inline const CrumpledFrame& crumpled_frame(int n)
{
    static std::map<int, CrumpledFrame> cache;
    auto it = cache.find(n);
    if (it != cache.end()) return it->second;
    CrumpledFrame f{crumpled_ball(n, 1), {}};
    f.triangles = grid_triangles(f.config.grid);
    return cache.emplace(n, std::move(f)).first->second;
}

}  // namespace fixdec::bench
