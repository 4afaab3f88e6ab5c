#include "core/broadphase/backends.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace fixdec {

std::unique_ptr<Broadphase> make_broadphase(const BroadphaseConfig& config)
{
    using namespace broadphase_backends;
    switch (config.backend) {
    case BroadphaseBackend::brute: return make_brute(config);
    case BroadphaseBackend::fixdec_seed: return make_fixdec_seed(config);
    case BroadphaseBackend::fixdec: return make_fixdec(config);
    case BroadphaseBackend::dbscan: return make_dbscan(config);
    case BroadphaseBackend::spatial_hash: return make_spatial_hash(config);
    case BroadphaseBackend::grid: return make_uniform_grid(config);
    case BroadphaseBackend::fcl: return make_fcl_tree(config);
    case BroadphaseBackend::kdtree: return make_kdtree(config);
    }
    // Only a cast can get here: every parse of a name returns an enumerator.
    throw std::logic_error("make_broadphase: " + std::to_string(static_cast<int>(config.backend)) +
                           " is no BroadphaseBackend");
}

BroadphaseBackend parse_broadphase_backend(std::string_view name)
{
    if (const auto b = enum_from_name<BroadphaseBackend>(name)) return *b;
    throw InputError("unknown broadphase backend '" + std::string(name) +
                     "' (valid: " + enum_names_text<BroadphaseBackend>(", ") + ")");
}

const std::vector<std::string>& broadphase_names()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const std::string_view name : enum_names<BroadphaseBackend>()) n.emplace_back(name);
        return n;
    }();
    return names;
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
