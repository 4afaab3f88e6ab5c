#include "oracle/continuous/crossings.hpp"

#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/rational_point.hpp"
#include "oracle/continuous/separation_filter.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

namespace fixdec::oracle {
namespace {

struct Box {
    Eigen::Array3d lo, hi;
    void extend(const Box& b)
    {
        lo = lo.min(b.lo);
        hi = hi.max(b.hi);
    }
    bool overlaps(const Box& b) const { return (lo <= b.hi).all() && (b.lo <= hi).all(); }
};

// Uniform grid over swept boxes. A box is entered in every cell its [lo, hi] range covers; cell
// indices come from the same monotone floating-point map for lo and hi, so two boxes that share
// a point always share a cell (no broad-phase misses from rounding).
class Grid {
public:
    Grid(const Eigen::Array3d& origin, double cell) : origin_(origin), cell_(cell) {}
    std::int64_t index(double x, int axis) const
    {
        const double q = std::floor((x - origin_[axis]) / cell_);
        return static_cast<std::int64_t>(std::clamp(q, 0.0, double(kMaxIndex)));
    }
    std::uint64_t cells_covered(const Box& b) const
    {
        std::uint64_t n = 1;
        for (int a = 0; a < 3; ++a) n *= std::uint64_t(index(b.hi[a], a) - index(b.lo[a], a) + 1);
        return n;
    }
    template <class Emit>
    void for_each_cell(const Box& b, Emit&& emit) const
    {
        const std::int64_t x0 = index(b.lo[0], 0), x1 = index(b.hi[0], 0);
        const std::int64_t y0 = index(b.lo[1], 1), y1 = index(b.hi[1], 1);
        const std::int64_t z0 = index(b.lo[2], 2), z1 = index(b.hi[2], 2);
        for (std::int64_t x = x0; x <= x1; ++x)
            for (std::int64_t y = y0; y <= y1; ++y)
                for (std::int64_t z = z0; z <= z1; ++z)
                    emit((std::uint64_t(x) << 42) | (std::uint64_t(y) << 21) | std::uint64_t(z));
    }
    static constexpr std::int64_t kMaxIndex = (std::int64_t(1) << 21) - 1;

private:
    Eigen::Array3d origin_;
    double cell_;
};

Grid make_grid(const std::vector<Box>& element_boxes, const std::vector<Box>& all_boxes, const Box& world)
{
    // Cell size: the mean element extent, grown until the total cell coverage is bounded, so one
    // long swept box cannot blow up memory.
    double mean = 0.0;
    for (const auto& b : element_boxes) mean += (b.hi - b.lo).maxCoeff();
    mean /= double(std::max<std::size_t>(element_boxes.size(), 1));
    const double span = (world.hi - world.lo).maxCoeff();
    double cell = std::max(mean, span / double(Grid::kMaxIndex / 2));
    if (!(cell > 0.0)) cell = 1.0;  // every point identical
    const std::uint64_t budget = 64 * std::uint64_t(all_boxes.size()) + 4096;
    for (;;) {
        Grid g(world.lo, cell);
        std::uint64_t total = 0;
        for (const auto& b : all_boxes) {
            total += g.cells_covered(b);
            if (total > budget) break;
        }
        if (total <= budget) return g;
        cell *= 2.0;
    }
}

struct Entry {
    std::uint64_t cell;
    std::uint32_t kind;  // 0 vertex, 1 triangle (vertex-face grid); 0 edge (edge-edge grid)
    std::uint32_t id;
    bool operator<(const Entry& o) const { return std::tie(cell, kind, id) < std::tie(o.cell, o.kind, o.id); }
};

template <class Emit>
void for_each_run(std::vector<Entry>& entries, Emit&& emit)
{
    std::sort(entries.begin(), entries.end());
    for (std::size_t i = 0; i < entries.size();) {
        std::size_t j = i;
        while (j < entries.size() && entries[j].cell == entries[i].cell) ++j;
        emit(i, j);
        i = j;
    }
}

}  // namespace

constexpr double kMaxCoordinate = 1e150;

void check_crossing_input(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F)
{
    if (x_t0.cols() != x_t1.cols())
        throw InputError("find_crossings: the two frames have " + std::to_string(x_t0.cols()) + " and " +
                         std::to_string(x_t1.cols()) + " vertices");
    for (const Positions* x : {&x_t0, &x_t1})
        for (Eigen::Index v = 0; v < x->cols(); ++v) {
            const Vec3 p = x->col(v);
            if (!all_finite(p)) throw InputError("find_crossings: non-finite position of vertex " + std::to_string(v));
            // The grid arithmetic (differences, extents) must not overflow.
            if (!(p.cwiseAbs().maxCoeff() <= kMaxCoordinate))
                throw InputError("find_crossings: vertex " + std::to_string(v) + " lies beyond 1e150 from the origin");
        }
    for (std::size_t f = 0; f < F.size(); ++f)
        for (auto v : F[f])
            if (v >= std::uint64_t(x_t0.cols()))
                throw InputError("find_crossings: triangle " + std::to_string(f) + " refers to vertex " +
                                 std::to_string(v) + " of " + std::to_string(x_t0.cols()));
}

std::vector<Crossing> find_crossings(const Positions& x_t0, const Positions& x_t1, const std::vector<Triangle>& F)
{
    check_crossing_input(x_t0, x_t1, F);
    const std::size_t n = std::size_t(x_t0.cols());
    if (n == 0 || F.empty()) return {};

    // Each mesh edge once, as (low, high); an edge (i, i) of a triangle that repeats a vertex is
    // not an edge (that vertex is still tested against every other triangle).
    std::vector<std::array<std::uint32_t, 2>> edges;
    edges.reserve(3 * F.size());
    for (const auto& t : F)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (a != b) edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

    // Swept boxes: a linear trajectory stays inside the box of its end points.
    std::vector<Box> vbox(n);
    Box world{x_t0.col(0).array(), x_t0.col(0).array()};
    for (std::size_t v = 0; v < n; ++v) {
        vbox[v] = {x_t0.col(v).array().min(x_t1.col(v).array()), x_t0.col(v).array().max(x_t1.col(v).array())};
        world.extend(vbox[v]);
    }
    std::vector<Box> fbox(F.size());
    for (std::size_t f = 0; f < F.size(); ++f) {
        fbox[f] = vbox[F[f][0]];
        fbox[f].extend(vbox[F[f][1]]);
        fbox[f].extend(vbox[F[f][2]]);
    }
    std::vector<Box> ebox(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
        ebox[e] = vbox[edges[e][0]];
        ebox[e].extend(vbox[edges[e][1]]);
    }

    std::vector<Box> all = vbox;
    all.insert(all.end(), fbox.begin(), fbox.end());
    const Grid vf_grid = make_grid(fbox, all, world);
    const Grid ee_grid = make_grid(ebox, ebox, world);

    // Vertex-face candidates: vertex not a corner of the face, boxes overlapping.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> vf;
    {
        std::vector<Entry> entries;
        for (std::size_t v = 0; v < n; ++v)
            vf_grid.for_each_cell(vbox[v], [&](std::uint64_t c) { entries.push_back({c, 0, std::uint32_t(v)}); });
        for (std::size_t f = 0; f < F.size(); ++f)
            vf_grid.for_each_cell(fbox[f], [&](std::uint64_t c) { entries.push_back({c, 1, std::uint32_t(f)}); });
        for_each_run(entries, [&](std::size_t i, std::size_t j) {
            std::size_t split = i;
            while (split < j && entries[split].kind == 0) ++split;
            for (std::size_t a = i; a < split; ++a)
                for (std::size_t b = split; b < j; ++b) {
                    const std::uint32_t v = entries[a].id, f = entries[b].id;
                    const Triangle& t = F[f];
                    if (v == t[0] || v == t[1] || v == t[2]) continue;
                    if (vbox[v].overlaps(fbox[f])) vf.emplace_back(v, f);
                }
        });
        std::sort(vf.begin(), vf.end());
        vf.erase(std::unique(vf.begin(), vf.end()), vf.end());
    }

    // Edge-edge candidates: no shared vertex, boxes overlapping, each unordered pair once.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ee;
    {
        std::vector<Entry> entries;
        for (std::size_t e = 0; e < edges.size(); ++e)
            ee_grid.for_each_cell(ebox[e], [&](std::uint64_t c) { entries.push_back({c, 0, std::uint32_t(e)}); });
        for_each_run(entries, [&](std::size_t i, std::size_t j) {
            for (std::size_t a = i; a < j; ++a)
                for (std::size_t b = a + 1; b < j; ++b) {
                    const std::uint32_t e = entries[a].id, g = entries[b].id;  // e < g
                    const auto& p = edges[e];
                    const auto& q = edges[g];
                    if (p[0] == q[0] || p[0] == q[1] || p[1] == q[0] || p[1] == q[1]) continue;
                    if (ebox[e].overlaps(ebox[g])) ee.emplace_back(e, g);
                }
        });
        std::sort(ee.begin(), ee.end());
        ee.erase(std::unique(ee.begin(), ee.end()), ee.end());
    }

    // Narrow phase: the certified separation filter, then the exact check. Results land by
    // index, so the output does not depend on scheduling.
    auto col = [](const Positions& x, std::uint32_t i) -> Vec3 { return x.col(i); };
    std::vector<std::optional<double>> vf_hit(vf.size()), ee_hit(ee.size());
    tbb::parallel_for(std::size_t(0), vf.size(), [&](std::size_t k) {
        const auto [v, f] = vf[k];
        const Triangle& t = F[f];
        const std::array<Vec3, 8> q{col(x_t0, v), col(x_t0, t[0]), col(x_t0, t[1]), col(x_t0, t[2]),
                                    col(x_t1, v), col(x_t1, t[0]), col(x_t1, t[1]), col(x_t1, t[2])};
        if (certainly_separated_vertex_face(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7])) return;
        vf_hit[k] = vertex_face_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
    });
    tbb::parallel_for(std::size_t(0), ee.size(), [&](std::size_t k) {
        const auto& p = edges[ee[k].first];
        const auto& r = edges[ee[k].second];
        const std::array<Vec3, 8> q{col(x_t0, p[0]), col(x_t0, p[1]), col(x_t0, r[0]), col(x_t0, r[1]),
                                    col(x_t1, p[0]), col(x_t1, p[1]), col(x_t1, r[0]), col(x_t1, r[1])};
        if (certainly_separated_edge_edge(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7])) return;
        ee_hit[k] = edge_edge_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
    });

    std::vector<Crossing> out;
    for (std::size_t k = 0; k < ee.size(); ++k) {
        if (!ee_hit[k]) continue;
        const auto& p = edges[ee[k].first];
        const auto& q = edges[ee[k].second];
        out.push_back({"edge_edge", {p[0], p[1], q[0], q[1]}, *ee_hit[k]});
    }
    for (std::size_t k = 0; k < vf.size(); ++k) {
        if (!vf_hit[k]) continue;
        const Triangle& t = F[vf[k].second];
        out.push_back({"vertex_face", {vf[k].first, t[0], t[1], t[2]}, *vf_hit[k]});
    }
    std::stable_sort(out.begin(), out.end(), [](const Crossing& a, const Crossing& b) {
        return std::tie(a.kind, a.ids) < std::tie(b.kind, b.ids);
    });
    return out;
}

}  // namespace fixdec::oracle
