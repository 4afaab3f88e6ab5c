// Certificates of the primitive pairs (core/collision/pair_certificates.hpp) and the slack the
// swept check certifies (SweptCheck::slack): the slack is a lower bound on how far the pair stays
// beyond the separation over the whole motion, the travel bounds how far x0 and x1 moved, the
// certificates survive a rebuild of the candidate list, and the ccd response's detections with
// certificates find what a fresh detection finds; the broad phase's partial search of changed
// vertices and its Verlet list in a frame moving with the mean.
#include "core/cloth/grid_topology.hpp"
#include "core/cloth/synthetic_configurations.hpp"
#include "core/collision/pair_certificates.hpp"
#include "core/collision/primitive_broadphase.hpp"
#include "core/collision/swept_ccd.hpp"
#include "core/response/ccd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <utility>

namespace fixdec {
namespace {

double sampled_min(PrimitivePair kind, const PairCorners& x0, const PairCorners& x1)
{
    double m = 1e300;
    for (int i = 0; i <= 2000; ++i) {
        const double t = i / 2000.0;
        PairCorners x;
        for (std::size_t k = 0; k < 4; ++k) x[k] = x0[k] + t * (x1[k] - x0[k]);
        m = std::min(m, closest_points(kind, x).dist);
    }
    return m;
}

Vec3 rnd(std::mt19937_64& g, double scale)
{
    std::uniform_real_distribution<double> u(-scale, scale);
    return {u(g), u(g), u(g)};
}

// Four corners in [-1, 1]^3, each moving by up to 0.2 per coordinate.
std::pair<PairCorners, PairCorners> random_motion(std::mt19937_64& g)
{
    PairCorners x0, x1;
    for (std::size_t k = 0; k < 4; ++k) {
        x0[k] = rnd(g, 1.0);
        x1[k] = x0[k] + rnd(g, 0.2);
    }
    return {x0, x1};
}

TEST(SweptCheck, SlackIsALowerBoundOnTheDistanceBeyondTheSeparation)
{
    std::mt19937_64 g(11);
    const double sep = 0.05;
    int certified = 0, tight = 0;
    const auto check = [&](PrimitivePair kind, const PairCorners& x0, const PairCorners& x1) {
        const SweptCheck r = swept_check(kind, x0, x1, sep);
        EXPECT_GE(r.slack, 0.0);
        if (r.close) {
            EXPECT_EQ(r.slack, 0.0);
            return;
        }
        if (!(r.slack > 0.0)) return;
        ++certified;
        // The sampled minimum is at least the true minimum: the slack must not exceed it.
        const double excess = sampled_min(kind, x0, x1) - sep;
        EXPECT_LE(r.slack, excess * (1.0 + 1e-9)) << "slack " << r.slack << " beyond the sampled excess " << excess;
        if (r.slack > 0.6 * excess) ++tight;
    };
    for (int trial = 0; trial < 2000; ++trial)
        for (const PrimitivePair kind : {PrimitivePair::vertex_face, PrimitivePair::edge_edge}) {
            const auto [x0, x1] = random_motion(g);
            check(kind, x0, x1);
        }
    // A vertex above a flat triangle sliding sideways, and parallel edges one above the other:
    // the distance is the height, and the certified slack must come close to height - sep.
    for (int i = 1; i <= 20; ++i) {
        const double z = 0.06 + 0.05 * i;
        const Vec3 slide(0.01 * i, 0.02, 0.0);
        const PairCorners vf0{Vec3(0.2, 0.2, z), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
        const PairCorners ee0{Vec3(0, 0.5, z), Vec3(1, 0.5, z), Vec3(0, 0.4, 0), Vec3(1, 0.4, 0)};
        PairCorners vf1 = vf0, ee1 = ee0;
        vf1[0] += slide;
        ee1[0] += slide;
        ee1[1] += slide;
        check(PrimitivePair::vertex_face, vf0, vf1);
        check(PrimitivePair::edge_edge, ee0, ee1);
    }
    EXPECT_GT(certified, 500);
    EXPECT_GT(tight, 30);  // bounds that are nearly the distance: a slack too large shows
}

// The plane that proved a pair (SweptCheck::axis) proves the same motion again, and on a later
// motion plane_slack is a lower bound on the distance beyond the separation, as the swept check's
// slack is: random pairs moved on from where a swept check certified them, with the kept axis and
// with random axes; a pair moved through the plane is refused.
TEST(SweptCheck, AKeptPlaneBoundsTheDistanceOfALaterMotion)
{
    std::mt19937_64 g(23);
    const double sep = 0.05;
    int kept = 0, proven_again = 0, later = 0, random_axes = 0, refused = 0;
    const auto bound_holds = [&](PrimitivePair kind, const PairCorners& x0, const PairCorners& x1, const Vec3& n) {
        const double slack = plane_slack(kind, x0, x1, sep, n);
        EXPECT_GE(slack, 0.0);
        if (!(slack > 0.0)) return false;
        const double excess = sampled_min(kind, x0, x1) - sep;
        EXPECT_LE(slack, excess * (1.0 + 1e-9)) << "plane slack " << slack << " beyond the sampled excess " << excess;
        return true;
    };
    for (int trial = 0; trial < 3000; ++trial)
        for (const PrimitivePair kind : {PrimitivePair::vertex_face, PrimitivePair::edge_edge}) {
            const auto [x0, x1] = random_motion(g);
            const SweptCheck r = swept_check(kind, x0, x1, sep);
            if (!(r.slack > 0.0)) {
                EXPECT_EQ(r.axis, Vec3::Zero());
                continue;
            }
            if (r.axis == Vec3::Zero()) continue;  // proven by the moving axis: no plane kept
            ++kept;
            proven_again += bound_holds(kind, x0, x1, r.axis) ? 1 : 0;
            // The next motion: from x1, each corner on by up to 0.3, the first primitive's corners
            // drawn towards the second's half the time (so that the plane is often crossed).
            PairCorners y0 = x1, y1;
            const std::size_t na = kind == PrimitivePair::vertex_face ? 1 : 2;
            Vec3 towards = Vec3::Zero();
            for (std::size_t k = na; k < 4; ++k) towards += x1[k] / static_cast<double>(4 - na);
            for (std::size_t k = 0; k < 4; ++k) {
                y1[k] = y0[k] + rnd(g, 0.15);
                if (k < na && trial % 2 == 0) y1[k] += 0.5 * (towards - y0[k]);
            }
            if (bound_holds(kind, y0, y1, r.axis))
                ++later;
            else
                ++refused;
            random_axes += bound_holds(kind, y0, y1, rnd(g, 1.0)) ? 1 : 0;
        }
    EXPECT_GT(kept, 500);
    EXPECT_EQ(proven_again, kept);  // the axis that proved a motion proves it again
    EXPECT_GT(later, 200);          // kept planes that still separate the next motion
    EXPECT_GT(refused, 200);        // and ones it moved through
    EXPECT_GT(random_axes, 50);
    // A vertex sliding over a flat triangle at height z: the kept plane (the normal) gives nearly
    // z - sep; once the vertex moves below the triangle's plane, nothing.
    const PairCorners vf0{Vec3(0.2, 0.2, 0.3), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    PairCorners vf1 = vf0;
    vf1[0] += Vec3(0.1, 0.05, 0.0);
    const SweptCheck r = swept_check(PrimitivePair::vertex_face, vf0, vf1, sep);
    ASSERT_GT(r.slack, 0.0);
    ASSERT_NE(r.axis, Vec3::Zero());
    PairCorners later0 = vf1, later1 = vf1;
    later1[0] += Vec3(0.1, 0.0, -0.1);  // down to z = 0.2
    EXPECT_NEAR(plane_slack(PrimitivePair::vertex_face, later0, later1, sep, r.axis), 0.2 - sep, 1e-9);
    later1[0] = Vec3(0.3, 0.3, -0.01);  // through the plane
    EXPECT_EQ(plane_slack(PrimitivePair::vertex_face, later0, later1, sep, r.axis), 0.0);
    // No plane or a non-finite corner: no proof.
    EXPECT_EQ(plane_slack(PrimitivePair::vertex_face, vf0, vf1, sep, Vec3::Zero()), 0.0);
    PairCorners bad = vf1;
    bad[2].x() = std::nan("");
    EXPECT_EQ(plane_slack(PrimitivePair::vertex_face, vf0, bad, sep, r.axis), 0.0);
}

// Two far-apart triangles (a pair certified between them) and a third one far away that moves.
struct ThreeTriangles {
    std::vector<Triangle> tris{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
    Positions x = Positions(3, 9);
    ThreeTriangles()
    {
        x << 0, 1, 0, 0, 1, 0, 50, 51, 50,  //
            0, 0, 1, 0, 0, 1, 0, 0, 1,      //
            0, 0, 0, 0.5, 0.5, 0.5, 0, 0, 0;
    }
};

// The index in the broad phase's kept list of vertex 3 against triangle 0.
std::uint32_t source_of(const PrimitiveBroadphase& bp)
{
    for (std::size_t i = 0; i < bp.vertex_face().size(); ++i)
        if (bp.vertex_face()[i].v == 3 && bp.vertex_face()[i].f == 0) return bp.vertex_face_source()[i];
    ADD_FAILURE() << "the pair (3, 0) is not a candidate";
    return 0;
}

TEST(PairCertificates, TravelOfX0AndX1BoundsTheCertificate)
{
    ThreeTriangles s;
    PrimitiveBroadphase bp(s.tris, 9, PrimitiveCull::tiles);
    PairCertificates c(9);
    const std::array<std::uint32_t, 4> ids{3, 0, 1, 2};
    const auto call = [&](const Positions& x0, const Positions& x1) {
        bp.find(x0, x1, 0.3);
        c.update(bp, x0, x1);
        return source_of(bp);
    };
    std::uint32_t src = call(s.x, s.x);
    c.set(PrimitivePair::vertex_face, src, 0.1, c.travel(ids));
    EXPECT_TRUE(c.holds(PrimitivePair::vertex_face, src, c.travel(ids)));
    // x0 of vertex 3 moves by 0.04: still within the slack.
    Positions x0 = s.x, x1 = s.x;
    x0(2, 3) -= 0.04;
    src = call(x0, x1);
    EXPECT_TRUE(c.holds(PrimitivePair::vertex_face, src, c.travel(ids)));
    // x1 of vertex 0 moves by 0.07: 0.11 in all, beyond the slack.
    x1(2, 0) += 0.07;
    src = call(x0, x1);
    EXPECT_FALSE(c.holds(PrimitivePair::vertex_face, src, c.travel(ids)));
    // A certificate set now holds until its own travel reaches its slack.
    c.set(PrimitivePair::vertex_face, src, 0.05, c.travel(ids));
    x1(2, 1) += 0.03;
    src = call(x0, x1);
    EXPECT_TRUE(c.holds(PrimitivePair::vertex_face, src, c.travel(ids)));
    x1(0, 2) += 0.03;
    src = call(x0, x1);
    EXPECT_FALSE(c.holds(PrimitivePair::vertex_face, src, c.travel(ids)));
    // No slack, no certificate; a NaN travel holds nothing.
    c.set(PrimitivePair::vertex_face, src, 0.0, c.travel(ids));
    EXPECT_FALSE(c.holds(PrimitivePair::vertex_face, src, c.travel(ids)));
    c.set(PrimitivePair::vertex_face, src, 1.0, c.travel(ids));
    EXPECT_FALSE(c.holds(PrimitivePair::vertex_face, src, std::nan("")));
}

// Distances do not change under a common translation: a call's mean motion is taken off the
// travel when that makes it smaller, so a certificate outlives a cloth carried far as a whole,
// but not a pair that closes up; and whatever the motions, a certificate that holds is right.
TEST(PairCertificates, ACommonMotionIsTakenOffTheTravel)
{
    ThreeTriangles s;
    PrimitiveBroadphase bp(s.tris, 9, PrimitiveCull::tiles);
    PairCertificates c(9);
    const std::array<std::uint32_t, 4> ids{3, 0, 1, 2};
    const auto vf = PrimitivePair::vertex_face;
    const auto call = [&](const Positions& x0, const Positions& x1) {
        bp.find(x0, x1, 0.3);
        c.update(bp, x0, x1);
        return source_of(bp);
    };
    // Vertex 3 is 0.5 above triangle 0: beyond a threshold of 0.3 by 0.2, certified as 0.1.
    std::uint32_t src = call(s.x, s.x);
    c.set(vf, src, 0.1, c.travel(ids));
    // Everything carried by 4.1 at both ends (the plain travel of the pair would be 16.4).
    Positions x0 = s.x, x1 = s.x;
    x0.colwise() += Vec3(3, -2, 1);
    x1.colwise() += Vec3(3.5, -2, 1);
    src = call(x0, x1);
    EXPECT_TRUE(c.holds(vf, src, c.travel(ids)));
    // The vertex alone comes 0.15 closer at t = 1: its own motion counts (the mean of one
    // particle's motion would spread it over all nine), and the certificate no longer holds.
    Positions x2 = x1;
    x2(2, 3) -= 0.15;
    src = call(x1, x2);
    EXPECT_FALSE(c.holds(vf, src, c.travel(ids)));

    // Random certified configurations moved by random common motions, small deformations and a
    // drift of the vertex towards the triangle (up to 0.3 in five calls, against 0.2 beyond the
    // threshold, so that a certificate that holds too long is caught): whenever the certificate
    // holds, the motion stays beyond the threshold.
    std::mt19937_64 g(31);
    const double sep = 0.3;
    int held = 0, refused = 0, close = 0;
    for (int trial = 0; trial < 300; ++trial) {
        PrimitiveBroadphase bpt(s.tris, 9, PrimitiveCull::tiles);
        PairCertificates ct(9);
        Positions a = s.x;
        for (Eigen::Index p = 0; p < 9; ++p) a.col(p) += rnd(g, 0.05);
        const auto corners = [&](const Positions& x) { return PairCorners{x.col(3), x.col(0), x.col(1), x.col(2)}; };
        bpt.find(a, a, sep);
        ct.update(bpt, a, a);
        const SweptCheck r = swept_check(vf, corners(a), corners(a), sep);
        ASSERT_GT(r.slack, 0.0);
        ct.set(vf, source_of(bpt), r.slack, ct.travel(ids));
        for (int k = 0; k < 5; ++k) {
            const Vec3 carry = rnd(g, 2.0);
            std::uniform_real_distribution<double> size(0.0, 0.03);
            const double noise = size(g);
            std::uniform_real_distribution<double> drift(0.0, 0.06);
            Positions b = a;
            for (Eigen::Index p = 0; p < 9; ++p) b.col(p) += carry + rnd(g, noise);
            b(2, 3) -= drift(g);
            bpt.find(a, b, sep);
            ct.update(bpt, a, b);
            close += sampled_min(vf, corners(a), corners(b)) <= sep ? 1 : 0;
            if (ct.holds(vf, source_of(bpt), ct.travel(ids))) {
                ++held;
                EXPECT_GT(sampled_min(vf, corners(a), corners(b)), sep) << "trial " << trial << " call " << k;
            } else {
                ++refused;
            }
            a = b;
        }
    }
    EXPECT_GT(held, 200);
    EXPECT_GT(refused, 100);
    EXPECT_GT(close, 20);  // motions a wrong certificate would let through exist
}

TEST(PairCertificates, CarriedOverARebuildAndStartedOverAfter4096Calls)
{
    ThreeTriangles s;
    PrimitiveBroadphase bp(s.tris, 9, PrimitiveCull::tiles);
    PairCertificates c(9);
    const std::array<std::uint32_t, 4> ids{3, 0, 1, 2};
    bp.find(s.x, s.x, 0.3);
    c.update(bp, s.x, s.x);
    c.set(PrimitivePair::vertex_face, source_of(bp), 0.1, c.travel(ids));
    // The far triangle jumps: the mean of x1 moves with it, every vertex leaves its cached box,
    // and the three tiles' pairs are found again (a partial rebuild: three tiles are within its
    // limit of eight); the pair's certificate is carried over.
    Positions x = s.x;
    x.row(1).segment(6, 3).array() += 30.0;
    const auto before = bp.rebuilds();
    bp.find(x, x, 0.3);
    c.update(bp, x, x);
    ASSERT_EQ(bp.rebuilds(), before);
    ASSERT_EQ(bp.partial_rebuilds(), 1u);
    EXPECT_TRUE(c.holds(PrimitivePair::vertex_face, source_of(bp), c.travel(ids)));
    // Another margin: the list is rebuilt in full; carried over again.
    bp.find(x, x, 0.31);
    c.update(bp, x, x);
    ASSERT_EQ(bp.rebuilds(), before + 1);
    EXPECT_TRUE(c.holds(PrimitivePair::vertex_face, source_of(bp), c.travel(ids)));
    for (int i = 0; i < 4096; ++i) {
        bp.find(x, x, 0.31);
        c.update(bp, x, x);
    }
    EXPECT_FALSE(c.holds(PrimitivePair::vertex_face, source_of(bp), c.travel(ids)));
}

using HitKey = std::tuple<int, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>;

std::set<HitKey> keys_of(const std::vector<CcdResponse::Hit>& hits)
{
    std::set<HitKey> k;
    for (const auto& h : hits) k.insert({static_cast<int>(h.kind), h.ids[0], h.ids[1], h.ids[2], h.ids[3]});
    return k;
}

TEST(CcdResponse, DetectionsWithCertificatesFindWhatAFreshDetectionFinds)
{
    const SyntheticConfiguration cfg = crumpled_ball(16, 3);
    const auto tris = grid_triangles(cfg.grid);
    const auto n = static_cast<std::uint32_t>(cfg.x.cols());
    const CcdParams params{kCcdSeparation * cfg.thickness, 4};
    CcdResponse warm(tris, n, params);
    std::mt19937_64 g(5);
    Positions x0 = cfg.x;
    std::size_t hits = 0, extra_checked = 0;
    for (int step = 0; step < 40; ++step) {
        Positions x1 = x0;
        for (std::uint32_t p = 0; p < n; ++p) x1.col(p) += rnd(g, 0.15 * cfg.h);
        const auto found = keys_of(warm.detect(x0, x1, false));
        CcdResponse fresh(tris, n, params);
        const auto& fresh_hits = fresh.detect(x0, x1, false);
        hits += fresh_hits.size();
        for (const auto& h : fresh_hits) {
            if (found.count({static_cast<int>(h.kind), h.ids[0], h.ids[1], h.ids[2], h.ids[3]})) continue;
            // Left out by a certificate: it must be apart by more than the separation.
            PairCorners a, b;
            for (std::size_t k = 0; k < 4; ++k) {
                a[k] = x0.col(h.ids[k]);
                b[k] = x1.col(h.ids[k]);
            }
            EXPECT_GT(sampled_min(h.kind, a, b), params.separation) << "step " << step;
            ++extra_checked;
        }
        for (const auto& k : found) EXPECT_TRUE(keys_of(fresh_hits).count(k)) << "step " << step;
        x0 = x1;
    }
    EXPECT_GT(hits, 100u);  // the motion brings pairs within the separation
    EXPECT_LT(extra_checked, hits / 10 + 1);
}

// A second call on the same substep (the same x0) after some x1 moved, as a strain-limiting
// round does (engine.cpp): the response tests only the pairs of the moved particles, and ends
// exactly where a fresh response given the same motion ends; after a detect() call of its own in
// between, too.
TEST(CcdResponse, ASecondCallOnTheSameSubstepEndsAsAFreshOne)
{
    const SyntheticConfiguration cfg = crumpled_ball(16, 3);
    const auto tris = grid_triangles(cfg.grid);
    const auto n = static_cast<std::uint32_t>(cfg.x.cols());
    const CcdParams params{kCcdSeparation * cfg.thickness, 4};
    const Eigen::VectorXd mass = Eigen::VectorXd::Ones(n), inv_mass = Eigen::VectorXd::Ones(n);
    std::mt19937_64 g(9);
    std::uniform_int_distribution<std::uint32_t> pick(0, n - 1);
    CcdResponse again(tris, n, params);
    Positions x0 = cfg.x;
    std::uint64_t second_hits = 0;
    int unchanged = 0;
    for (int step = 0; step < 12; ++step) {
        Positions x1 = x0;
        for (std::uint32_t p = 0; p < n; ++p) x1.col(p) += rnd(g, 0.1 * cfg.h);
        CcdStats st;
        again.apply(x0, x1, mass, inv_mass, st);
        // Some particles moved on (by up to a spacing, so into other primitives), the rest kept;
        // the call on that motion ends as a fresh response's.
        const auto move_some_and_compare = [&](const char* when) {
            for (int k = 0; k < 12; ++k) x1.col(pick(g)) += rnd(g, cfg.h);
            Positions fresh_x1 = x1;
            CcdStats st_again, st_fresh;
            again.apply(x0, x1, mass, inv_mass, st_again);
            CcdResponse fresh(tris, n, params);
            fresh.apply(x0, fresh_x1, mass, inv_mass, st_fresh);
            EXPECT_EQ(st_again.colliding_pairs, st_fresh.colliding_pairs) << "step " << step << ", " << when;
            EXPECT_EQ(st_again.impact_zones, st_fresh.impact_zones) << "step " << step << ", " << when;
            EXPECT_TRUE(x1 == fresh_x1) << "step " << step << ", " << when;
            second_hits += st_again.colliding_pairs;
        };
        move_some_and_compare("first round");
        move_some_and_compare("second round");
        // A detect() call between two calls (on other positions) moves the broad phase's view:
        // the next call starts afresh, and still ends as a fresh response.
        Positions elsewhere = x1;
        for (std::uint32_t p = 0; p < n; ++p) elsewhere.col(p) += rnd(g, 2.0 * cfg.h);
        again.detect(x0, elsewhere, false);
        move_some_and_compare("after a detect() call");
        // Nothing moved since: the same positions again, nothing to do.
        const Positions kept = x1;
        CcdStats st_still;
        again.apply(x0, x1, mass, inv_mass, st_still);
        unchanged += x1 == kept && st_still.colliding_pairs == 0 ? 1 : 0;
        x0 = x1;
    }
    EXPECT_GT(second_hits, 50u);  // the moved particles do run into other primitives
    EXPECT_EQ(unchanged, 12);
}

}  // namespace
}  // namespace fixdec

namespace fixdec {
namespace {

TEST(PrimitiveBroadphase, ChangedVerticesGiveTheirPairsOfAFullSearch)
{
    const SyntheticConfiguration cfg = crumpled_ball(16, 7);
    const auto tris = grid_triangles(cfg.grid);
    const auto n = static_cast<std::uint32_t>(cfg.x.cols());
    const double margin = 0.05 * cfg.h;
    PrimitiveBroadphase bp(tris, n, PrimitiveCull::tiles);
    std::mt19937_64 g(9);
    Positions x0 = cfg.x, x1 = cfg.x;
    for (std::uint32_t p = 0; p < n; ++p) x1.col(p) += rnd(g, 0.1 * cfg.h);
    bp.find(x0, x1, margin);
    int partial = 0;
    for (int round = 0; round < 20; ++round) {
        std::vector<std::uint8_t> changed(n, 0);
        for (int k = 0; k < 12; ++k) {
            const auto p = static_cast<std::uint32_t>(g() % n);
            changed[p] = 1;
            x1.col(p) += rnd(g, round < 15 ? 0.02 * cfg.h : 2.0 * cfg.h);  // the last rounds escape the skin
        }
        const auto rebuilds = bp.rebuilds();
        bp.find(x0, x1, margin, &changed);
        partial += bp.rebuilds() == rebuilds ? 1 : 0;
        PrimitiveBroadphase fresh(tris, n, PrimitiveCull::tiles);
        fresh.find(x0, x1, margin);
        const auto& edges = bp.edges();
        const auto touches = [&](const std::array<std::uint32_t, 4>& ids) {
            return changed[ids[0]] || changed[ids[1]] || changed[ids[2]] || changed[ids[3]];
        };
        std::set<std::pair<std::uint32_t, std::uint32_t>> want_vf, got_vf, want_ee, got_ee;
        for (const auto& c : fresh.vertex_face()) {
            const Triangle& t = tris[c.f];
            if (touches({c.v, t[0], t[1], t[2]})) want_vf.insert({c.v, c.f});
        }
        for (const auto& c : bp.vertex_face()) {
            const Triangle& t = tris[c.f];
            if (touches({c.v, t[0], t[1], t[2]})) got_vf.insert({c.v, c.f});
        }
        for (const auto& c : fresh.edge_edge())
            if (touches({edges[c.e0].a, edges[c.e0].b, edges[c.e1].a, edges[c.e1].b})) want_ee.insert({c.e0, c.e1});
        for (const auto& c : bp.edge_edge())
            if (touches({edges[c.e0].a, edges[c.e0].b, edges[c.e1].a, edges[c.e1].b})) got_ee.insert({c.e0, c.e1});
        EXPECT_EQ(got_vf, want_vf) << "round " << round;
        EXPECT_EQ(got_ee, want_ee) << "round " << round;
        EXPECT_FALSE(want_vf.empty() && want_ee.empty()) << "round " << round;
        // Every pair of the output stands where vertex_face_source() says in the kept list.
        for (std::size_t i = 0; i < bp.vertex_face().size(); ++i)
            EXPECT_EQ(bp.cached_vertex_faces()[bp.vertex_face_source()[i]], bp.vertex_face()[i]);
        for (std::size_t i = 0; i < bp.edge_edge().size(); ++i)
            EXPECT_EQ(bp.cached_edge_edges()[bp.edge_edge_source()[i]], bp.edge_edge()[i]);
    }
    EXPECT_GE(partial, 10);  // most rounds took the partial path
}

}  // namespace
}  // namespace fixdec

namespace fixdec {
namespace {

std::pair<std::set<VertexFaceCandidate>, std::set<EdgeEdgeCandidate>> pair_sets(const PrimitiveBroadphase& bp)
{
    return {{bp.vertex_face().begin(), bp.vertex_face().end()}, {bp.edge_edge().begin(), bp.edge_edge().end()}};
}

TEST(PrimitiveBroadphase, ACommonTranslationKeepsTheListAndItsPairs)
{
    const SyntheticConfiguration cfg = crumpled_ball(16, 4);
    const auto tris = grid_triangles(cfg.grid);
    const auto n = static_cast<std::uint32_t>(cfg.x.cols());
    const double margin = 0.05 * cfg.h;
    PrimitiveBroadphase bp(tris, n, PrimitiveCull::tiles);
    bp.find(cfg.x, cfg.x, margin);
    const auto rebuilds = bp.rebuilds();
    std::mt19937_64 g(3);
    Positions x = cfg.x;
    for (int step = 0; step < 10; ++step) {
        // The whole cloth falls by 3 spacings a step (far beyond the skin) and jitters a little.
        Positions y = x;
        for (std::uint32_t p = 0; p < n; ++p) y.col(p) += Vec3(0.0, 0.0, -3.0 * cfg.h) + rnd(g, 0.01 * cfg.h);
        bp.find(x, y, margin);
        PrimitiveBroadphase fresh(tris, n, PrimitiveCull::tiles);
        fresh.find(x, y, margin);
        EXPECT_EQ(pair_sets(bp), pair_sets(fresh)) << "step " << step;
        x = y;
    }
    // Each swept box spans 3 spacings, so the first call after the start rebuilds; later ones
    // translate with the mean and keep the list.
    EXPECT_LE(bp.rebuilds(), rebuilds + 2);
    // Half the cloth stops while the other half falls on: no common translation; still exact.
    for (int step = 0; step < 5; ++step) {
        Positions y = x;
        for (std::uint32_t p = 0; p < n; ++p)
            if (p % 16 < 8) y.col(p) += Vec3(0.0, 0.0, -0.5 * cfg.h);
        bp.find(x, y, margin);
        PrimitiveBroadphase fresh(tris, n, PrimitiveCull::tiles);
        fresh.find(x, y, margin);
        EXPECT_EQ(pair_sets(bp), pair_sets(fresh)) << "step " << step;
        x = y;
    }
}

}  // namespace
}  // namespace fixdec
