// Each particle's column and row on the cloth grid, the two numbers every particle backend's
// adjacency exclusion reads. Fixed for a grid topology, so computed once when the topology (or
// the particle count) changes: no division in the per-call path and no allocation after the first
// call. Shared by grid, spatial-hash and kdtree.
#pragma once

#include "core/cloth/grid_topology.hpp"

#include <cstdint>
#include <vector>

namespace fixdec {

class GridCoordinates {
public:
    void update(const GridTopology& g, std::uint32_t n)
    {
        if (g.nx == m_topology.nx && g.ny == m_topology.ny && m_col.size() == n) return;
        m_topology = g;
        m_col.resize(n);
        m_row.resize(n);
        for (std::uint32_t p = 0; p < n; ++p) {
            m_col[p] = g.col(p);
            m_row[p] = g.row(p);
        }
    }
    int col(std::uint32_t p) const { return m_col[p]; }
    int row(std::uint32_t p) const { return m_row[p]; }

private:
    GridTopology m_topology{-1, -1};
    std::vector<int> m_col, m_row;  // per particle id
};

}  // namespace fixdec
