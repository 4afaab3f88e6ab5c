// Shared helpers of the broad-phase tests: inputs from configurations, one backend run, and the
// invariants every result must satisfy.
#pragma once

#include "core/broadphase/broadphase.hpp"
#include "core/cloth/synthetic_configurations.hpp"
#include "support/backend_params.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace fixdec::test {

inline BroadphaseInput input_of(const SyntheticConfiguration& c)
{
    BroadphaseInput in;
    in.x = &c.x;
    in.grid = c.grid;
    in.thickness = c.thickness;
    in.neighbour_rings = c.neighbour_rings;
    in.max_spring_length = c.max_spring_length;
    return in;
}

struct RunResult {
    std::vector<ParticlePair> contacts;
    BroadphaseStats stats;
};

inline RunResult run_backend(const BroadphaseConfig& config, const BroadphaseInput& in)
{
    RunResult result;
    make_broadphase(config)->find_contacts(in, result.contacts, result.stats);
    return result;
}

inline RunResult run_backend(BroadphaseBackend backend, const BroadphaseInput& in)
{
    BroadphaseConfig config;
    config.backend = backend;
    return run_backend(config, in);
}

// Sorted strictly ascending, canonical (i < j), no neighbour pairs, and as many tests as contacts
// at least.
inline void expect_well_formed(const RunResult& r, const BroadphaseInput& in, const std::string& what)
{
    for (std::size_t k = 0; k < r.contacts.size(); ++k) {
        const ParticlePair& p = r.contacts[k];
        ASSERT_LT(p.i, p.j) << what;
        ASSERT_LT(p.j, in.grid.size()) << what;
        ASSERT_FALSE(in.grid.are_neighbours(p.i, p.j, in.neighbour_rings)) << what << ": neighbour pair reported";
        if (k > 0) {
            ASSERT_LT(r.contacts[k - 1], p) << what << ": not sorted or duplicated";
        }
    }
    EXPECT_GE(r.stats.candidates, r.contacts.size()) << what;
    EXPECT_LE(r.stats.candidates, count_non_neighbour_pairs(in.grid, in.neighbour_rings) * 4) << what;
}

// The first pair that differs, for a readable failure.
inline std::string first_difference(const std::vector<ParticlePair>& got, const std::vector<ParticlePair>& want)
{
    std::size_t k = 0;
    while (k < got.size() && k < want.size() && got[k] == want[k]) ++k;
    auto show = [](const std::vector<ParticlePair>& v, std::size_t i) {
        return i < v.size() ? "(" + std::to_string(v[i].i) + ", " + std::to_string(v[i].j) + ")" : std::string("end");
    };
    return "got " + std::to_string(got.size()) + " pairs, brute force " + std::to_string(want.size()) +
           "; first difference at " + std::to_string(k) + ": got " + show(got, k) + ", brute " + show(want, k);
}

}  // namespace fixdec::test
