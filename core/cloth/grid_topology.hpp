// Index arithmetic of an nx x ny particle grid (row-major: index = j * nx + i).
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <cstdlib>
#include <vector>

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

// Two triangles per grid quad, counter-clockwise seen from the cloth's normal, quads row by row:
// the engine's cloth triangles (core/cloth/cloth.cpp) and every synthetic cloth's.
inline std::vector<Triangle> grid_triangles(const GridTopology& g)
{
    std::vector<Triangle> t;
    if (g.nx > 1 && g.ny > 1) t.reserve(2 * static_cast<std::size_t>(g.nx - 1) * static_cast<std::size_t>(g.ny - 1));
    for (int j = 0; j + 1 < g.ny; ++j)
        for (int i = 0; i + 1 < g.nx; ++i) {
            const std::uint32_t a = g.index(i, j), b = g.index(i + 1, j), c = g.index(i + 1, j + 1),
                                d = g.index(i, j + 1);
            t.push_back({a, b, c});
            t.push_back({a, c, d});
        }
    return t;
}

}  // namespace fixdec
