// FixDeC's near list (a Verlet skin, BroadphaseConfig::skin) and its back-off rule.
//
// A tile pass at the inflated distance r' = r (1 + 2 skin) keeps every pair it finds and the
// positions; while no particle has moved more than (r' - r) / 2 = r skin since, no kept-out pair
// can have come closer than r (triangle inequality), so the contacts are exactly the kept pairs
// still closer than r and a call tests only those.
//
// Back-off. A list that served fewer than two calls did not pay for its wider pass: plain passes
// for a while (1, 2, 4 ... 16 calls), then the skin is tried again. And a new list is built only
// when, at the last call's pace, it would outlive two more calls (in a crumpling frame particles
// move ~3 r a substep and every list was dropped at once).
#pragma once

#include "core/broadphase/broadphase.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace fixdec::broadphase_backends::fixdec_details {

enum class NearListAction {
    reuse,       // the kept list holds: filter it
    plain_pass,  // a tile pass at r, no list
    build,       // a tile pass at r (1 + 2 skin) that keeps its pairs
};

// The back-off rule alone: what a call does, given whether a list was valid, whether it still
// holds, the largest displacement since the previous call (`step`) and r skin.
class NearListRule {
public:
    static constexpr int kMaxBackoff = 16;

    NearListAction next(bool valid, bool holds, double step, double skin_r)
    {
        if (holds) {
            ++m_reuses;
            return NearListAction::reuse;
        }
        if (valid) {
            const bool paid = m_reuses >= 2;
            m_backoff = paid ? 0 : std::min(std::max(1, 2 * m_backoff), kMaxBackoff);
            m_plain_left = m_backoff;
        }
        if (m_plain_left > 0) {
            --m_plain_left;
            return NearListAction::plain_pass;
        }
        if (2.0 * step > skin_r) return NearListAction::plain_pass;
        m_reuses = 0;
        return NearListAction::build;
    }

private:
    int m_reuses = 0, m_backoff = 0, m_plain_left = 0;
};

class NearList {
public:
    explicit NearList(double skin) : m_skin(skin) {}

    // Room for the kept pairs.
    void reserve(std::size_t pairs) { m_pairs.reserve(pairs); }
    // Drops the list (a call with no possible contact).
    void invalidate() { m_valid = false; }

    // One scan of the positions (validating each when a list is kept: InputError naming
    // `backend`), then the rule's decision. Keeps the positions for the next call's step.
    NearListAction decide(const BroadphaseInput& in, std::string_view backend);

    // The distance of the pass that builds a list at contact distance r.
    double build_distance(double r) const { return r * (1.0 + 2.0 * m_skin); }
    // The pairs of the build pass go here (sorted)...
    std::vector<ParticlePair>& pairs() { return m_pairs; }
    // ...then keep() records the positions and the tile statistics of that pass.
    void keep(const BroadphaseInput& in, double r_near, const BroadphaseStats& stats);

    // The kept pairs still closer than r (in.thickness): the contacts, in sorted order; adds the
    // kept pairs to candidates.
    void filter(const BroadphaseInput& in, std::vector<ParticlePair>& contacts, BroadphaseStats& stats) const;
    // The tile statistics of the list's pass (clusters, border clusters, noise points).
    void restore_stats(BroadphaseStats& stats) const;

    bool valid() const { return m_valid; }

private:
    // Whether the kept list holds: same grid, thickness and bound, and no particle farther than
    // the allowance from its position at the list's pass. `step`: the largest displacement since
    // the previous call (0 on the first call, or after the particle count changed).
    bool holds(const BroadphaseInput& in, double& step, std::string_view backend);

    double m_skin;
    NearListRule m_rule;
    Positions m_ref;                    // positions at the last near-list pass
    Positions m_last;                   // positions at the last call (with the skin on)
    std::vector<ParticlePair> m_pairs;  // non-neighbour pairs closer than r (1 + 2 skin) then, sorted
    bool m_valid = false;
    double m_r = 0.0, m_spring = 0.0, m_allowance = 0.0;
    int m_nx = -1, m_ny = -1, m_rings = -1;
    std::uint64_t m_clusters = 0, m_border = 0, m_noise = 0;
};

}  // namespace fixdec::broadphase_backends::fixdec_details
