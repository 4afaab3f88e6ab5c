#include "oracle/details/slab_overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fixdec::oracle {

void SlabOverlapFinder::self_pairs(const std::vector<Aabb>& boxes, std::vector<IndexPair>& out, WorkerPool& pool)
{
    const auto slabs = static_cast<std::size_t>(pool.threads());
    if (slabs == 1 || boxes.size() < 2) {
        m_single.self_pairs(boxes, out);
        return;
    }
    // The axis of the largest spread of the lower bounds (NaN bounds are skipped: such a box
    // overlaps nothing and is in no slab's result, as in OverlapFinder), and from the same pass
    // the one-thread search's grid frame: every slab's cells are the one-thread search's, so each
    // box covers the same cells (a slab's own grid would start and size its cells anew: on the
    // accordion's lattice of boxes the one-thread cells happened to hold about a quarter of the
    // entries that the slabs' own did).
    constexpr double inf = std::numeric_limits<double>::infinity();
    BoxSpread spread;
    for (const Aabb& b : boxes) spread.add(b);
    const GridFrame frame = spread.frame();
    const bool framed = frame.cell > 0.0 && std::isfinite(frame.cell) && std::isfinite(frame.origin[0]) &&
                        std::isfinite(frame.origin[1]) && std::isfinite(frame.origin[2]);
    int axis = 0;
    for (int k = 1; k < 3; ++k)
        if (spread.lo_max[k] - spread.lo[k] > spread.lo_max[axis] - spread.lo[axis]) axis = k;
    // Cuts at quantiles of a regular sample of the lower bounds.
    const std::size_t stride = std::max<std::size_t>(1, boxes.size() / 4096);
    m_sample.clear();
    for (std::size_t i = 0; i < boxes.size(); i += stride)
        if (!std::isnan(boxes[i].lo[axis])) m_sample.push_back(boxes[i].lo[axis]);
    m_cuts.assign(slabs + 1, 0.0);
    m_cuts[0] = -inf;
    m_cuts[slabs] = inf;
    for (std::size_t k = 1; k < slabs; ++k) {
        if (m_sample.empty()) {
            m_cuts[k] = inf;
            continue;
        }
        auto nth = m_sample.begin() + static_cast<std::ptrdiff_t>(k * m_sample.size() / slabs);
        std::nth_element(m_sample.begin(), nth, m_sample.end());
        m_cuts[k] = std::max(*nth, m_cuts[k - 1]);
    }
    if (m_slabs.size() < slabs) m_slabs.resize(slabs);

    pool.for_tasks(slabs, [&](std::size_t k) {
        Slab& s = m_slabs[k];
        const double from = m_cuts[k], to = m_cuts[k + 1];
        s.boxes.clear();
        s.ids.clear();
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            const Aabb& b = boxes[i];
            if (b.lo[axis] < to && b.hi[axis] >= from) {
                s.boxes.push_back(b);
                s.ids.push_back(static_cast<std::uint32_t>(i));
            }
        }
        if (framed)
            s.finder.self_pairs(s.boxes, s.pairs, frame);
        else
            s.finder.self_pairs(s.boxes, s.pairs);
        // Local indices ascend with the caller's, so (i < j) stays (i < j).
        std::size_t w = 0;
        for (const auto& [i, j] : s.pairs) {
            const double m = std::max(s.boxes[i].lo[axis], s.boxes[j].lo[axis]);
            if (m >= from) s.pairs[w++] = IndexPair(s.ids[i], s.ids[j]);
        }
        s.pairs.resize(w);
    });

    std::size_t total = 0;
    for (std::size_t k = 0; k < slabs; ++k) total += m_slabs[k].pairs.size();
    out.resize(total);
    pool.for_tasks(slabs, [&](std::size_t k) {
        std::size_t offset = 0;
        for (std::size_t q = 0; q < k; ++q) offset += m_slabs[q].pairs.size();
        std::copy(m_slabs[k].pairs.begin(), m_slabs[k].pairs.end(), out.begin() + static_cast<std::ptrdiff_t>(offset));
    });
}

}  // namespace fixdec::oracle
