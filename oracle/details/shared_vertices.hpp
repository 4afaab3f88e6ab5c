// Which vertices two triangles share by index: the case split of the adjacency rule
// (adjacency_rule.hpp), of the cgal oracle's filter in front of it (triangle_intersections.cpp)
// and of the planar rule (planar_rule.hpp).
#pragma once

#include "core/types.hpp"

namespace fixdec::oracle {

struct SharedVertices {
    int count = 0;  // how many vertices of a are in b
    // count 1: the shared vertex's position in a and in b; count 2: the unshared vertex's.
    int ia = -1, ib = -1;
};

inline SharedVertices shared_vertices(const Triangle& a, const Triangle& b)
{
    SharedVertices s;
    int in_b[3];  // per vertex of a: its position in b, -1 when not shared
    for (int i = 0; i < 3; ++i) {
        in_b[i] = a[i] == b[0] ? 0 : a[i] == b[1] ? 1 : a[i] == b[2] ? 2 : -1;
        if (in_b[i] >= 0) ++s.count;
    }
    if (s.count == 1) {
        s.ia = in_b[0] >= 0 ? 0 : in_b[1] >= 0 ? 1 : 2;
        s.ib = in_b[s.ia];
    } else if (s.count == 2) {
        s.ia = in_b[0] < 0 ? 0 : in_b[1] < 0 ? 1 : 2;
        s.ib = 3 - in_b[(s.ia + 1) % 3] - in_b[(s.ia + 2) % 3];
    }
    return s;
}

}  // namespace fixdec::oracle
