#include "tight_inclusion_peer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fixdec::bench {
namespace {

constexpr double kU = 0x1p-53;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A box of the (t, u, v) domain; every bound is a dyadic fraction, exact in a double.
struct Box {
    double t0, t1, u0, u1, v0, v1;
};

// One coordinate of F at (t, u, v) from the query's 8 values in that axis (row order).
template <bool VertexFace>
double f_at(const double* x, double t, double u, double v)
{
    const double a = (x[4] - x[0]) * t + x[0];
    const double b = (x[5] - x[1]) * t + x[1];
    const double c = (x[6] - x[2]) * t + x[2];
    const double d = (x[7] - x[3]) * t + x[3];
    if constexpr (VertexFace) {
        return a - ((c - b) * u + (d - b) * v + b);
    } else {
        return ((b - a) * u + a) - ((d - c) * v + c);
    }
}

template <bool VertexFace>
class Solver {
public:
    Solver(const std::array<Vec3, 8>& x, const TightInclusionParams& p) : m_p(p)
    {
        for (int dim = 0; dim < 3; ++dim) {
            double m = 0.0;
            for (int k = 0; k < 8; ++k) {
                m_x[dim][k] = x[static_cast<std::size_t>(k)][dim];
                m = std::max(m, std::abs(m_x[dim][k]));
            }
            m_eps[dim] = 64.0 * kU * m + 1e-300 + p.min_separation;
        }
        // Domain tolerances: F changes by at most L_i per unit of dimension i (the largest change
        // between opposite corners of the unit box, F being multilinear), so widths within
        // delta / (3 L_i) keep the codomain width within delta.
        double lt = 0.0, lu = 0.0, lv = 0.0;
        for (int dim = 0; dim < 3; ++dim)
            for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j) {
                    const double* c = m_x[dim];
                    lt = std::max(lt, std::abs(f_at<VertexFace>(c, 1, i, j) - f_at<VertexFace>(c, 0, i, j)));
                    lu = std::max(lu, std::abs(f_at<VertexFace>(c, i, 1, j) - f_at<VertexFace>(c, i, 0, j)));
                    lv = std::max(lv, std::abs(f_at<VertexFace>(c, i, j, 1) - f_at<VertexFace>(c, i, j, 0)));
                }
        const auto tol = [&](double l) { return l > 0.0 ? p.tolerance / (3.0 * l) : kInf; };
        m_tol = {tol(lt), tol(lu), tol(lv)};
    }

    TightInclusionResult solve()
    {
        TightInclusionResult r;
        std::vector<Box> level{{0, 1, 0, 1, 0, 1}}, next;
        double toi_skip = kInf;
        bool use_skip = false;
        while (!level.empty()) {
            std::stable_sort(level.begin(), level.end(), [](const Box& a, const Box& b) { return a.t0 < b.t0; });
            next.clear();
            bool level_within_tol = true;  // every 0-containing box of this level so far was within delta
            bool level_root = false;
            double level_toi = 0.0;
            for (const Box& b : level) {
                if (b.t0 >= toi_skip) continue;
                ++r.iterations;
                bool box_in = true;
                double width[3];
                if (!contains_zero(b, box_in, width)) continue;
                const bool within_tol =
                    width[0] <= m_p.tolerance && width[1] <= m_p.tolerance && width[2] <= m_p.tolerance;
                const double dom[3] = {b.t1 - b.t0, b.u1 - b.u0, b.v1 - b.v0};
                const bool domain_small = dom[0] <= m_tol[0] && dom[1] <= m_tol[1] && dom[2] <= m_tol[2];
                if (!within_tol) level_within_tol = false;
                if (domain_small || level_within_tol) {
                    r.collides = true;
                    r.toi = b.t0;
                    return r;
                }
                if (!level_root) {
                    level_root = true;
                    level_toi = b.t0;
                }
                if (m_p.max_iterations > 0 && r.iterations > m_p.max_iterations) {
                    r.collides = true;
                    r.capped = true;
                    r.toi = level_toi;
                    return r;
                }
                if (within_tol || box_in) {
                    toi_skip = std::min(toi_skip, b.t0);
                    use_skip = true;
                    continue;
                }
                split(b, dom, next);
            }
            std::swap(level, next);
        }
        if (use_skip) {
            r.collides = true;
            r.toi = toi_skip;
        }
        return r;
    }

private:
    // Whether every coordinate's inclusion over the box meets [-eps, eps]; box_in: every one lies
    // inside it; width: each inclusion's width.
    bool contains_zero(const Box& b, bool& box_in, double* width) const
    {
        for (int dim = 0; dim < 3; ++dim) {
            const double* c = m_x[dim];
            double lo = kInf, hi = -kInf;
            for (const double t : {b.t0, b.t1})
                for (const double u : {b.u0, b.u1})
                    for (const double v : {b.v0, b.v1}) {
                        const double f = f_at<VertexFace>(c, t, u, v);
                        lo = std::min(lo, f);
                        hi = std::max(hi, f);
                    }
            const double e = m_eps[dim];
            if (lo > e || hi < -e) return false;
            box_in = box_in && lo >= -e && hi <= e;
            width[dim] = hi - lo;
        }
        return true;
    }

    // Halves of the dimension widest relative to its tolerance, earliest first.
    void split(const Box& b, const double* dom, std::vector<Box>& out) const
    {
        int axis = 0;
        double best = -kInf;
        for (int i = 0; i < 3; ++i) {
            if (!(dom[i] > m_tol[i])) continue;
            const double ratio = dom[i] / m_tol[i];
            if (ratio > best) {
                best = ratio;
                axis = i;
            }
        }
        Box lo = b, hi = b;
        if (axis == 0) {
            lo.t1 = hi.t0 = 0.5 * (b.t0 + b.t1);
        } else if (axis == 1) {
            lo.u1 = hi.u0 = 0.5 * (b.u0 + b.u1);
        } else {
            lo.v1 = hi.v0 = 0.5 * (b.v0 + b.v1);
        }
        for (const Box& h : {lo, hi}) {
            // Vertex-face: (u, v) outside the triangle u + v <= 1 everywhere in the box.
            if (VertexFace && h.u0 + h.v0 > 1.0) continue;
            out.push_back(h);
        }
    }

    TightInclusionParams m_p;
    double m_x[3][8]{};
    std::array<double, 3> m_eps{}, m_tol{};
};

}  // namespace

TightInclusionResult tight_inclusion_vertex_face(const std::array<Vec3, 8>& x, const TightInclusionParams& p)
{
    return Solver<true>(x, p).solve();
}

TightInclusionResult tight_inclusion_edge_edge(const std::array<Vec3, 8>& x, const TightInclusionParams& p)
{
    return Solver<false>(x, p).solve();
}

}  // namespace fixdec::bench
