#include "core/broadphase/details/fixdec_tile_layout.hpp"

#include "core/broadphase/input_scan.hpp"
#include "core/geometry/exact_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace fixdec::broadphase_backends::fixdec_details {

bool violates_bound(const Vec3& xp, const Vec3& c, double sq, double fixed_radius)
{
    const double suspect = fixed_radius * fixed_radius * (1.0 - 0x1p-40);
    return sq >= suspect && compare_distance(xp, c, fixed_radius) > 0;
}

bool TileLayout::build(const GridTopology& g, int rings)
{
    if (g.nx == m_grid.nx && g.ny == m_grid.ny && rings == m_rings) return false;
    m_grid = g;
    m_rings = rings;
    const int w = 2 * m_k + 1;
    const int tx = (g.nx + w - 1) / w, ty = (g.ny + w - 1) / w;
    m_slot_stride = static_cast<std::uint32_t>((w * w + 3) / 4 * 4);
    m_tiles.assign(static_cast<std::size_t>(tx) * ty, Tile{});
    const std::size_t slots = m_tiles.size() * m_slot_stride;
    m_float.assign(slots * kFields, kFar);
    // Duo boxes: kDuoFields arrays (lo x, y, z, hi x, y, z) of m_duo_stride per tile; padding
    // duos are empty boxes, which admit nothing.
    m_duo_stride = (m_slot_stride / 2 + 3) / 4 * 4;
    m_duo.assign(m_tiles.size() * m_duo_stride * kDuoFields, kFar);
    for (std::size_t t = 0; t < m_tiles.size(); ++t)
        std::fill_n(m_duo.begin() + static_cast<std::ptrdiff_t>((kDuoFields * t + 3) * m_duo_stride), 3 * m_duo_stride,
                    -kFar);
    m_id.assign(slots, 0u);
    m_tile_violations.assign(m_tiles.size(), 0u);
    m_tile_bad.assign(m_tiles.size(), kNoParticle);
    for (int b = 0; b < ty; ++b)
        for (int a = 0; a < tx; ++a) {
            Tile& t = m_tiles[static_cast<std::size_t>(b) * tx + a];
            t.i0 = a * w;
            t.i1 = std::min(g.nx, t.i0 + w) - 1;
            t.j0 = b * w;
            t.j1 = std::min(g.ny, t.j0 + w) - 1;
            t.count = static_cast<std::uint32_t>((t.i1 - t.i0 + 1) * (t.j1 - t.j0 + 1));
            t.slot = static_cast<std::uint32_t>(static_cast<std::size_t>(b) * tx + a) * m_slot_stride;
            t.shape = shape_index(t.i1 - t.i0 + 1, t.j1 - t.j0 + 1);
            float* f = fields(t);
            const auto& order = m_shapes[t.shape].order;
            std::uint32_t u = 0;
            for (; u < t.count; ++u) {
                const int i = t.i0 + order[u][0], j = t.j0 + order[u][1];
                f[kGi * m_slot_stride + u] = static_cast<float>(i);
                f[kGj * m_slot_stride + u] = static_cast<float>(j);
                m_id[t.slot + u] = g.index(i, j);
            }
            // Padding slots (up to a multiple of 4) keep far coordinates: they fail every
            // float test, and their grid coordinates are far from every member's.
            for (; u < (t.count + 3) / 4 * 4; ++u) f[kGi * m_slot_stride + u] = f[kGj * m_slot_stride + u] = -kFar;
        }
    return true;
}

// The slot order is the Z order of the members' local grid coordinates, so that duos and groups
// of four consecutive members are compact patches of cloth.
std::uint32_t TileLayout::shape_index(int width, int height)
{
    const int rings = m_rings;
    for (std::uint32_t s = 0; s < m_shapes.size(); ++s)
        if (m_shapes[s].width == width && m_shapes[s].height == height && m_shapes[s].rings == rings) return s;
    TileShape shape{width, height, rings, false, {}, {}};
    const auto morton = [](unsigned i, unsigned j) {
        unsigned key = 0;
        for (unsigned bit = 0; bit < 8; ++bit)
            key |= ((i >> bit) & 1u) << (2 * bit) | ((j >> bit) & 1u) << (2 * bit + 1);
        return key;
    };
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i)
            shape.order.push_back({static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(j)});
    std::sort(shape.order.begin(), shape.order.end(),
              [&](const auto& p, const auto& q) { return morton(p[0], p[1]) < morton(q[0], q[1]); });
    const int n = width * height;
    const int groups = (n + 3) / 4;
    shape.lanes.assign(static_cast<std::size_t>(n) * groups, 0);
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b)
            if (std::max(std::abs(shape.order[a][0] - shape.order[b][0]),
                         std::abs(shape.order[a][1] - shape.order[b][1])) > rings) {
                shape.lanes[static_cast<std::size_t>(a) * groups + b / 4] |= static_cast<std::uint8_t>(1u << (b % 4));
                shape.has_pairs = true;
            }
    m_shapes.push_back(std::move(shape));
    return static_cast<std::uint32_t>(m_shapes.size() - 1);
}

void TileLayout::measure(std::size_t index, const Positions& x, const TileScale& scale)
{
    Tile& t = m_tiles[index];
    const double inv_r = scale.inv_r;
    const double fixed_radius = scale.fixed_radius;
    const std::uint32_t* ids = m_id.data() + t.slot;
    t.c = x.col(centre_particle(t));
    m_tile_violations[index] = 0;
    m_tile_bad[index] = kNoParticle;

    // Pass 1: validity, squared distances to the centre and the bound check, one member at a
    // time. An invalid position is reported (find_contacts throws) and takes part in no
    // arithmetic, and none is done with the centre until it is known valid, so no NaN is ever
    // compared and no floating-point exception is raised.
    if (!position_in_range(t.c)) {
        m_tile_bad[index] = centre_particle(t);
        for (std::uint32_t u = 0; u < t.count; ++u)
            if (!position_in_range(x.col(ids[u]))) m_tile_bad[index] = std::min(m_tile_bad[index], ids[u]);
        return;
    }
    double max_sq = 0.0;
    std::uint32_t violations = 0;
    std::uint32_t bad = kNoParticle;
    for (std::uint32_t u = 0; u < t.count; ++u) {
        const Vec3 xp = x.col(ids[u]);
        if (!position_in_range(xp)) {
            bad = std::min(bad, ids[u]);
            continue;
        }
        const double sq = (xp - t.c).squaredNorm();
        max_sq = std::max(max_sq, sq);
        if (violates_bound(xp, t.c, sq, fixed_radius)) ++violations;
    }
    m_tile_bad[index] = bad;
    if (bad != kNoParticle) return;
    // sqrt(fl(|d|^2)) underestimates |d| by at most a few ulps; 2^-40 covers it.
    const double measured = std::sqrt(max_sq) * kRadiusInflation;
    const double fixed = fixed_radius * kRadiusInflation;
    if (scale.tight)
        t.radius = measured;
    else
        t.radius = violations > 0 ? std::max(fixed, measured) : fixed;
    t.big = violations > 0;
    m_tile_violations[index] = violations;
    const double rn = t.radius * inv_r * (1.0 + 0x1p-20);
    t.wide = !(rn <= kWideTile);
    if (t.wide) {
        // Runs in double: no float data, a box that overlaps everything.
        t.rn = 0.0f;
        t.self_test = true;
        for (int k = 0; k < 3; ++k) {
            t.wlo[k] = -std::numeric_limits<double>::max();
            t.whi[k] = std::numeric_limits<double>::max();
        }
        return;
    }
    t.rn = round_up_float(rn);

    // Pass 2 (from cache): float local coordinates, |value| <= rn <= 2^40, and the boxes: the
    // tile box, and those of the members that a non-neighbour pair inside the tile must join:
    // one of them lies in the first width - 1 - rings columns and the other in the last ones
    // (|di| > rings), or likewise for rows.
    const int rings = m_rings;
    const int width = t.i1 - t.i0 + 1, height = t.j1 - t.j0 + 1;
    float* fx = fields(t);
    float* fy = fx + m_slot_stride;
    float* fz = fy + m_slot_stride;
    // Trivially constructed: only the first width / height boxes are set and used.
    std::array<Box, kMaxTileWidth> column_box, row_box;
    for (int i = 0; i < width; ++i) column_box[i] = Box::empty();
    for (int j = 0; j < height; ++j) row_box[j] = Box::empty();
    const auto& order = m_shapes[t.shape].order;
    for (std::uint32_t u = 0; u < t.count; ++u) {
        const int i = order[u][0], j = order[u][1];
        const Vec3 d = (x.col(ids[u]) - t.c) * inv_r;
        const float lx = static_cast<float>(d.x()), ly = static_cast<float>(d.y()), lz = static_cast<float>(d.z());
        fx[u] = lx;
        fy[u] = ly;
        fz[u] = lz;
        column_box[i].add(lx, ly, lz);
        row_box[j].add(lx, ly, lz);
    }
    Box box = Box::empty(), left = Box::empty(), right = Box::empty(), top = Box::empty(), bottom = Box::empty();
    for (int i = 0; i < width; ++i) {
        box.merge(column_box[i]);
        if (i <= width - 2 - rings) left.merge(column_box[i]);
        if (i >= rings + 1) right.merge(column_box[i]);
    }
    for (int j = 0; j < height; ++j) {
        if (j <= height - 2 - rings) top.merge(row_box[j]);
        if (j >= rings + 1) bottom.merge(row_box[j]);
    }
    t.lo = box.lo;
    t.hi = box.hi;
    // Two members closer than r lie in boxes that overlap once each is inflated by r / 2; the
    // float coordinates err by < 2^-23 (rn + 1) units of r and the sums by an ulp of the
    // largest term.
    const double r = scale.r;
    const double margin = r * (0.5 + (t.rn + 1.0) * 0x1p-20);
    for (int k = 0; k < 3; ++k) {
        const double slack =
            margin + (std::fabs(t.c[k]) + r * std::max(std::fabs(box.lo[k]), std::fabs(box.hi[k]))) * 0x1p-50;
        t.wlo[k] = t.c[k] + box.lo[k] * r - slack;
        t.whi[k] = t.c[k] + box.hi[k] * r + slack;
    }
    const float reach = 1.0f + static_cast<float>((2.0 * t.rn + 1.0) * 0x1p-16);
    t.self_test = !left.apart(right, reach) || !top.apart(bottom, reach);
    if (!t.self_test) return;
    // Boxes of the duos (members 2q and 2q + 1, neighbours in the Z order of the slots), for
    // the tile's pairs with itself (tile_tests).
    float* duo = duo_boxes(t);
    for (std::uint32_t q = 0; 2 * q < t.count; ++q) {
        const std::uint32_t v = 2 * q, w = std::min(v + 1, t.count - 1);
        duo[q] = std::min(fx[v], fx[w]);
        duo[m_duo_stride + q] = std::min(fy[v], fy[w]);
        duo[2 * m_duo_stride + q] = std::min(fz[v], fz[w]);
        duo[3 * m_duo_stride + q] = std::max(fx[v], fx[w]);
        duo[4 * m_duo_stride + q] = std::max(fy[v], fy[w]);
        duo[5 * m_duo_stride + q] = std::max(fz[v], fz[w]);
    }
}

std::uint32_t TileLayout::first_bad_particle() const
{
    std::uint32_t first_bad = kNoParticle;
    for (std::uint32_t b : m_tile_bad) first_bad = std::min(first_bad, b);
    return first_bad;
}

std::uint64_t TileLayout::bound_violations() const
{
    std::uint64_t violations = 0;
    for (std::uint32_t v : m_tile_violations) violations += v;
    return violations;
}

std::uint64_t TileLayout::count_bound_violations(const Positions& x, double fixed_radius) const
{
    std::uint64_t violations = 0;
    for (const Tile& t : m_tiles) {
        const Vec3 c = x.col(centre_particle(t));
        const std::uint32_t* ids = m_id.data() + t.slot;
        for (std::uint32_t u = 0; u < t.count; ++u) {
            const Vec3 xp = x.col(ids[u]);
            if (violates_bound(xp, c, (xp - c).squaredNorm(), fixed_radius)) ++violations;
        }
    }
    return violations;
}

}  // namespace fixdec::broadphase_backends::fixdec_details
