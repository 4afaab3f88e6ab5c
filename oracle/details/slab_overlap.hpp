// The box search of aabb_grid.hpp over the threads of a WorkerPool: the boxes are cut into one
// slab per thread along the axis of their largest spread, at quantiles of their lower bounds
// s_1 < ... < s_{T-1} (s_0 = -inf, s_T = +inf). Slab k holds every box with lo < s_{k+1} and
// hi >= s_k, and keeps a pair it finds only when the larger of the two lower bounds m lies in
// [s_k, s_{k+1}). Every overlapping pair has m <= both upper bounds, so both boxes are in the one
// slab whose range holds m, which alone keeps it: the same set of pairs as
// OverlapFinder::self_pairs, each once, whatever the cuts (they only balance the work).
#pragma once

#include "oracle/aabb_grid.hpp"
#include "oracle/details/worker_pool.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fixdec::oracle {

class SlabOverlapFinder {
public:
    // Every (i, j), i < j, whose boxes overlap, each once, into `out` (cleared first), in an order
    // that depends only on the input and pool.threads() (with one thread: OverlapFinder's).
    // Buffers are kept from one call to the next.
    void self_pairs(const std::vector<Aabb>& boxes, std::vector<IndexPair>& out, WorkerPool& pool);

private:
    struct Slab {
        std::vector<Aabb> boxes;
        std::vector<std::uint32_t> ids;  // the index in the caller's vector of each box
        std::vector<IndexPair> pairs;    // kept pairs, as the caller's indices
        OverlapFinder finder;
    };
    OverlapFinder m_single;
    std::vector<Slab> m_slabs;
    std::vector<double> m_sample;  // lower bounds the cuts are taken from
    std::vector<double> m_cuts;    // s_0 .. s_T
};

}  // namespace fixdec::oracle
