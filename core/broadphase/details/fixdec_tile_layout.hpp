// FixDeC's tile layout: how a grid's particles are grouped into tiles, each with a sphere and a
// box that bound its members, measured anew each call.
//
// Tiles. Odd (2k+1) x (2k+1) tiles partition the grid (the last row/column of tiles is clipped);
// each tile's sphere is centred on its middle particle. Every member lies within Chebyshev
// distance k of the centre, hence within k * SL_max while strain limiting holds.
//
// Radius. "fixed": R = k * SL_max (seed Fig. 6). "tight": R = the largest member-centre distance,
// measured in the same pass as the bound check. A member beyond k * SL_max is a bound violation
// (counted in both modes); in fixed mode the sphere of a violating tile grows to its measured
// radius, so both modes stay exact even when strain limiting fails. Tight mode's result does not
// depend on SL_max at all (only the statistics, and which tiles are treated as big). Positions
// are validated in the same pass (the first invalid one per tile is recorded).
//
// Duos. A tile's member slots follow the Z order of their grid coordinates, so slots 2q and
// 2q + 1 (a duo) are neighbouring particles and a group of four slots is a 2 x 2 patch wherever
// the tile's shape allows (elsewhere a duo is merely close on the grid: only the tightness of its
// bound depends on this, never the result).
//
// Float soundness. Local coordinates are (x - c) / r rounded to float, relative error <= 2^-23.9
// of the tile radius; a tile with R / r above 2^40 is `wide` and its pairs run in double.
#pragma once

#include "core/broadphase/details/fixdec_constants.hpp"
#include "core/broadphase/details/fixdec_lanes.hpp"
#include "core/cloth/grid_topology.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fixdec::broadphase_backends::fixdec_details {

struct Tile {
    Vec3 c = Vec3::Zero();               // centre particle's position
    double radius = 0.0;                 // sphere radius (absolute), an upper bound of every member distance
    float rn = 0.0f;                     // radius / r, rounded up
    std::array<float, 3> lo{}, hi{};     // bounding box of the members' local coordinates (units of r)
    std::array<double, 3> wlo{}, whi{};  // world box inflated by r / 2 (and the float error)
    std::uint32_t slot = 0;              // first member slot
    std::uint32_t count = 0;
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0;  // inclusive grid ranges
    bool wide = false;
    bool big = false;         // radius above k * SL_max: tested against every tile
    bool self_test = false;   // the tile may touch itself: its non-neighbour pairs are tested
    std::uint32_t shape = 0;  // index of its TileShape
};

// The slot order of a width x height tile's members and the lane masks of its member pairs
// farther apart than the rings; one per tile shape.
struct TileShape {
    int width, height, rings;
    bool has_pairs;                                  // any member pair farther apart than the rings
    std::vector<std::array<std::uint8_t, 2>> order;  // local (i, j) of each member slot
    // Row u (groups of four slots, (n + 3) / 4 per row): the slots v > u farther apart from u
    // than the rings, as 4-bit lane masks; what a tile tests against itself.
    std::vector<std::uint8_t> lanes;
};

// Axis-aligned box of float local coordinates.
struct Box {
    std::array<float, 3> lo, hi;
    static Box empty() { return Box{{kFar, kFar, kFar}, {-kFar, -kFar, -kFar}}; }
    void merge(const Box& o)
    {
        lo = {std::min(lo[0], o.lo[0]), std::min(lo[1], o.lo[1]), std::min(lo[2], o.lo[2])};
        hi = {std::max(hi[0], o.hi[0]), std::max(hi[1], o.hi[1]), std::max(hi[2], o.hi[2])};
    }
    void add(float x, float y, float z)
    {
        lo = {std::min(lo[0], x), std::min(lo[1], y), std::min(lo[2], z)};
        hi = {std::max(hi[0], x), std::max(hi[1], y), std::max(hi[2], z)};
    }
    // Farther apart than `reach` on some axis (empty boxes are apart from everything).
    bool apart(const Box& o, float reach) const
    {
        for (int k = 0; k < 3; ++k)
            if (o.lo[k] > hi[k] + reach || o.hi[k] < lo[k] - reach) return true;
        return false;
    }
};

// What one call measures the tiles with.
struct TileScale {
    double r = 0.0;             // contact distance of the pass
    double inv_r = 0.0;         // 1 / r
    double fixed_radius = 0.0;  // k * SL_max
    bool tight = true;          // radius mode
};

// The bound: a member farther than k * SL_max (fixed_radius) from its tile's centre particle.
// `sq` is the computed |xp - c|^2; above `suspect` the exact comparison decides (the filter of
// exact_distance.hpp is 2^-48 wide).
bool violates_bound(const Vec3& xp, const Vec3& c, double sq, double fixed_radius);

class TileLayout {
public:
    explicit TileLayout(int k) : m_k(k) {}

    // Tile rectangles, member slots, the members' grid coordinates and ids: all fixed for a
    // grid, so rebuilt only when the grid or the rings change. Returns whether it was rebuilt.
    bool build(const GridTopology& g, int rings);

    // Centre, radius, bound check, local float coordinates and boxes of tile `index` (and its duo
    // boxes when it may touch itself). Thread-safe across distinct tiles.
    void measure(std::size_t index, const Positions& x, const TileScale& scale);

    // The first particle with an invalid position among the tiles (kNoParticle: none), and the
    // bound violations, as of the last measure() of every tile.
    std::uint32_t first_bad_particle() const;
    std::uint64_t bound_violations() const;
    // The bound check of measure() on positions `x` without measuring anything (for calls that
    // make no tile pass).
    std::uint64_t count_bound_violations(const Positions& x, double fixed_radius) const;

    std::size_t size() const { return m_tiles.size(); }
    const std::vector<Tile>& tiles() const { return m_tiles; }
    const Tile& tile(std::size_t t) const { return m_tiles[t]; }
    const TileShape& shape(const Tile& t) const { return m_shapes[t.shape]; }
    std::uint32_t centre_particle(const Tile& t) const
    {
        return m_grid.index(t.i0 + (t.i1 - t.i0) / 2, t.j0 + (t.j1 - t.j0) / 2);
    }
    // Particle id of a member slot.
    std::uint32_t particle(std::uint32_t slot) const { return m_id[slot]; }
    std::uint32_t slot_stride() const { return m_slot_stride; }
    std::uint32_t duo_stride() const { return m_duo_stride; }
    const GridTopology& grid() const { return m_grid; }
    int rings() const { return m_rings; }

    // Per tile, one block of kFields float arrays of slot_stride() entries each: the local
    // coordinates (units of r) and the grid coordinates of its members, contiguous so that a
    // tile pair touches few cache lines.
    const float* fields(const Tile& t) const { return m_float.data() + static_cast<std::size_t>(t.slot) * kFields; }
    TileLanes lanes(const Tile& t) const
    {
        const float* f = fields(t);
        return TileLanes{
            f,      f + m_slot_stride, f + 2 * m_slot_stride, f + kGi * m_slot_stride, f + kGj * m_slot_stride, t.slot,
            t.count};
    }
    TileDuos duos(const Tile& t) const
    {
        return TileDuos{m_duo.data() + static_cast<std::size_t>(t.slot / m_slot_stride) * m_duo_stride * kDuoFields,
                        m_duo_stride};
    }

private:
    std::uint32_t shape_index(int width, int height);
    float* fields(const Tile& t) { return m_float.data() + static_cast<std::size_t>(t.slot) * kFields; }
    float* duo_boxes(const Tile& t)
    {
        return m_duo.data() + static_cast<std::size_t>(t.slot / m_slot_stride) * m_duo_stride * kDuoFields;
    }

    int m_k;
    GridTopology m_grid{-1, -1};
    int m_rings = -1;
    std::vector<Tile> m_tiles;
    std::vector<TileShape> m_shapes;
    std::uint32_t m_slot_stride = 0;
    std::vector<float> m_float;
    std::uint32_t m_duo_stride = 0;
    std::vector<float> m_duo;  // per tile, the boxes of its duos (see TileDuos)
    std::vector<std::uint32_t> m_id;
    std::vector<std::uint32_t> m_tile_violations;
    std::vector<std::uint32_t> m_tile_bad;  // per tile, its first particle with an invalid position
};

}  // namespace fixdec::broadphase_backends::fixdec_details
