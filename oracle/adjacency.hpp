// The topological relation of two triangles of one mesh, by their vertex indices: no shared
// vertex, one shared vertex, or a shared edge (two or three shared indices: a duplicated face
// counts as a shared edge). The adjacency rule (exact_triangle_test.hpp) decides each class its
// own way; penetration records and certificates name the class.
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <string>

namespace fixdec::oracle {

enum class Adjacency { disjoint, shared_vertex, shared_edge };
const char* adjacency_name(Adjacency a);
// What a penetration record's detail says: "intersecting triangles; adjacency: no shared vertex"
// (shared vertex, shared edge).
std::string penetration_detail(Adjacency a);

// Topological relation of two triangles by their vertex indices.
Adjacency adjacency_of(const Triangle& a, const Triangle& b);

struct AdjacencyCounts {
    std::uint64_t disjoint = 0;
    std::uint64_t shared_vertex = 0;
    std::uint64_t shared_edge = 0;
};

}  // namespace fixdec::oracle
