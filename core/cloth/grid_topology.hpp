// Index arithmetic of an nx x ny particle grid (row-major: index = j * nx + i).
#pragma once

#include <cstdint>
#include <cstdlib>

namespace fixdec {

struct GridTopology {
    int nx = 0;
    int ny = 0;

    std::uint32_t index(int i, int j) const { return static_cast<std::uint32_t>(j * nx + i); }
    int col(std::uint32_t p) const { return static_cast<int>(p % static_cast<std::uint32_t>(nx)); }
    int row(std::uint32_t p) const { return static_cast<int>(p / static_cast<std::uint32_t>(nx)); }
    std::uint32_t size() const { return static_cast<std::uint32_t>(nx) * static_cast<std::uint32_t>(ny); }

    // Chebyshev distance on the grid: the number of structural/shear springs on the shortest path.
    int chebyshev(std::uint32_t a, std::uint32_t b) const
    {
        const int di = std::abs(col(a) - col(b));
        const int dj = std::abs(row(a) - row(b));
        return di > dj ? di : dj;
    }

    // Topological neighbour rule (documented in README "Self-collision"): two particles whose
    // Chebyshev grid distance is at most `rings` are never a candidate pair. With rings = 2 this
    // excludes every pair joined by a structural, shear or bending spring.
    bool are_neighbours(std::uint32_t a, std::uint32_t b, int rings) const { return chebyshev(a, b) <= rings; }
};

}  // namespace fixdec
