// Collects vertices and polygons while a reader scans a file and turns them into a Mesh:
// polygons are fan-triangulated, repeated-index triangles are counted (and kept).
#pragma once

#include "oracle/mesh_io/mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fixdec::oracle::mesh_io {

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

    // A polygon of >= 3 valid vertex indices, split into the fan (v0, vi, vi+1).
    void add_polygon(std::span<const std::uint32_t> v)
    {
        for (std::size_t i = 1; i + 1 < v.size(); ++i) {
            const Triangle t{v[0], v[i], v[i + 1]};
            if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++m_repeated;
            m_faces.push_back(t);
        }
    }
    std::size_t triangle_count() const { return m_faces.size(); }

    Mesh finish()
    {
        Mesh mesh;
        const Eigen::Index n = static_cast<Eigen::Index>(vertex_count());
        mesh.V.resize(3, n);
        for (Eigen::Index i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) mesh.V(k, i) = m_xyz[3 * static_cast<std::size_t>(i) + k];
        mesh.F = std::move(m_faces);
        mesh.faces_with_repeated_vertices = m_repeated;
        return mesh;
    }

private:
    std::vector<double> m_xyz;
    std::vector<Triangle> m_faces;
    std::uint64_t m_repeated = 0;
};

} // namespace fixdec::oracle::mesh_io
