// The ccd response's parts: the conservative swept check (no false negative against a fine
// brute-force sampling of the motion, on random and degenerate moving pairs), the closest points
// on degenerate primitives, the rigid zone motion (momentum kept, rigid, never closer), and the
// response on small meshes (impulses alone, the fail-safe forced, a pinned zone frozen).
#include "core/collision/impact_zones.hpp"
#include "core/collision/primitive_broadphase.hpp"
#include "core/collision/swept_ccd.hpp"
#include "core/response/ccd.hpp"
#include "core/response/proximity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fixdec {
namespace {

// Distance of the pair at time t by the closest points (floating point).
double dist_at(PrimitivePair kind, const PairCorners& x0, const PairCorners& x1, double t)
{
    PairCorners x;
    for (std::size_t k = 0; k < 4; ++k) x[k] = x0[k] + t * (x1[k] - x0[k]);
    return closest_points(kind, x).dist;
}

// Brute force: the smallest distance over 4001 sampled times (an upper bound of the true
// minimum, so a sampled distance below s proves the pair comes within s).
double sampled_min(PrimitivePair kind, const PairCorners& x0, const PairCorners& x1)
{
    double m = 1e300;
    for (int i = 0; i <= 4000; ++i) m = std::min(m, dist_at(kind, x0, x1, i / 4000.0));
    return m;
}

// The separation the check uses: min(sep, dist0 / 2) (swept_ccd.hpp).
double effective_sep(PrimitivePair kind, const PairCorners& x0, double sep)
{
    return std::min(sep, 0.5 * closest_points(kind, x0).dist);
}

void expect_no_false_negative(PrimitivePair kind, const PairCorners& x0, const PairCorners& x1, double sep,
                              int& close_count)
{
    const double s = effective_sep(kind, x0, sep);
    const double m = sampled_min(kind, x0, x1);
    const SweptCheck r = swept_check(kind, x0, x1, sep);
    if (m < s * (1.0 - 1e-9)) {
        EXPECT_TRUE(r.close) << "sampled min " << m << " below separation " << s;
        ++close_count;
    }
    if (r.close) {
        EXPECT_GE(r.t, 0.0);
        EXPECT_LE(r.t, 1.0);
    }
}

Vec3 rnd(std::mt19937_64& g, double scale)
{
    std::uniform_real_distribution<double> u(-scale, scale);
    return {u(g), u(g), u(g)};
}

TEST(SweptCheck, NoFalseNegativeOnRandomMovingPairs)
{
    std::mt19937_64 g(7);
    int close = 0, total = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        for (const PrimitivePair kind : {PrimitivePair::vertex_face, PrimitivePair::edge_edge}) {
            PairCorners x0, x1;
            for (std::size_t k = 0; k < 4; ++k) {
                x0[k] = rnd(g, 1.0);
                x1[k] = x0[k] + rnd(g, 1.0);
            }
            expect_no_false_negative(kind, x0, x1, 0.05, close);
            ++total;
        }
    }
    // The sample is not trivial: a fair share of the pairs do come close.
    EXPECT_GT(close, total / 20);
}

TEST(SweptCheck, NoFalseNegativeOnDegenerateMovingPairs)
{
    std::mt19937_64 g(11);
    int close = 0;
    const Vec3 z = Vec3::Zero();
    for (int trial = 0; trial < 1500; ++trial) {
        const double sep = 0.02;
        // Zero-area triangle (collinear corners) and a vertex passing through its line.
        const Vec3 a = rnd(g, 1.0), d = rnd(g, 1.0);
        PairCorners vf0{rnd(g, 1.0), a, a + d, a + 0.5 * d};
        PairCorners vf1{a + 0.3 * d + rnd(g, 0.01), a + rnd(g, 0.01), a + d, a + 0.5 * d};
        expect_no_false_negative(PrimitivePair::vertex_face, vf0, vf1, sep, close);
        // A triangle collapsed to a point; a vertex moving in the triangle's plane.
        PairCorners p0{rnd(g, 1.0), a, a, a}, p1{a + rnd(g, 0.01), a, a, a};
        expect_no_false_negative(PrimitivePair::vertex_face, p0, p1, sep, close);
        const Vec3 b = a + Vec3(1, 0, 0), c = a + Vec3(0, 1, 0);
        PairCorners f0{a + Vec3(-0.5, 0.3, 0), a, b, c}, f1{a + Vec3(1.0, 0.3, 0), a, b, c};
        expect_no_false_negative(PrimitivePair::vertex_face, f0, f1, sep, close);
        // Zero-length edges, parallel edges sliding over each other, coincident motion.
        PairCorners e0{a, a, rnd(g, 1.0), rnd(g, 1.0)}, e1{a + rnd(g, 1.0), a + rnd(g, 1.0), e0[2], e0[3]};
        e1[1] = e1[0];
        expect_no_false_negative(PrimitivePair::edge_edge, e0, e1, sep, close);
        const Vec3 off = Vec3(0, 0, 0.01 + 0.02 * trial / 1500.0);
        PairCorners s0{a, a + d, a + off + 2.0 * d, a + off + 3.0 * d};
        PairCorners s1{a, a + d, a + off - d, a + off};
        expect_no_false_negative(PrimitivePair::edge_edge, s0, s1, sep, close);
        PairCorners q0{z, z, z, z}, q1{d, d, d, d};
        expect_no_false_negative(PrimitivePair::edge_edge, q0, q1, sep, close);
    }
    EXPECT_GT(close, 1500);
}

TEST(SweptCheck, FarFromTheOriginAndTinyScales)
{
    int close = 0;
    for (const double scale : {1e-4, 1.0}) {
        for (const double shift : {0.0, 1e6}) {
            const Vec3 o = Vec3::Constant(shift);
            const double sep = 0.05 * scale;
            // A vertex falls through a triangle: close, at a time before it crosses (t = 0.5).
            PairCorners x0{o + scale * Vec3(0.2, 0.2, 1), o, o + scale * Vec3(1, 0, 0), o + scale * Vec3(0, 1, 0)};
            PairCorners x1 = x0;
            x1[0] = o + scale * Vec3(0.2, 0.2, -1);
            const SweptCheck r = swept_check(PrimitivePair::vertex_face, x0, x1, sep);
            EXPECT_TRUE(r.close);
            EXPECT_LE(r.t, 0.5);
            expect_no_false_negative(PrimitivePair::vertex_face, x0, x1, sep, close);
            // The same vertex resting 3 separations above the triangle, sliding: proven apart.
            PairCorners y0 = x0, y1 = x0;
            y0[0] = o + scale * Vec3(0.1, 0.1, 0.15);
            y1[0] = o + scale * Vec3(0.5, 0.3, 0.15);
            EXPECT_FALSE(swept_check(PrimitivePair::vertex_face, y0, y1, sep).close) << scale << " " << shift;
        }
    }
    EXPECT_EQ(close, 4);
}

// A sliver 0.09 long and 2e-7 tall sheared by 1.7e-4 (sliver-triangles' first substep: its far
// column falls, the near one is pinned) past a vertex 2e-7 above it, and a near-touching pair
// (gap 1e-6, size 1) turned by 0.3 rad the impact zones' way (x + t w x (x - c)): both stay far above the separation at every t
// (checked by sampling), and both are proven apart: the sliver at the first interval, the turn
// within the node budget (the moving axis' error is second order in the turn per interval). The
// fixed axes alone need the axis to turn by less than gap / size per interval (about 500
// intervals for the sliver, 3e5 for the turn), past the node budget and the depth, so the old
// check answered "close" on both, and froze sliver-triangles' whole cloth from its first frame.
TEST(SweptCheck, ShearingSliversAndRigidTurnsAreProvenApart)
{
    const double sep = 1e-8, drop = 1.7e-4;
    const PairCorners s0{Vec3(0, 2e-7, 0), Vec3(0, 0, 0), Vec3(0.09, 0, 0), Vec3(0.09, 2e-7, 0)};
    PairCorners s1 = s0;
    s1[2].y() -= drop;
    s1[3].y() -= drop;
    EXPECT_GT(sampled_min(PrimitivePair::vertex_face, s0, s1), 10 * sep);
    const SweptCheck rs = swept_check(PrimitivePair::vertex_face, s0, s1, sep);
    EXPECT_FALSE(rs.close);
    EXPECT_EQ(rs.nodes, 1);
    // Two parallel slivers' long edges, one sliding along and shearing past the other.
    const PairCorners e0{Vec3(0, 2e-7, 0), Vec3(0.09, 2e-7, 0), Vec3(0, 0, 0), Vec3(0.09, 0, 0)};
    PairCorners e1 = e0;
    e1[3].y() -= drop;
    EXPECT_GT(sampled_min(PrimitivePair::edge_edge, e0, e1), 10 * sep);
    EXPECT_FALSE(swept_check(PrimitivePair::edge_edge, e0, e1, sep).close);
    // A rigid turn of a vertex 1e-6 above a unit triangle, about the triangle's centre, linearly
    // interpolated (what a rigid impact zone does).
    const Vec3 c(1.0 / 3, 1.0 / 3, 0);
    const PairCorners r0{Vec3(0.3, 0.3, 1e-6), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    const Vec3 w = 0.3 * Vec3(1, 2, 0).normalized();
    PairCorners r1;
    for (std::size_t k = 0; k < 4; ++k) r1[k] = r0[k] + w.cross(r0[k] - c);
    EXPECT_GT(sampled_min(PrimitivePair::vertex_face, r0, r1), 0.999e-6);
    const SweptCheck rr = swept_check(PrimitivePair::vertex_face, r0, r1, 1e-7);
    EXPECT_FALSE(rr.close) << rr.nodes << " nodes";
}

// No false negative on near-touching slivers and rigidly turning pairs (the moving axis' cases):
// random slivers (long 1, tall 1e-4) sheared and turned by up to 0.5 rad, some passing through.
TEST(SweptCheck, NoFalseNegativeOnShearingAndTurningSlivers)
{
    std::mt19937_64 g(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int close = 0, apart = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        const double sep = 2e-5;
        const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.5 * u(g), rnd(g, 1.0).normalized()).toRotationMatrix();
        const Vec3 shift = rnd(g, 1e-3);
        for (const PrimitivePair kind : {PrimitivePair::vertex_face, PrimitivePair::edge_edge}) {
            PairCorners x0{Vec3(u(g), 1e-4 * (1.0 + u(g)), 1e-4 * u(g)), Vec3(-1, 0, 0), Vec3(1, 0, 0),
                           Vec3(u(g), 1e-4 * u(g), 1e-4 * u(g))};
            if (kind == PrimitivePair::edge_edge) x0[1] = Vec3(u(g), 1e-4 * (1.0 + u(g)), 1e-4 * u(g));
            PairCorners x1;
            for (std::size_t k = 0; k < 4; ++k) x1[k] = rot * x0[k] + shift;
            // Shear: the first primitive's corners get an extra motion across the sliver.
            x1[0] += Vec3(0, 3e-4 * u(g), 3e-4 * u(g));
            int before = close;
            expect_no_false_negative(kind, x0, x1, sep, close);
            if (close == before && !swept_check(kind, x0, x1, sep).close) ++apart;
        }
    }
    EXPECT_GT(close, 100);
    EXPECT_GT(apart, 100);
}

TEST(SweptCheck, NonFiniteInputIsClose)
{
    PairCorners x0{Vec3(0, 0, 1), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    PairCorners x1 = x0;
    x1[0].x() = std::nan("");
    EXPECT_TRUE(swept_check(PrimitivePair::vertex_face, x0, x1, 0.01).close);
    x1[0].x() = INFINITY;
    EXPECT_TRUE(swept_check(PrimitivePair::edge_edge, x0, x1, 0.01).close);
}

TEST(ClosestPoints, DegeneratePrimitivesGiveFiniteWeights)
{
    const Vec3 a(0, 0, 0);
    for (const PairCorners& x :
         {PairCorners{Vec3(1, 1, 1), a, a, a}, PairCorners{Vec3(0.5, 0, 0), a, Vec3(1, 0, 0), Vec3(2, 0, 0)},
          PairCorners{a, a, a, a}}) {
        for (const PrimitivePair kind : {PrimitivePair::vertex_face, PrimitivePair::edge_edge}) {
            const ClosestPoints c = closest_points(kind, x);
            double sum = 0.0;
            for (const double w : c.w) {
                EXPECT_TRUE(std::isfinite(w));
                sum += w;
            }
            EXPECT_NEAR(sum, 0.0, 1e-15);
            EXPECT_TRUE(std::isfinite(c.dist));
        }
    }
    // A point on a collinear triangle's middle: distance 0 (found through the edges).
    EXPECT_NEAR(
        closest_points(PrimitivePair::vertex_face, PairCorners{Vec3(1.5, 0, 0), a, Vec3(1, 0, 0), Vec3(2, 0, 0)}).dist,
        0.0, 1e-15);
}

Vec3 momentum(const Positions& x0, const Positions& x1, const Eigen::VectorXd& m)
{
    Vec3 p = Vec3::Zero();
    for (Eigen::Index i = 0; i < x0.cols(); ++i) p += m[i] * (x1.col(i) - x0.col(i));
    return p;
}

Vec3 angular(const Positions& x0, const Positions& x1, const Eigen::VectorXd& m)
{
    Vec3 l = Vec3::Zero();
    for (Eigen::Index i = 0; i < x0.cols(); ++i) l += m[i] * x0.col(i).cross(x1.col(i) - x0.col(i));
    return l;
}

TEST(RigidZone, KeepsMomentumAndMovesRigidly)
{
    std::mt19937_64 g(3);
    for (const int n : {1, 2, 5, 40}) {
        Positions x0(3, n), x1(3, n);
        Eigen::VectorXd m(n);
        std::vector<std::uint32_t> members;
        for (int i = 0; i < n; ++i) {
            x0.col(i) = rnd(g, 1.0);
            x1.col(i) = x0.col(i) + rnd(g, 0.3);
            m[i] = 0.5 + std::abs(rnd(g, 1.0).x());
            members.push_back(static_cast<std::uint32_t>(i));
        }
        const Positions before = x1;
        rigidify_zone(x0, x1, m, members);
        ASSERT_TRUE(x1.allFinite());
        EXPECT_LT((momentum(x0, x1, m) - momentum(x0, before, m)).norm(), 1e-12);
        if (n > 2) {
            EXPECT_LT((angular(x0, x1, m) - angular(x0, before, m)).norm(), 1e-11);
            // Rigid: relative displacements are w x (relative positions) for one w.
            const Vec3 u0 = x1.col(0) - x0.col(0);
            for (int i = 1; i < n; ++i) {
                const Vec3 r = x0.col(i) - x0.col(0), du = x1.col(i) - x0.col(i) - u0;
                EXPECT_NEAR(r.dot(du), 0.0, 1e-12);  // no stretch along r
            }
        }
        // Never closer along the linear path (a rigid velocity field expands distances).
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                for (const double t : {0.25, 0.5, 1.0}) {
                    const Vec3 pi = x0.col(i) + t * (x1.col(i) - x0.col(i));
                    const Vec3 pj = x0.col(j) + t * (x1.col(j) - x0.col(j));
                    EXPECT_GE((pi - pj).norm(), (x0.col(i) - x0.col(j)).norm() * (1.0 - 1e-12));
                }
    }
}

TEST(RigidZone, CollinearAndCoincidentZonesStayFinite)
{
    Positions x0(3, 3), x1(3, 3);
    x0 << 0, 1, 2, 0, 0, 0, 0, 0, 0;  // collinear along x
    x1 = x0;
    x1.col(0) += Vec3(0, 1, 0);
    x1.col(2) += Vec3(0, -1, 0.5);
    const Eigen::VectorXd m = Eigen::VectorXd::Ones(3);
    const std::vector<std::uint32_t> all{0, 1, 2};
    const Positions before = x1;
    rigidify_zone(x0, x1, m, all);
    ASSERT_TRUE(x1.allFinite());
    EXPECT_LT((momentum(x0, x1, m) - momentum(x0, before, m)).norm(), 1e-12);
    EXPECT_LT((angular(x0, x1, m) - angular(x0, before, m)).norm(), 1e-12);
    Positions c0 = Positions::Zero(3, 3), c1 = before;
    rigidify_zone(c0, c1, m, all);
    ASSERT_TRUE(c1.allFinite());
    EXPECT_LT((momentum(c0, c1, m) - momentum(c0, before, m)).norm(), 1e-12);
}

// A 2-triangle square sheet at height z (vertices 4k .. 4k+3), the test's meshes.
void add_square(Positions& x, std::vector<Triangle>& tris, int k, double z, double shift)
{
    const auto b = static_cast<std::uint32_t>(4 * k);
    x.col(b) = Vec3(shift, 0, z);
    x.col(b + 1) = Vec3(shift + 1, 0, z);
    x.col(b + 2) = Vec3(shift, 1, z);
    x.col(b + 3) = Vec3(shift + 1, 1, z);
    tris.push_back({b, b + 1, b + 2});
    tris.push_back({b + 1, b + 3, b + 2});
}

// Brute force over every vertex-face and edge-edge pair of the mesh: the smallest sampled
// distance along the motion (201 times). `cross_only`: only pairs with particles of both sheets.
double mesh_min_distance(const std::vector<Triangle>& tris, const Positions& x0, const Positions& x1,
                         bool cross_only = false)
{
    const auto edges = mesh_edges(tris);
    double m = 1e300;
    const auto pair = [&](PrimitivePair kind, const std::array<std::uint32_t, 4>& id) {
        int upper = 0;
        for (const std::uint32_t i : id) upper += i >= 4 ? 1 : 0;
        if (cross_only && (upper == 0 || upper == 4)) return;
        PairCorners a, b;
        for (std::size_t k = 0; k < 4; ++k) {
            a[k] = x0.col(id[k]);
            b[k] = x1.col(id[k]);
        }
        for (int i = 0; i <= 200; ++i) m = std::min(m, dist_at(kind, a, b, i / 200.0));
    };
    for (std::uint32_t v = 0; v < x0.cols(); ++v)
        for (const auto& t : tris)
            if (t[0] != v && t[1] != v && t[2] != v) pair(PrimitivePair::vertex_face, {v, t[0], t[1], t[2]});
    for (std::size_t i = 0; i < edges.size(); ++i)
        for (std::size_t j = i + 1; j < edges.size(); ++j) {
            const Edge p = edges[i], q = edges[j];
            if (p.a != q.a && p.a != q.b && p.b != q.a && p.b != q.b)
                pair(PrimitivePair::edge_edge, {p.a, p.b, q.a, q.b});
        }
    return m;
}

struct TwoSheets {
    Positions x0 = Positions(3, 8), x1 = Positions(3, 8);
    std::vector<Triangle> tris;
    Eigen::VectorXd mass = Eigen::VectorXd::Ones(8), inv_mass = Eigen::VectorXd::Ones(8);
    // The upper sheet (vertices 4..7) falls through the lower one, tilted and shifted.
    TwoSheets()
    {
        add_square(x0, tris, 0, 0.0, 0.0);
        add_square(x0, tris, 1, 0.1, 0.3);
        x1 = x0;
        for (int i = 4; i < 8; ++i) x1.col(i) += Vec3(0.05 * i, 0.02, -0.3 - 0.01 * i);
    }
};

TEST(CcdResponse, ImpulsesSeparateAFallingSheetAndKeepMomentum)
{
    TwoSheets s;
    ASSERT_LT(mesh_min_distance(s.tris, s.x0, s.x1), 1e-3);  // it does pass through
    const Vec3 p_before = momentum(s.x0, s.x1, s.mass);
    CcdResponse r(s.tris, 8, {0.01, 20});
    CcdStats st;
    r.apply(s.x0, s.x1, s.mass, s.inv_mass, st);
    EXPECT_GT(st.colliding_pairs, 0u);
    EXPECT_GE(st.impulse_iterations, 1u);
    EXPECT_EQ(st.impact_zones, 0u);  // the impulses sufficed
    EXPECT_TRUE(r.detect(s.x0, s.x1, false).empty());
    EXPECT_GT(mesh_min_distance(s.tris, s.x0, s.x1), 0.009);
    EXPECT_LT((momentum(s.x0, s.x1, s.mass) - p_before).norm(), 1e-12);
}

TEST(CcdResponse, FailSafeZonesEndCollisionFreeAndKeepMomentum)
{
    TwoSheets s;
    const Vec3 p_before = momentum(s.x0, s.x1, s.mass);
    const Vec3 l_before = angular(s.x0, s.x1, s.mass);
    CcdResponse r(s.tris, 8, {0.01, 0});  // no impulses: the fail-safe alone
    CcdStats st;
    r.apply(s.x0, s.x1, s.mass, s.inv_mass, st);
    EXPECT_EQ(st.impulse_iterations, 0u);
    EXPECT_GE(st.impact_zones, 1u);
    EXPECT_EQ(st.impact_zones_frozen, 0u);
    EXPECT_GE(st.impact_zone_max_particles, 2u);
    EXPECT_TRUE(r.detect(s.x0, s.x1, true).empty());
    EXPECT_GT(mesh_min_distance(s.tris, s.x0, s.x1), 0.0);
    EXPECT_LT((momentum(s.x0, s.x1, s.mass) - p_before).norm(), 1e-12);
    EXPECT_LT((angular(s.x0, s.x1, s.mass) - l_before).norm(), 1e-12);
}

// A zone with one driven particle moves rigidly with it (its target is kept exactly, the rest
// follows with a spin about it); a zone whose kinematic particles move differently (no rigid
// motion fits) is frozen, the kinematic ones included.
TEST(CcdResponse, AZoneMovesWithItsKinematicParticleOrFreezes)
{
    TwoSheets s;
    s.inv_mass[0] = 0.0;  // a corner of the lower sheet is kinematic
    s.x1.col(0) += Vec3(0, 0, 0.05);
    const Vec3 target = s.x1.col(0);
    CcdResponse r(s.tris, 8, {0.01, 0});
    CcdStats st;
    r.apply(s.x0, s.x1, s.mass, s.inv_mass, st);
    EXPECT_GE(st.impact_zones, 1u);
    EXPECT_EQ(st.impact_zones_frozen, 0u);
    EXPECT_EQ(s.x1.col(0), target);
    EXPECT_TRUE(r.detect(s.x0, s.x1, true).empty());
    EXPECT_GT(mesh_min_distance(s.tris, s.x0, s.x1), 0.0);
    // The zone's motion is rigid: x1 - x0 = u + w x (x0 - x0[0]) for its members, so every
    // distance between two of them at t = 1 is at least the one at t = 0.
    std::uint32_t moved_rigidly = 0;
    for (std::uint32_t i = 1; i < 8; ++i)
        for (std::uint32_t j = i + 1; j < 8; ++j) {
            const double d0 = (s.x0.col(i) - s.x0.col(j)).norm(), d1 = (s.x1.col(i) - s.x1.col(j)).norm();
            if (d1 >= d0 * (1.0 - 1e-12)) ++moved_rigidly;
        }
    EXPECT_EQ(moved_rigidly, 21u);

    TwoSheets f;
    f.inv_mass[0] = 0.0;
    f.inv_mass[7] = 0.0;  // a corner of each sheet, moving differently
    f.x1.col(0) += Vec3(0, 0, 0.05);
    CcdResponse rf(f.tris, 8, {0.01, 0});
    CcdStats sf;
    rf.apply(f.x0, f.x1, f.mass, f.inv_mass, sf);
    EXPECT_GE(sf.impact_zones_frozen, 1u);
    EXPECT_EQ(f.x1.col(0), f.x0.col(0));  // the kinematic particles' zone stands still
    EXPECT_EQ(f.x1.col(7), f.x0.col(7));
    EXPECT_TRUE(rf.detect(f.x0, f.x1, true).empty());
    EXPECT_GT(mesh_min_distance(f.tris, f.x0, f.x1), 0.0);
}

TEST(CcdResponse, DegenerateMeshesStayFinite)
{
    // Zero-length edges and zero-area triangles: a sheet collapsed to a point (its own pairs
    // touch from the start, so it is no touch-free start: its zone freezes) falling onto a
    // regular one, which it must not reach.
    TwoSheets s;
    for (int i = 4; i < 8; ++i) s.x0.col(i) = Vec3(0.5, 0.5, 0.1);
    s.x1 = s.x0;
    for (int i = 4; i < 8; ++i) s.x1.col(i) += Vec3(0, 0, -0.3);
    CcdResponse r(s.tris, 8, {0.01, 4});
    CcdStats st;
    r.apply(s.x0, s.x1, s.mass, s.inv_mass, st);
    EXPECT_TRUE(s.x1.allFinite());
    EXPECT_TRUE(r.detect(s.x0, s.x1, true).empty());
    EXPECT_GE(st.impact_zones_frozen, 1u);
    EXPECT_GT(mesh_min_distance(s.tris, s.x0, s.x1, true), 0.0);
}

}  // namespace
}  // namespace fixdec

namespace fixdec {
namespace {

// The primitive broad phase against brute force: every vertex-face and edge-edge pair whose swept
// boxes (grown by the margin) overlap is a candidate, exactly once, on a crumpled random grid
// with one particle flung far (its boxes span more than the grid's 64-cell limit).
TEST(PrimitiveBroadphase, FindsEveryOverlappingPairOnceAsBruteForce)
{
    std::mt19937_64 g(5);
    const int nx = 9, ny = 7;
    std::vector<Triangle> tris;
    for (int j = 0; j + 1 < ny; ++j)
        for (int i = 0; i + 1 < nx; ++i) {
            const auto a = static_cast<std::uint32_t>(j * nx + i);
            tris.push_back({a, a + 1, a + nx});
            tris.push_back({a + 1, a + nx + 1, a + nx});
        }
    for (int trial = 0; trial < 20; ++trial) {
        Positions x0(3, nx * ny), x1(3, nx * ny);
        for (int p = 0; p < nx * ny; ++p) {
            x0.col(p) = Vec3(0.1 * (p % nx), 0.1 * (p / nx), 0.0) + rnd(g, 0.08);
            x1.col(p) = x0.col(p) + rnd(g, 0.05);
        }
        if (trial % 2) x1.col(trial) += Vec3(3.0, -2.0, 1.0);
        const double margin = 0.01;
        PrimitiveBroadphase bp(tris, nx * ny);
        const auto compare = [&](int call) {
            bp.find(x0, x1, margin);
            const auto box = [&](std::initializer_list<std::uint32_t> ids) {
                Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
                for (const auto i : ids) {
                    lo = lo.cwiseMin(x0.col(i).cwiseMin(x1.col(i)) - Vec3::Constant(margin));
                    hi = hi.cwiseMax(x0.col(i).cwiseMax(x1.col(i)) + Vec3::Constant(margin));
                }
                return std::pair{lo, hi};
            };
            const auto overlap = [](const std::pair<Vec3, Vec3>& p, const std::pair<Vec3, Vec3>& q) {
                return (p.first.array() <= q.second.array()).all() && (q.first.array() <= p.second.array()).all();
            };
            std::vector<VertexFaceCandidate> vf;
            for (std::uint32_t v = 0; v < x0.cols(); ++v)
                for (std::uint32_t f = 0; f < tris.size(); ++f) {
                    const Triangle& t = tris[f];
                    if (t[0] != v && t[1] != v && t[2] != v && overlap(box({v}), box({t[0], t[1], t[2]})))
                        vf.push_back({v, f});
                }
            const auto& edges = bp.edges();
            std::vector<EdgeEdgeCandidate> ee;
            for (std::uint32_t i = 0; i < edges.size(); ++i)
                for (std::uint32_t j = i + 1; j < edges.size(); ++j) {
                    const Edge p = edges[i], q = edges[j];
                    if (p.a != q.a && p.a != q.b && p.b != q.a && p.b != q.b &&
                        overlap(box({p.a, p.b}), box({q.a, q.b})))
                        ee.push_back({i, j});
                }
            auto got_vf = bp.vertex_face();
            auto got_ee = bp.edge_edge();
            std::sort(got_vf.begin(), got_vf.end());
            std::sort(got_ee.begin(), got_ee.end());
            EXPECT_EQ(got_vf, vf) << trial << " call " << call;
            EXPECT_EQ(got_ee, ee) << trial << " call " << call;
            EXPECT_GT(vf.size(), 0u);
            EXPECT_GT(ee.size(), 0u);
        };
        compare(0);
        // Small moves reuse the kept candidates (no rebuild) and must still give every pair.
        for (int k = 0; k < 3; ++k) {
            for (int p = 0; p < nx * ny; ++p) x1.col(p) += rnd(g, 0.002);
            compare(k + 1);
        }
        EXPECT_EQ(bp.rebuilds(), 1u) << trial;
        // A large move rebuilds.
        x1.col(0) += Vec3(0.5, 0.5, 0.5);
        compare(4);
        EXPECT_EQ(bp.rebuilds(), 2u) << trial;
    }
}

}  // namespace
}  // namespace fixdec

namespace fixdec {
namespace {

// The proximity stage: a vertex approaching a triangle within the thickness loses its approach
// and is pushed out (it ends farther than it started), linear momentum kept; a pair beyond the
// thickness is left alone.
TEST(ProximityResponse, RemovesTheApproachAndPushesOutWithinTheThickness)
{
    std::vector<Triangle> tris{{1, 2, 3}};
    Positions x0(3, 4), x1(3, 4);
    x0 << 0.2, 0, 1, 0, 0.2, 0, 0, 1, 0.05, 0, 0, 0;  // vertex 0.05 above the triangle
    x1 = x0;
    x1.col(0) += Vec3(0.01, 0, -0.03);  // approaching: 0.02 above at the end
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(4);
    const Vec3 p_before = momentum(x0, x1, w);
    ProximityResponse pr(tris, 4, 0.1);
    ProximityStats st;
    pr.apply(x0, x1, w, st);
    EXPECT_EQ(st.pairs, 1u);
    // Normal distance with the closest point's weights at x1 (0.59, 0.21, 0.2): 0.02 before,
    // plus the approach 0.03, plus the push min((0.1 - 0.02) / 4, 0.1 h) = 0.01.
    const double gap1 = x1(2, 0) - (0.59 * x1(2, 1) + 0.21 * x1(2, 2) + 0.2 * x1(2, 3));
    EXPECT_NEAR(gap1, 0.06, 1e-12);
    EXPECT_LT((momentum(x0, x1, w) - p_before).norm(), 1e-12);
    // Beyond the thickness: untouched.
    Positions y0 = x0, y1 = x0;
    y0(2, 0) = y1(2, 0) = 0.5;
    ProximityStats st2;
    pr.apply(y0, y1, w, st2);
    EXPECT_EQ(st2.pairs, 0u);
    EXPECT_EQ(y1, y0);
}

}  // namespace
}  // namespace fixdec
