#include "oracle/adjacency.hpp"

namespace fixdec::oracle {

const char* adjacency_name(Adjacency a)
{
    switch (a) {
    case Adjacency::disjoint: return "disjoint";
    case Adjacency::shared_vertex: return "shared_vertex";
    case Adjacency::shared_edge: return "shared_edge";
    }
    return "disjoint";
}

std::string penetration_detail(Adjacency a)
{
    switch (a) {
    case Adjacency::disjoint: return "intersecting triangles; adjacency: no shared vertex";
    case Adjacency::shared_vertex: return "intersecting triangles; adjacency: shared vertex";
    case Adjacency::shared_edge: return "intersecting triangles; adjacency: shared edge";
    }
    return "intersecting triangles";
}

Adjacency adjacency_of(const Triangle& a, const Triangle& b)
{
    int shared = 0;
    for (std::uint32_t i : a)
        if (i == b[0] || i == b[1] || i == b[2]) ++shared;
    return shared == 0 ? Adjacency::disjoint : shared == 1 ? Adjacency::shared_vertex : Adjacency::shared_edge;
}

}  // namespace fixdec::oracle
