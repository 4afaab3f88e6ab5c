#include "core/broadphase/backends.hpp"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <utility>

namespace fixdec {

namespace {

using Maker = std::unique_ptr<Broadphase> (*)(const BroadphaseConfig&);

const std::vector<std::pair<std::string, Maker>>& registry()
{
    static const std::vector<std::pair<std::string, Maker>> r = {
        {"brute", &broadphase_backends::make_brute},
        {"fixdec-seed", &broadphase_backends::make_fixdec_seed},
        {"fixdec", &broadphase_backends::make_fixdec},
        {"dbscan", &broadphase_backends::make_dbscan},
        {"spatial-hash", &broadphase_backends::make_spatial_hash},
        {"grid", &broadphase_backends::make_uniform_grid},
        {"fcl", &broadphase_backends::make_fcl_tree},
        {"kdtree", &broadphase_backends::make_kdtree},
    };
    return r;
}

}  // namespace

const std::vector<std::string>& broadphase_names()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& entry : registry()) n.push_back(entry.first);
        return n;
    }();
    return names;
}

std::unique_ptr<Broadphase> make_broadphase(const BroadphaseConfig& config)
{
    for (const auto& [name, maker] : registry())
        if (name == config.backend) return maker(config);
    std::string valid;
    for (const auto& name : broadphase_names()) valid += (valid.empty() ? "" : ", ") + name;
    throw InputError("unknown broadphase backend '" + config.backend + "' (valid: " + valid + ")");
}

std::uint64_t count_non_neighbour_pairs(const GridTopology& grid, int neighbour_rings)
{
    const std::uint64_t n = static_cast<std::uint64_t>(std::max(grid.nx, 0)) * std::max(grid.ny, 0);
    if (n < 2) return 0;
    // Ordered neighbour pairs: for every offset (di, dj) != (0, 0) within the rings, the number of
    // particles whose shifted partner is still on the grid.
    std::uint64_t ordered_neighbours = 0;
    for (int dj = -neighbour_rings; dj <= neighbour_rings; ++dj)
        for (int di = -neighbour_rings; di <= neighbour_rings; ++di) {
            if (di == 0 && dj == 0) continue;
            const std::int64_t cols = static_cast<std::int64_t>(grid.nx) - std::abs(di);
            const std::int64_t rows = static_cast<std::int64_t>(grid.ny) - std::abs(dj);
            if (cols > 0 && rows > 0) ordered_neighbours += static_cast<std::uint64_t>(cols * rows);
        }
    return n * (n - 1) / 2 - ordered_neighbours / 2;
}

}  // namespace fixdec
