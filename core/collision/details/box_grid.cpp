#include "core/collision/details/box_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fixdec::primitive_details {

namespace {
template <class T>
void make_room(std::vector<T>& v, std::size_t n)
{
    if (n > v.capacity()) v.reserve(std::max(n, 2 * v.capacity()));
}
}  // namespace

void BoxGrid::reserve(std::size_t boxes)
{
    m_begin.reserve(kCellsPerBox * boxes + 65);
    m_fill.reserve(kCellsPerBox * boxes + 65);
    m_items.reserve(4 * boxes);
    m_big.reserve(boxes);
}

void BoxGrid::build(const std::vector<PrimitiveBox>& boxes)
{
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    double extent = 0.0;
    std::size_t counted = 0;
    for (const PrimitiveBox& b : boxes) {
        if (!finite(b)) continue;
        lo = lo.cwiseMin(b.lo);
        hi = hi.cwiseMax(b.hi);
        extent += (b.hi - b.lo).maxCoeff();
        ++counted;
    }
    if (counted == 0) {
        lo = hi = Vec3::Zero();
    }
    double size = counted == 0 ? 1.0 : extent / static_cast<double>(counted);
    for (int k = 0; k < 3; ++k) size = std::max(size, (hi[k] - lo[k]) / 128.0);
    if (!(size > 0.0) || !std::isfinite(size)) size = 1.0;
    m_origin = lo;
    m_inv_cell = 1.0 / size;
    if (!std::isfinite(m_inv_cell) || !(m_inv_cell > 0.0)) m_inv_cell = 1.0;
    const std::size_t limit = kCellsPerBox * boxes.size() + 64;
    std::size_t cells = 0;
    for (int round = 0; round < 64; ++round) {  // the cell edge grows until the cells fit the limit
        for (std::size_t k = 0; k < 3; ++k) {
            const double d = (hi[static_cast<int>(k)] - lo[static_cast<int>(k)]) * m_inv_cell;
            m_dims[k] = d >= 0.0 ? static_cast<int>(std::min(d, 128.0)) + 1 : 1;  // NaN: one cell
        }
        cells = static_cast<std::size_t>(m_dims[0]) * static_cast<std::size_t>(m_dims[1]) *
                static_cast<std::size_t>(m_dims[2]);
        if (cells <= limit) break;
        m_inv_cell *= 0.75;
    }
    if (cells > limit) {  // bounds too wide to shrink (an overflowing extent): one cell
        m_dims = {1, 1, 1};
        cells = 1;
    }
    m_big.clear();
    make_room(m_begin, cells + 1);
    m_begin.assign(cells + 1, 0);
    const auto binned = [&](const PrimitiveBox& b, std::array<int, 3>& l, std::array<int, 3>& h) {
        if (!finite(b)) return false;
        l = this->cells(b.lo);
        h = this->cells(b.hi);
        return span(l, h) <= kMaxCells;
    };
    std::array<int, 3> l{}, h{};
    for (std::uint32_t j = 0; j < boxes.size(); ++j) {
        if (!binned(boxes[j], l, h)) {
            m_big.push_back(j);
            continue;
        }
        for (int z = l[2]; z <= h[2]; ++z)
            for (int y = l[1]; y <= h[1]; ++y)
                for (int x = l[0]; x <= h[0]; ++x) ++m_begin[index(x, y, z) + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) m_begin[c + 1] += m_begin[c];
    make_room(m_items, m_begin[cells]);
    m_items.resize(m_begin[cells]);
    make_room(m_fill, cells);
    m_fill.assign(m_begin.begin(), m_begin.end() - 1);
    for (std::uint32_t j = 0; j < boxes.size(); ++j) {
        if (!binned(boxes[j], l, h)) continue;
        for (int z = l[2]; z <= h[2]; ++z)
            for (int y = l[1]; y <= h[1]; ++y)
                for (int x = l[0]; x <= h[0]; ++x) m_items[m_fill[index(x, y, z)]++] = j;
    }
}

}  // namespace fixdec::primitive_details
