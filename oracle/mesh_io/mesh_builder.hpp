// Collects vertices and polygons while a reader scans a file and turns them into a Mesh:
// polygons are fan-triangulated. A polygon that names a vertex twice is refused (the reader
// reports it as bad input), so every triangle of a Mesh has three distinct indices.
#pragma once

#include "oracle/mesh_io/mesh.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace fixdec::oracle::mesh_io {

// Two corners of one polygon (positions in its index list, counting from 0) that name the same
// vertex; `second` is the later one, where a reader reports the error.
struct RepeatedCorner {
    std::size_t first = 0;
    std::size_t second = 0;
};

// "face F names vertex I twice (corners A and B, counting from 0): ..." for the reader's error;
// `face` counts faces (polygons) in file order from 0, `vertex` is the index as the file numbers
// vertices (from 1 in OBJ, from 0 in OFF and PLY).
inline std::string repeated_corner_message(std::uint64_t face, std::int64_t vertex, const RepeatedCorner& r)
{
    return "face " + std::to_string(face) + " names vertex " + std::to_string(vertex) + " twice (corners " +
           std::to_string(r.first) + " and " + std::to_string(r.second) +
           ", counting from 0): a face needs distinct vertices";
}

class MeshBuilder {
public:
    // Capacity hints must already be bounded by the file size (never an unchecked header count).
    void reserve(std::size_t vertices, std::size_t triangles)
    {
        m_xyz.reserve(3 * vertices);
        m_faces.reserve(triangles);
    }
    void add_vertex(double x, double y, double z)
    {
        m_xyz.push_back(x);
        m_xyz.push_back(y);
        m_xyz.push_back(z);
    }
    std::size_t vertex_count() const { return m_xyz.size() / 3; }

    // A polygon of >= 3 valid vertex indices, split into the fan (v0, vi, vi+1). When two of its
    // corners name the same vertex nothing is added and the pair of corners is returned (the
    // one whose later corner comes first), for the reader to report with the file position.
    [[nodiscard]] std::optional<RepeatedCorner> add_polygon(std::span<const std::uint32_t> v)
    {
        if (const auto r = repeated_corner(v)) return r;
        for (std::size_t i = 1; i + 1 < v.size(); ++i) m_faces.push_back(Triangle{v[0], v[i], v[i + 1]});
        ++m_polygons;
        return std::nullopt;
    }
    std::size_t triangle_count() const { return m_faces.size(); }
    // Polygons added so far: the index of the next face in file order.
    std::uint64_t polygon_count() const { return m_polygons; }

    Mesh finish()
    {
        Mesh mesh;
        const Eigen::Index n = static_cast<Eigen::Index>(vertex_count());
        mesh.V.resize(3, n);
        for (Eigen::Index i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) mesh.V(k, i) = m_xyz[3 * static_cast<std::size_t>(i) + k];
        mesh.F = std::move(m_faces);
        return mesh;
    }

private:
    std::optional<RepeatedCorner> repeated_corner(std::span<const std::uint32_t> v)
    {
        if (v.size() == 3) {  // the common case, without the scratch sort
            if (v[0] == v[1]) return RepeatedCorner{0, 1};
            if (v[0] == v[2]) return RepeatedCorner{0, 2};
            if (v[1] == v[2]) return RepeatedCorner{1, 2};
            return std::nullopt;
        }
        // (index, corner) sorted: equal indices become neighbours, in corner order.
        m_scratch.clear();
        for (std::size_t c = 0; c < v.size(); ++c) m_scratch.emplace_back(v[c], c);
        std::sort(m_scratch.begin(), m_scratch.end());
        std::optional<RepeatedCorner> best;
        for (std::size_t k = 1; k < m_scratch.size(); ++k)
            if (m_scratch[k].first == m_scratch[k - 1].first && (!best || m_scratch[k].second < best->second))
                best = RepeatedCorner{m_scratch[k - 1].second, m_scratch[k].second};
        return best;
    }

    std::vector<double> m_xyz;
    std::vector<Triangle> m_faces;
    std::uint64_t m_polygons = 0;
    std::vector<std::pair<std::uint32_t, std::size_t>> m_scratch;
};

}  // namespace fixdec::oracle::mesh_io
