#include "core/broadphase/details/fixdec_tile_pairs.hpp"

#include <algorithm>

namespace fixdec::broadphase_backends::fixdec_details {

namespace {

// a and b (tiles) into `pairs` and `border` when their boxes and spheres overlap (inlined into
// the cell loop, as the lambda of the one-part search was; out of line it showed in perf).
[[gnu::always_inline]] inline void test_pair(const std::vector<Tile>& tiles, double r, std::uint32_t a, std::uint32_t b,
                                             std::vector<ParticlePair>& pairs, std::vector<char>& border)
{
    const Tile& ta = tiles[a];
    const Tile& tb = tiles[b];
    for (int k = 0; k < 3; ++k)
        if (ta.wlo[k] > tb.whi[k] || tb.wlo[k] > ta.whi[k]) return;
    const double reach = (ta.radius + tb.radius + r) * (1.0 + 0x1p-30);
    if ((ta.c - tb.c).squaredNorm() >= reach * reach) return;
    pairs.push_back({std::min(a, b), std::max(a, b)});
    border[a] = border[b] = 1;
}

}  // namespace

void TilePairSearch::reserve(std::size_t tiles)
{
    m_pairs.reserve(tiles * 27);
    m_normal.reserve(tiles);
    m_big.reserve(tiles);
    for (Part& part : m_parts) {
        part.pairs.reserve(tiles * 27);
        part.border.reserve(tiles);
    }
}

void TilePairSearch::prepare(const TileLayout& layout, double r, std::size_t parts)
{
    const std::vector<Tile>& tiles = layout.tiles();
    const std::size_t count = tiles.size();
    m_part_count = std::max<std::size_t>(1, parts);
    if (m_parts.size() < m_part_count) {
        const std::size_t had = m_parts.size();
        m_parts.resize(m_part_count);
        for (std::size_t p = had; p < m_part_count; ++p) {
            m_parts[p].pairs.reserve(m_pairs.capacity());
            m_parts[p].border.reserve(m_normal.capacity());
        }
    }
    for (std::size_t p = 0; p < m_part_count; ++p) {
        m_parts[p].pairs.clear();
        m_parts[p].border.assign(count, 0);
    }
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
    if (m_normal.empty()) return;
    Vec3 origin = tiles[m_normal[0]].c;
    for (std::uint32_t t : m_normal) origin = origin.cwiseMin(tiles[t].c);
    const double cell = (2.0 * max_radius + r) * (1.0 + 0x1p-20);
    m_centres.build(static_cast<std::uint32_t>(m_normal.size()), origin, cell,
                    [&](std::uint32_t k) { return tiles[m_normal[k]].c; });
}

void TilePairSearch::find_part(const TileLayout& layout, double r, std::size_t part)
{
    if (m_normal.empty() || part >= m_part_count) return;
    const std::vector<Tile>& tiles = layout.tiles();
    Part& out = m_parts[part];
    const auto n = static_cast<std::uint64_t>(m_normal.size());
    const auto cut = [&](std::size_t p) {
        return m_centres.first_cell_from(static_cast<std::uint32_t>(p * n / m_part_count));
    };
    const std::uint32_t first = cut(part), last = part + 1 == m_part_count ? m_centres.cell_count() : cut(part + 1);
    const auto& order = m_centres.order();
    m_centres.for_each_forward_cell_pair(first, last, [&](std::uint32_t ca, std::uint32_t cb) {
        for (std::uint32_t sa = m_centres.begin(ca); sa < m_centres.end(ca); ++sa)
            for (std::uint32_t sb = (ca == cb ? sa + 1 : m_centres.begin(cb)); sb < m_centres.end(cb); ++sb)
                test_pair(tiles, r, m_normal[order[sa]], m_normal[order[sb]], out.pairs, out.border);
    });
}

void TilePairSearch::finish(const TileLayout& layout, double r)
{
    const std::vector<Tile>& tiles = layout.tiles();
    const std::size_t count = tiles.size();
    // The big tiles' pairs after every cell pair, as in one sweep.
    Part& last = m_parts[m_part_count - 1];
    for (std::size_t g = 0; g < m_big.size(); ++g) {
        for (std::uint32_t t : m_normal) test_pair(tiles, r, m_big[g], t, last.pairs, last.border);
        for (std::size_t h = g + 1; h < m_big.size(); ++h)
            test_pair(tiles, r, m_big[g], m_big[h], last.pairs, last.border);
    }
    m_pairs.clear();
    m_border.assign(count, 0);
    for (std::size_t p = 0; p < m_part_count; ++p) {
        const Part& part = m_parts[p];
        m_pairs.insert(m_pairs.end(), part.pairs.begin(), part.pairs.end());
        for (std::size_t t = 0; t < count; ++t) m_border[t] |= part.border[t];
    }
    for (std::uint32_t t = 0; t < count; ++t)
        if (tiles[t].self_test && layout.shape(tiles[t]).has_pairs) m_pairs.push_back({t, t});
}

}  // namespace fixdec::broadphase_backends::fixdec_details
