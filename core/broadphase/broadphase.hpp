// One interface, many backends: each returns the contact pairs of a configuration (every
// non-neighbour particle pair strictly closer than the thickness) and counts how many pair
// tests it needed to find them. All backends share one narrow test
// (geometry/exact_distance.hpp), so they return exactly the same set: the backend changes the
// cost, never the result.
#pragma once

#include "core/cloth/grid_topology.hpp"
#include "core/enum_names.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec {

// FixDeC's cluster radius: "fixed", R = k SL_max (seed Fig. 6), or "tight", the measured bound.
enum class RadiusMode : std::uint8_t { fixed, tight };

constexpr std::string_view name_of(RadiusMode m)
{
    switch (m) {
    case RadiusMode::fixed: return "fixed";
    case RadiusMode::tight: return "tight";
    }
    return {};
}

// The backends. Adding one is one registration the compiler checks: an enumerator here, its name
// in name_of below and its constructor in make_broadphase (broadphase_factory.cpp); both are
// switches without a default, so -Werror=switch names each one a new enumerator is missing from.
// The order is the order of every list of backends (--help, error messages, the fuzzer's pick).
enum class BroadphaseBackend : std::uint8_t {
    brute,         // every non-neighbour pair
    fixdec_seed,   // the seed's fixed spherical clusters (seed Fig. 6)
    fixdec,        // the project's FixDeC: tiles, near list, SSE2 kernels
    dbscan,        // DBSCAN clusters as the cull
    spatial_hash,  // Teschner et al.'s hashed grid
    grid,          // uniform grid of cell size r
    fcl,           // FCL's dynamic AABB tree
    kdtree,        // nanoflann radius search
};

// The name in a scene file (`broadphase = "..."`), on the command line and in outputs.
constexpr std::string_view name_of(BroadphaseBackend b)
{
    switch (b) {
    case BroadphaseBackend::brute: return "brute";
    case BroadphaseBackend::fixdec_seed: return "fixdec-seed";
    case BroadphaseBackend::fixdec: return "fixdec";
    case BroadphaseBackend::dbscan: return "dbscan";
    case BroadphaseBackend::spatial_hash: return "spatial-hash";
    case BroadphaseBackend::grid: return "grid";
    case BroadphaseBackend::fcl: return "fcl";
    case BroadphaseBackend::kdtree: return "kdtree";
    }
    return {};
}

// The backends that implement the seed's FixDeC cull (they take k and report clusters).
constexpr bool is_fixdec_family(BroadphaseBackend b)
{
    switch (b) {
    case BroadphaseBackend::fixdec_seed:
    case BroadphaseBackend::fixdec: return true;
    case BroadphaseBackend::brute:
    case BroadphaseBackend::dbscan:
    case BroadphaseBackend::spatial_hash:
    case BroadphaseBackend::grid:
    case BroadphaseBackend::fcl:
    case BroadphaseBackend::kdtree: return false;
    }
    return false;
}

struct BroadphaseConfig {
    BroadphaseBackend backend = BroadphaseBackend::fixdec;
    int k = 2;  // FixDeC: R = k * SL_max (seed Fig. 6); tile = (2k+1) x (2k+1)
    // fixdec: the k used while the cloth is dense (the previous call found more than 1.2
    // contacts per particle, until a call finds fewer than 0.95; fixdec.cpp). 0: always k.
    int dense_k = 4;
    int centroid_stride = 0;                     // fixdec-seed: grid stride between centroids (0: 2k+1)
    RadiusMode radius_mode = RadiusMode::tight;  // fixdec
    int threads = 1;                             // backends that can use more than one core
    // fixdec: near-list reuse across calls (a Verlet skin). A tile pass at the inflated distance
    // r (1 + 2 skin) keeps every pair it finds; while no particle has moved more than r skin
    // since, the contacts are exactly the kept pairs still closer than r, so later calls test
    // only those. 0 turns it off (every call is a tile pass).
    double skin = 0.25;
    double dbscan_eps = 0.0;  // dbscan: neighbourhood radius (0: the thickness)
    int dbscan_min_points = 4;
};

// What a backend is given each step. `x` is read-only.
struct BroadphaseInput {
    const Positions* x = nullptr;
    GridTopology grid;
    double thickness = 0.0;          // contact distance r: a pair is a contact when |xi - xj| < r
    int neighbour_rings = 2;         // pairs with Chebyshev grid distance <= rings are never tested
    double max_spring_length = 0.0;  // SL_max of the longest structural/shear spring (the shear one)
};

struct BroadphaseStats {
    // Pair distance tests performed, non-neighbour pairs only: the pairs whose distance the
    // backend computed in any form (fixdec: the float lanes it tested; kdtree: nanoflann's leaf
    // evaluations, both directions; the others: the pairs given to the exact test). Box, sphere
    // and cell tests of groups are not pair tests; fcl's per-pair AABB test is its cull.
    std::uint64_t candidates = 0;
    std::uint64_t clusters = 0;
    std::uint64_t border_clusters = 0;
    std::uint64_t noise_points = 0;
    std::uint64_t bound_violations = 0;  // particles outside their cluster's fixed sphere
};

class Broadphase {
public:
    virtual ~Broadphase() = default;
    virtual std::string_view name() const = 0;
    // Writes the contact pairs into `contacts` (cleared first) sorted ascending by (i, j), and the
    // statistics of this call into `stats`. Must not allocate once `contacts` and the backend's
    // own buffers have grown to the working size (after the first frames).
    virtual void find_contacts(const BroadphaseInput& in, std::vector<ParticlePair>& contacts,
                               BroadphaseStats& stats) = 0;
};

// Throws InputError on invalid options of the backend (k < 1, threads < 1, ...).
std::unique_ptr<Broadphase> make_broadphase(const BroadphaseConfig& config);

// The command-line boundary: the backend named `name` (exact names only), or InputError
// "unknown broadphase backend 'NAME' (valid: brute, fixdec-seed, ...)". The scene parser reads
// the key with read_enum (core/scene/effect_parser.hpp), which gives FILE:LINE:COL.
BroadphaseBackend parse_broadphase_backend(std::string_view name);
// The names in enumerator order, as strings (CLI11's IsMember, the report's sweep).
const std::vector<std::string>& broadphase_names();

// Number of non-neighbour pairs of a grid: what brute force tests (pairs_brute_force).
std::uint64_t count_non_neighbour_pairs(const GridTopology& grid, int neighbour_rings);

}  // namespace fixdec
