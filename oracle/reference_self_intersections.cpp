#include "oracle/reference_self_intersections.hpp"

#include "oracle/details/adjacency_rule.hpp"
#include "oracle/mesh_validation.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>

namespace fixdec::oracle {

ReferenceIntersections reference_self_intersections(const Positions& V, const std::vector<Triangle>& F)
{
    using K = CGAL::Exact_predicates_exact_constructions_kernel;
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;
    validate_mesh(V, F);
    std::vector<K::Point_3> P;
    P.reserve(static_cast<std::size_t>(V.cols()));
    for (Eigen::Index i = 0; i < V.cols(); ++i) P.emplace_back(V(0, i), V(1, i), V(2, i));

    ReferenceIntersections r;
    std::vector<Box> boxes;
    std::vector<char> degenerate(F.size(), 0);
    boxes.reserve(F.size());
    for (std::uint32_t t = 0; t < F.size(); ++t) {
        const Triangle& f = F[t];
        const K::Triangle_3 tri(P[f[0]], P[f[1]], P[f[2]]);
        // Repeated indices are collinear too.
        if (tri.is_degenerate()) {
            r.degenerate.push_back(t);
            degenerate[t] = 1;
        }
        boxes.emplace_back(tri.bbox(), t);
    }
    const auto point = [&](std::uint32_t i) -> const K::Point_3& { return P[i]; };
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
        const std::uint32_t a = std::min(x.info(), y.info()), b = std::max(x.info(), y.info());
        const bool hit =
            degenerate[a] || degenerate[b]
                ? rule::collapsed_pair_intersects<K>(F[a], degenerate[a] != 0, F[b], degenerate[b] != 0, point)
                : rule::triangles_intersect<K>(F[a], F[b], point);
        if (hit) r.pairs.emplace_back(a, b);
    });
    std::sort(r.pairs.begin(), r.pairs.end());
    return r;
}

}  // namespace fixdec::oracle
