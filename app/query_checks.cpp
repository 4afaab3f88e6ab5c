#include "app/query_checks.hpp"

#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

namespace fixdec::app {

EngineInput engine_input(oracle::QueryKind kind, const oracle::SampleQuery& q)
{
    EngineInput in;
    in.kind = kind == oracle::QueryKind::vertex_face ? PrimitivePair::vertex_face : PrimitivePair::edge_edge;
    for (std::size_t k = 0; k < 4; ++k) {
        in.x0[k] = q.doubles[k];
        in.x1[k] = q.doubles[k + 4];
    }
    return in;
}

bool rounded_truth(oracle::QueryKind kind, const oracle::SampleQuery& q)
{
    if (q.exact_doubles) return q.expected;
    const auto& d = q.doubles;
    for (const Vec3& p : d)
        if (!p.allFinite()) return q.expected;  // beyond the double range: no double input to judge
    if (kind == oracle::QueryKind::vertex_face)
        return oracle::vertex_face_ccd_decision(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]).collides;
    return oracle::edge_edge_ccd_decision(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]).collides;
}

namespace {

struct Interval {
    double ta, tb, lower;  // lower: the interval's lower bound of the distance
    bool operator<(const Interval& o) const { return lower > o.lower; }  // smallest bound first
};

constexpr int kMaxIntervals = 10000;
constexpr double kMinWidth = 0x1p-40;

}  // namespace

MinDistance classify_min_distance(const EngineInput& in, double s)
{
    // Translated by the first corner, as swept_check does.
    PairCorners a, v;
    double extent = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
        if (!in.x0[k].allFinite() || !in.x1[k].allFinite()) return MinDistance::undetermined;
        a[k] = in.x0[k] - in.x0[0];
        v[k] = in.x1[k] - in.x0[k];
        extent = std::max({extent, a[k].cwiseAbs().maxCoeff(), (in.x1[k] - in.x0[0]).cwiseAbs().maxCoeff()});
    }
    // A point of the first primitive minus a point of the second is sum_k w_k x_k with the
    // weights of each primitive convex, so its speed is at most the largest |v_i - v_j|, i of the
    // first primitive and j of the second: the distance is Lipschitz with that constant.
    const std::size_t na = in.kind == PrimitivePair::vertex_face ? 1 : 2;
    double lip = 0.0;
    for (std::size_t i = 0; i < na; ++i)
        for (std::size_t j = na; j < 4; ++j) lip = std::max(lip, (v[i] - v[j]).norm());
    lip *= 1.0 + 1e-12;
    const double margin = 1e-12 * extent + 1e-300;

    const auto distance_at = [&](double t) {
        PairCorners x;
        for (std::size_t k = 0; k < 4; ++k) x[k] = a[k] + t * v[k];
        return closest_points(in.kind, x).dist;
    };
    std::priority_queue<Interval> open;
    const auto push = [&](double ta, double tb) {
        const double d = distance_at(0.5 * (ta + tb));
        open.push({ta, tb, d - 0.5 * lip * (tb - ta) - margin});
        return d;
    };
    if (push(0.0, 1.0) + margin <= s) return MinDistance::within;
    bool undetermined = false;
    for (int n = 0; !open.empty(); ++n) {
        const Interval iv = open.top();
        open.pop();
        if (iv.lower > s) continue;
        if (n >= kMaxIntervals || iv.tb - iv.ta < kMinWidth) {
            undetermined = true;
            continue;
        }
        const double tm = 0.5 * (iv.ta + iv.tb);
        if (push(iv.ta, tm) + margin <= s || push(tm, iv.tb) + margin <= s) return MinDistance::within;
    }
    return undetermined ? MinDistance::undetermined : MinDistance::farther;
}

}  // namespace fixdec::app
