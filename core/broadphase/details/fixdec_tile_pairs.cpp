#include "core/broadphase/details/fixdec_tile_pairs.hpp"

#include <algorithm>

namespace fixdec::broadphase_backends::fixdec_details {

void TilePairSearch::reserve(std::size_t tiles)
{
    m_pairs.reserve(tiles * 27);
    m_normal.reserve(tiles);
    m_big.reserve(tiles);
}

void TilePairSearch::find(const TileLayout& layout, double r)
{
    const std::vector<Tile>& tiles = layout.tiles();
    const std::size_t count = tiles.size();
    m_pairs.clear();
    m_border.assign(count, 0);
    double max_radius = 0.0;
    m_normal.clear();
    m_big.clear();
    for (std::uint32_t t = 0; t < count; ++t) {
        if (tiles[t].big) {
            m_big.push_back(t);
        } else {
            m_normal.push_back(t);
            max_radius = std::max(max_radius, tiles[t].radius);
        }
    }
    auto overlap = [&](std::uint32_t a, std::uint32_t b) {
        const Tile& ta = tiles[a];
        const Tile& tb = tiles[b];
        for (int k = 0; k < 3; ++k)
            if (ta.wlo[k] > tb.whi[k] || tb.wlo[k] > ta.whi[k]) return;
        const double reach = (ta.radius + tb.radius + r) * (1.0 + 0x1p-30);
        if ((ta.c - tb.c).squaredNorm() >= reach * reach) return;
        m_pairs.push_back({std::min(a, b), std::max(a, b)});
        m_border[a] = m_border[b] = 1;
    };
    if (!m_normal.empty()) {
        Vec3 origin = tiles[m_normal[0]].c;
        for (std::uint32_t t : m_normal) origin = origin.cwiseMin(tiles[t].c);
        const double cell = (2.0 * max_radius + r) * (1.0 + 0x1p-20);
        m_centres.build(static_cast<std::uint32_t>(m_normal.size()), origin, cell,
                        [&](std::uint32_t k) { return tiles[m_normal[k]].c; });
        const auto& order = m_centres.order();
        m_centres.for_each_forward_cell_pair([&](std::uint32_t ca, std::uint32_t cb) {
            for (std::uint32_t sa = m_centres.begin(ca); sa < m_centres.end(ca); ++sa)
                for (std::uint32_t sb = (ca == cb ? sa + 1 : m_centres.begin(cb)); sb < m_centres.end(cb); ++sb)
                    overlap(m_normal[order[sa]], m_normal[order[sb]]);
        });
    }
    for (std::size_t g = 0; g < m_big.size(); ++g) {
        for (std::uint32_t t : m_normal) overlap(m_big[g], t);
        for (std::size_t h = g + 1; h < m_big.size(); ++h) overlap(m_big[g], m_big[h]);
    }
    for (std::uint32_t t = 0; t < count; ++t)
        if (tiles[t].self_test && layout.shape(tiles[t]).has_pairs) m_pairs.push_back({t, t});
}

}  // namespace fixdec::broadphase_backends::fixdec_details
