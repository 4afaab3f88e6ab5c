// The oracles' own broad phase: every pair of closed axis-aligned boxes that overlap (touching
// counts), found with a uniform grid and reported exactly once. It is conservative by
// construction: two boxes that overlap always share the grid cell that holds the lower corner
// of their intersection (cell indices are a monotone function of the coordinate), and the pair is
// reported only from that cell. The overlap test itself is exact (double comparisons of the
// given bounds), so no pair is lost to rounding; callers that inflate boxes round outward
// (inflated()).
#pragma once

#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace fixdec::oracle {

struct Aabb {
    std::array<double, 3> lo{0, 0, 0};
    std::array<double, 3> hi{0, 0, 0};

    bool overlaps(const Aabb& o) const
    {
        return lo[0] <= o.hi[0] && o.lo[0] <= hi[0] && lo[1] <= o.hi[1] && o.lo[1] <= hi[1] &&
               lo[2] <= o.hi[2] && o.lo[2] <= hi[2];
    }
};

// The box of the given points.
Aabb aabb_of(const Vec3& a);
Aabb aabb_of(const Vec3& a, const Vec3& b);
Aabb aabb_of(const Vec3& a, const Vec3& b, const Vec3& c);
// The box grown by `r >= 0` on every side, rounded outward so that it contains every point
// within exact distance r of the original box along each axis.
Aabb inflated(const Aabb& box, double r);

using IndexPair = std::pair<std::uint32_t, std::uint32_t>;

// Every (i, j), i < j, whose boxes overlap; each pair once, in an order that depends only on the
// input (not sorted: the callers sort their much smaller results).
std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& boxes);
// Every (i, j), i indexing `a` and j indexing `b`, whose boxes overlap; each pair once.
std::vector<IndexPair> overlapping_pairs(const std::vector<Aabb>& a, const std::vector<Aabb>& b);

} // namespace fixdec::oracle
