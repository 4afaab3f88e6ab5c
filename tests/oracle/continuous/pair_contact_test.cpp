// The staged narrow phase of the continuous oracle (pair_contact.hpp) against the exact rational
// check alone, on thousands of random and near-degenerate moving pairs: the same answer and the
// same time of impact, bit for bit, whichever step decided (a certified crossing's time: within
// kCertifiedTimeError of the exact root). Each step must decide some of the
// pairs, so that a wrong shortcut in any of them shows. Also apart_before_end_* against the exact
// check on pairs exactly coplanar at t = 1, and the float swept boxes of CrossingFinder on boxes
// that touch at a single double value.
#include "oracle/continuous/pair_contact.hpp"

#include "oracle/continuous/certified_filter.hpp"
#include "oracle/continuous/crossing_finder.hpp"
#include "oracle/continuous/edge_edge_ccd.hpp"
#include "oracle/continuous/rational_point.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>
#include <string>

namespace fixdec::oracle {
namespace {

using Query = std::array<Vec3, 8>;  // Sample-Queries order: 4 points at t = 0, then at t = 1

std::optional<double> exact_vf(const Query& d)
{
    const RationalQuery q = to_rational_query(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]);
    return vertex_face_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
}

std::optional<double> exact_ee(const Query& d)
{
    const RationalQuery q = to_rational_query(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]);
    return edge_edge_first_contact(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
}

PairContact staged_vf(const Query& d) { return vertex_face_contact(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]); }
PairContact staged_ee(const Query& d) { return edge_edge_contact(d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]); }

// Random queries of many shapes, each a case named for the failure message.
class Generator {
public:
    explicit Generator(unsigned seed) : m_rng(seed) {}

    // Small integers over a small denominator: exact coplanarity, collinearity, touching and
    // coincidence are frequent.
    Vec3 grid_point(int range = 3, double den = 2.0)
    {
        std::uniform_int_distribution<int> d(-range, range);
        return Vec3(d(m_rng), d(m_rng), d(m_rng)) / den;
    }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(m_rng); }
    Vec3 uniform_point(double r) { return Vec3(uniform(-r, r), uniform(-r, r), uniform(-r, r)); }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(m_rng); }

    // One query of shape `shape` (0 .. kShapes - 1); `vf` says how points 1..3 are read.
    Query make(int shape, bool vf)
    {
        Query q;
        switch (shape) {
        case 0:  // small-integer points, independent motion
            for (auto& p : q) p = grid_point();
            return q;
        case 1:  // small-integer points, no motion
            for (int i = 0; i < 4; ++i) q[i] = q[i + 4] = grid_point();
            return q;
        case 2:  // everything in the plane y = 0 (a sheet pressed flat), moving in it
            for (auto& p : q) p = Vec3(grid_point().x(), 0.0, grid_point().z());
            return q;
        case 3: {  // flat in y = 0, the first point (or edge) lands on the plane at t = 1
            for (auto& p : q) p = Vec3(grid_point().x(), 0.0, grid_point().z());
            q[0].y() = uniform(0.01, 1.0);
            if (!vf) q[1].y() = uniform(0.01, 1.0);
            return q;
        }
        case 4: {  // touching at t = 0: on the face (on the other edge), then moving off or through
            const Vec3 a = grid_point(), b = grid_point(), c = grid_point();
            const double s = pick(5) / 4.0, r = (1.0 - s) * (pick(5) / 4.0);
            if (vf) {
                q[0] = a + s * (b - a) + r * (c - a);
                q[1] = a;
                q[2] = b;
                q[3] = c;
            } else {
                const Vec3 p = a + s * (b - a);  // on edge (a, b); the other edge passes through p
                q[0] = a;
                q[1] = b;
                q[2] = p - (c - a);
                q[3] = p + (c - a);
            }
            for (int i = 0; i < 4; ++i) q[i + 4] = q[i] + (pick(3) == 0 ? Vec3::Zero() : grid_point(2, 4.0));
            return q;
        }
        case 5:  // parallel edges / a point moving parallel to the face's plane
            q[0] = grid_point();
            q[1] = q[0] + Vec3(1, 0, 0);
            q[2] = grid_point();
            q[3] = q[2] + (vf ? Vec3(0, 0, 1) : Vec3(2, 0, 0));
            for (int i = 0; i < 4; ++i) q[i + 4] = q[i] + Vec3(pick(3) - 1, 0, pick(3) - 1) / 2.0;
            return q;
        case 6: {  // tiny motion near contact: 1e-12 jitter on a touching configuration
            q = make(4, vf);
            for (auto& p : q) p += uniform_point(1e-12);
            return q;
        }
        case 7: {  // large coordinates: a small-integer query shifted by 1e12 (or scaled by 1e74 / 1e76)
            q = make(pick(5), vf);
            const int kind = pick(3);
            for (auto& p : q) p = kind == 0 ? Vec3(p + Vec3(1e12, -1e12, 1e12)) : Vec3(p * (kind == 1 ? 1e74 : 1e76));
            return q;
        }
        case 8:  // generic floating-point positions, large motion (crossings with t in (0, 1))
            for (int i = 0; i < 4; ++i) {
                q[i] = uniform_point(1.0);
                q[i + 4] = q[i] + uniform_point(1.5);
            }
            return q;
        default:  // zero-length edge or zero-area face at some time
            q = make(0, vf);
            q[3] = q[2];
            if (pick(2) == 0) q[7] = q[6];
            return q;
        }
    }
    static constexpr int kShapes = 10;

private:
    std::mt19937 m_rng;
};

std::string describe(const Query& q)
{
    std::string s;
    char buf[96];
    for (const Vec3& p : q) {
        std::snprintf(buf, sizeof buf, "(%.17g, %.17g, %.17g) ", p.x(), p.y(), p.z());
        s += buf;
    }
    return s;
}

void expect_same(const PairContact& got, const std::optional<double>& want, const Query& q, const char* kind, int shape)
{
    ASSERT_EQ(got.t.has_value(), want.has_value())
        << kind << " shape " << shape << " path " << static_cast<int>(got.path) << ": " << describe(q);
    if (want && got.path == ContactPath::certified_crossing) {
        // A certified time: within kCertifiedTimeError of the exact root, which the exact check's
        // double is within 2^-52 of (approximate() rounds toward zero); strictly inside (0, 1).
        EXPECT_LE(std::abs(*got.t - *want), kCertifiedTimeError + 0x1p-52)
            << kind << " shape " << shape << ": " << describe(q);
        EXPECT_GT(*got.t, 0.0) << describe(q);
        EXPECT_LT(*got.t, 1.0) << describe(q);
    } else if (want) {
        // Bit for bit: the logged time of impact is the exact check's.
        EXPECT_EQ(*got.t, *want) << kind << " shape " << shape << " path " << static_cast<int>(got.path) << ": "
                                 << describe(q);
    }
}

TEST(PairContact, AgreesWithTheExactCheckOnRandomAndDegeneratePairs)
{
    std::map<ContactPath, int> paths[2];
    int contacts[2] = {0, 0}, at_end[2] = {0, 0};
    Generator gen(2026);
    for (int i = 0; i < 3000; ++i) {
        const int shape = i % Generator::kShapes;
        for (int vf = 0; vf < 2; ++vf) {
            const Query q = gen.make(shape, vf == 1);
            const PairContact got = vf ? staged_vf(q) : staged_ee(q);
            const std::optional<double> want = vf ? exact_vf(q) : exact_ee(q);
            expect_same(got, want, q, vf ? "vertex-face" : "edge-edge", shape);
            if (testing::Test::HasFatalFailure()) return;
            ++paths[vf][got.path];
            contacts[vf] += want.has_value();
            at_end[vf] += want && *want == 1.0;
        }
    }
    for (int vf = 0; vf < 2; ++vf) {
        std::string line = vf ? "vertex-face paths:" : "edge-edge paths:";
        for (const auto& [p, count] : paths[vf]) line += " " + std::to_string(count);
        std::printf("%s; contacts %d, at t = 1 %d\n", line.c_str(), contacts[vf], at_end[vf]);
    }
    // Every step decides some pairs of each kind, and the pairs are not all of one answer.
    for (int vf = 0; vf < 2; ++vf) {
        for (ContactPath p : {ContactPath::never_coplanar, ContactPath::separating_axis, ContactPath::touching_at_start,
                              ContactPath::filter_apart, ContactPath::certified_crossing, ContactPath::contact_at_end,
                              ContactPath::exact})
            EXPECT_GE(paths[vf][p], 20) << (vf ? "vertex-face" : "edge-edge") << " path " << static_cast<int>(p);
        EXPECT_GT(contacts[vf], 300);
        EXPECT_LT(contacts[vf], 2700);
        EXPECT_GT(at_end[vf], 25);
    }
}

// Certified crossings where the coplanarity cubic has several roots in [0, 1]: a vertex held
// inside a triangle (in projection) whose corners swing up and down (y) across it while they
// slide in x and z, so that the triangle's plane passes the vertex up to three times within the
// step. The certified time must be the FIRST contact and within kCertifiedTimeError of it.
double coplanarity_at(const Query& q, double t)
{
    const auto at = [&](int k) { return Vec3((1 - t) * q[k] + t * q[k + 4]); };
    return (at(2) - at(1)).cross(at(3) - at(1)).dot(at(0) - at(1));
}

TEST(PairContact, CertifiedCrossingsAreTheFirstOfSeveralRoots)
{
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int certified = 0, several = 0;
    for (int i = 0; i < 6000; ++i) {
        Query q;
        // The vertex crosses the triangle's middle (so its barycentric weights change a lot) while
        // the corners, far out, swing across it and slide.
        q[0] = Vec3(0.8 * u(rng), 0.05 * u(rng), 0.8 * u(rng));
        q[4] = Vec3(0.8 * u(rng), 0.05 * u(rng), 0.8 * u(rng));
        for (int k = 0; k < 3; ++k) {
            const double angle = 2.0944 * k;
            q[1 + k] = Vec3(4 * std::cos(angle) + 0.8 * u(rng), u(rng), 4 * std::sin(angle) + 0.8 * u(rng));
            q[5 + k] = Vec3(4 * std::cos(angle) + 0.8 * u(rng), u(rng), 4 * std::sin(angle) + 0.8 * u(rng));
        }
        const PairContact got = staged_vf(q);
        const std::optional<double> want = exact_vf(q);
        expect_same(got, want, q, "vertex-face", -1);
        if (testing::Test::HasFailure()) return;
        if (got.path != ContactPath::certified_crossing) continue;
        ++certified;
        // Sign changes of the cubic on a fine grid (only to count the cases that test "first").
        int changes = 0;
        for (int k = 1; k <= 1000; ++k)
            changes += (coplanarity_at(q, (k - 1) / 1000.0) > 0) != (coplanarity_at(q, k / 1000.0) > 0);
        several += changes >= 2;
    }
    std::printf("certified %d, of which with several roots %d\n", certified, several);
    EXPECT_GT(certified, 500);
    EXPECT_GT(several, 10);
}

// Motion in one axis-aligned plane (the cloth pressed on the floor): every point keeps the same
// coordinate along one axis, exactly; the planar certified path (planar_first_contact_*) must
// agree with the exact check, and decide many of the contacts.
TEST(PairContact, PlanarMotionCertifiedCrossingsAgreeWithTheExactCheck)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int certified[2] = {0, 0}, contacts[2] = {0, 0};
    for (int i = 0; i < 1500; ++i) {
        const int axis = i % 3;
        const double level = i % 2 ? 0.0 : 0.3 * u(rng);
        for (int vf = 0; vf < 2; ++vf) {
            Query q;
            for (Vec3& p : q) {
                p = Vec3(u(rng), u(rng), u(rng));
                p[axis] = level;
            }
            const PairContact got = vf ? staged_vf(q) : staged_ee(q);
            const std::optional<double> want = vf ? exact_vf(q) : exact_ee(q);
            expect_same(got, want, q, vf ? "planar vertex-face" : "planar edge-edge", -2);
            if (testing::Test::HasFailure()) return;
            certified[vf] += got.path == ContactPath::certified_crossing;
            contacts[vf] += want.has_value();
        }
    }
    for (int vf = 0; vf < 2; ++vf) {
        std::printf("planar %s: contacts %d, certified %d\n", vf ? "vertex-face" : "edge-edge", contacts[vf],
                    certified[vf]);
        EXPECT_GT(certified[vf], contacts[vf] / 4);
    }
}

// apart_before_end_* on its own, on pairs exactly coplanar at t = 1 (its precondition): whenever
// it says apart on [0, 1), the exact first contact is none or t = 1; and it does say so often.
TEST(PairContact, ApartBeforeTheEndNeverHidesAnEarlierContact)
{
    Generator gen(7);
    int apart[2] = {0, 0}, earlier[2] = {0, 0};
    for (int i = 0; i < 2000; ++i)
        for (int vf = 0; vf < 2; ++vf) {
            Query q = gen.make(i % 2 == 0 ? 3 : 2, vf == 1);
            if (i % 4 == 1) {  // a moving face or edge that only reaches the plane y = 0 at t = 1
                q[2].y() = gen.uniform(-1.0, 1.0);
                q[6].y() = 0.0;
            }
            const bool says = vf ? apart_before_end_vertex_face(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7])
                                 : apart_before_end_edge_edge(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]);
            const std::optional<double> want = vf ? exact_vf(q) : exact_ee(q);
            if (want && *want < 1.0) ++earlier[vf];
            if (!says) continue;
            ++apart[vf];
            EXPECT_TRUE(!want || *want == 1.0) << (vf ? "vertex-face " : "edge-edge ") << describe(q);
        }
    for (int vf = 0; vf < 2; ++vf) {
        std::printf("%s: apart before the end %d, earlier contacts %d\n", vf ? "vertex-face" : "edge-edge", apart[vf],
                    earlier[vf]);
        EXPECT_GT(apart[vf], 500);
        EXPECT_GT(earlier[vf], 50);  // there were earlier contacts to hide
    }
}

// The float swept boxes of CrossingFinder keep a pair whose double boxes touch at one value that
// no float represents: a vertex sliding along the plane x = 0.1 of a triangle lying in it, and a
// vertex that stops exactly on a triangle's edge at x = 0.1 + 1e-17 (rounded to a double).
TEST(PairContact, FloatBoxesKeepPairsThatTouchAtOneDoubleValue)
{
    for (const double x : {0.1, 0.7, -0.1, std::nextafter(0.7, 1.0), 1.0 / 3.0, -1e-30, 1e30 / 3.0, 1e40}) {
        const double s = std::max(1.0, std::abs(x));
        Positions x0(3, 4), x1(3, 4);
        // Triangle in the plane X = x; vertex 3 moves in that plane onto the triangle.
        x0.col(0) = Vec3(x, 0, 0);
        x0.col(1) = Vec3(x, s, 0);
        x0.col(2) = Vec3(x, 0, s);
        x0.col(3) = Vec3(x, -s, 0.25 * s);
        x1 = x0;
        x1.col(3) = Vec3(x, 0, 0.25 * s);  // ends on the edge (0, 2)
        const std::vector<Triangle> F{{0, 1, 2}};
        CrossingFinder finder;
        std::vector<Crossing> got;
        finder.find(x0, x1, F, got);
        ASSERT_EQ(got.size(), 1u) << "x = " << x;
        EXPECT_EQ(got[0].kind, "vertex_face");
        EXPECT_EQ(got[0].t, 1.0);
        const std::vector<Crossing> want = find_crossings(x0, x1, F);
        ASSERT_EQ(want.size(), 1u);
        EXPECT_EQ(want[0].t, got[0].t);
        // And a vertex in a plane next to it (the next double below x) is kept by no box test
        // that matters: no crossing.
        x0.col(3).x() = x1.col(3).x() = std::nextafter(x, -1e300);
        finder.find(x0, x1, F, got);
        EXPECT_TRUE(got.empty()) << "x = " << x;
    }
}

}  // namespace
}  // namespace fixdec::oracle
