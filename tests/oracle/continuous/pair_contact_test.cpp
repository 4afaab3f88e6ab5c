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
#include "oracle/continuous/sample_queries.hpp"
#include "oracle/continuous/vertex_face_ccd.hpp"
#include "support/sample_query_files.hpp"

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

// A primitive lying in an axis-aligned plane and the other meeting it there only along an edge
// (a face with one corner lifted) or at an endpoint (an edge with one end lifted): the contacts
// the plane-edge stage certifies (plane_edge_first_contact_*, on the face's boundary, where the
// filter cannot see them), timed by the exact bisection. The same answer as the exact check and
// the same time, bit for bit; most contacts decided so. The lifted point stays strictly on one
// side, or touches the plane at t = 0 or t = 1 only, or crosses it (not for this stage: then the
// other steps decide); motion large, or tiny against the coordinates (0.5 + 1e-6 steps).
Query plane_edge_query(std::mt19937& rng, bool vf, int i)
{
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int axis = i % 3;
    const bool tiny = i % 4 >= 2;
    const double level = i % 2 ? 0.0 : 0.3 * u(rng);
    Query q;
    for (int k = 0; k < 4; ++k) {
        Vec3 p =
            tiny ? Vec3(0.5 + 0.01 * u(rng), 0.5 + 0.01 * u(rng), 0.5 + 0.01 * u(rng)) : Vec3(u(rng), u(rng), u(rng));
        p[axis] = level;
        q[k] = p;
        Vec3 d = tiny ? Vec3(0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng)) : Vec3(u(rng), u(rng), u(rng));
        d[axis] = 0.0;
        q[k + 4] = q[k] + d;
    }
    // The lifted point: a face corner (vf) or an endpoint of the second edge.
    const int lifted = vf ? 1 + i % 3 : 2 + i % 2;
    const double h0 = 0.2 * std::abs(u(rng)) + 1e-3, h1 = 0.2 * std::abs(u(rng)) + 1e-3;
    const double sign = u(rng) < 0 ? -1.0 : 1.0;
    switch ((i / 4) % 5) {
    case 0: q[lifted][axis] += sign * h0, q[lifted + 4][axis] += sign * h1; break;
    case 1: q[lifted + 4][axis] += sign * h1; break;                                     // in the plane at t = 0
    case 2: q[lifted][axis] += sign * h0; break;                                         // lands in the plane at t = 1
    case 3: q[lifted][axis] += sign * h0, q[lifted + 4][axis] -= sign * h1; break;       // crosses it
    default: q[lifted][axis] += sign * 1e-9, q[lifted + 4][axis] += sign * 1e-9; break;  // barely lifted
    }
    return q;
}

TEST(PairContact, PlaneEdgeContactsAgreeWithTheExactCheck)
{
    std::mt19937 rng(314);
    // contacts: inside the step (0 < t < 1) with the lifted point never crossing the plane (the
    // stage's configurations); by_stage: those the stage alone certified.
    int by_stage[2] = {0, 0}, contacts[2] = {0, 0};
    for (int i = 0; i < 4000; ++i)
        for (int vf = 0; vf < 2; ++vf) {
            const Query q = plane_edge_query(rng, vf == 1, i);
            const PairContact got = vf ? staged_vf(q) : staged_ee(q);
            const std::optional<double> want = vf ? exact_vf(q) : exact_ee(q);
            expect_same(got, want, q, vf ? "plane-edge vertex-face" : "plane-edge edge-edge", -3);
            if (testing::Test::HasFailure()) return;
            const bool inside = want && *want > 0.0 && *want < 1.0 && (i / 4) % 5 != 3;
            contacts[vf] += inside;
            // The stage alone: a collision it certifies is the exact first contact, bit for bit.
            // Its precondition: apart_at_start only when the pair does not touch at t = 0.
            const bool apart_at_start = !want || *want > 0.0;
            const CertifiedContact c =
                vf ? plane_edge_first_contact_vertex_face(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7],
                                                          apart_at_start)
                   : plane_edge_first_contact_edge_edge(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], apart_at_start);
            if (c.verdict == FilterVerdict::undecided) continue;
            ASSERT_EQ(c.verdict, FilterVerdict::collides) << describe(q);
            ASSERT_TRUE(c.exact_time);
            ASSERT_TRUE(want.has_value()) << describe(q);
            by_stage[vf] += inside;
            const std::array<Vec3, 4> x0{q[0], q[1], q[2], q[3]}, x1{q[4], q[5], q[6], q[7]};
            EXPECT_EQ(exact_root_time(x0, x1, c.root, c.lo, c.hi), *want) << describe(q);
        }
    for (int vf = 0; vf < 2; ++vf) {
        std::printf("plane-edge %s: contacts inside the step %d, certified by the stage %d\n",
                    vf ? "vertex-face" : "edge-edge", contacts[vf], by_stage[vf]);
        EXPECT_GT(contacts[vf], 400);
        EXPECT_GT(by_stage[vf], contacts[vf] / 2);
    }
}

// Crossings with motion tiny against the coordinates (a cloth at 0.5 m moving 1e-6 per step),
// in 3D and in one plane: doubles cannot bracket the time to kCertifiedTimeError, so the filter's
// certified contacts are timed by the exact bisection (certified_exact_time), bit for bit the
// exact check's time.
TEST(PairContact, TinyMotionCrossingsAreTimedExactly)
{
    std::mt19937 rng(2718);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto random = [&] { return Vec3(u(rng), u(rng), u(rng)); };
    int exact_timed[2][2] = {{0, 0}, {0, 0}}, contacts[2][2] = {{0, 0}, {0, 0}};
    for (int i = 0; i < 3000; ++i)
        for (int planar = 0; planar < 2; ++planar)
            for (int vf = 0; vf < 2; ++vf) {
                const double scale = i % 2 ? 1e-6 : 1e-4;
                // A triangle (or an edge) of size ~0.01 near (0.5, 0.5, 0.5), in the plane y = 0.5
                // when planar; n: its normal (planar: an in-plane normal of the crossed edge).
                Query q;
                for (int k = 0; k < 4; ++k) {
                    q[k] = Vec3(0.5, 0.5, 0.5) + 0.01 * random();
                    if (planar) q[k].y() = 0.5;
                }
                const Vec3 up(0, 1, 0);
                const double before = scale * (0.5 + std::abs(u(rng))), after = scale * (0.5 + std::abs(u(rng)));
                if (vf) {
                    const Vec3 face = (q[2] - q[1]).cross(q[3] - q[1]);
                    if (planar) {  // the vertex enters through the edge (f0, f1), from outside
                        Vec3 n = (q[2] - q[1]).cross(up).normalized();
                        if (n.dot(q[3] - q[1]) > 0) n = -n;
                        const Vec3 on = q[1] + (0.2 + 0.6 * std::abs(u(rng))) * (q[2] - q[1]);
                        q[0] = on + before * n;
                        q[4] = on - after * n;
                    } else {  // the vertex passes through the face's plane inside the face
                        const Vec3 n = face.normalized();
                        double w[3] = {0.1 + std::abs(u(rng)), 0.1 + std::abs(u(rng)), 0.1 + std::abs(u(rng))};
                        const double sum = w[0] + w[1] + w[2];
                        const Vec3 in = (w[0] * q[1] + w[1] * q[2] + w[2] * q[3]) / sum;
                        q[0] = in + before * n;
                        q[4] = in - after * n;
                    }
                    for (int k = 1; k < 4; ++k) q[k + 4] = q[k] + 0.1 * scale * random();
                } else {
                    // The second edge, across the first's middle: it passes through the first
                    // (3D: along their common normal; planar: one endpoint reaches the first).
                    const Vec3 along = q[1] - q[0], mid = (q[0] + q[1]) / 2.0;
                    const Vec3 n = planar ? along.cross(up).normalized() : along.cross(random()).normalized();
                    const Vec3 across = planar ? n : along.cross(n).normalized();
                    if (planar) {
                        q[2] = mid + before * n;
                        q[3] = mid + 0.005 * n;
                        q[6] = mid - after * n;
                        q[7] = q[3] - (before + after) * n;
                    } else {
                        q[2] = mid - 0.005 * across + before * n;
                        q[3] = mid + 0.005 * across + before * n;
                        q[6] = q[2] - (before + after) * n;
                        q[7] = q[3] - (before + after) * n;
                    }
                    for (int k = 0; k < 2; ++k) q[k + 4] = q[k] + 0.1 * scale * random();
                }
                if (planar) {  // everything in the plane y = 0.5 exactly
                    for (Vec3& p : q) p.y() = 0.5;
                }
                const PairContact got = vf ? staged_vf(q) : staged_ee(q);
                const std::optional<double> want = vf ? exact_vf(q) : exact_ee(q);
                expect_same(got, want, q, vf ? "tiny-motion vertex-face" : "tiny-motion edge-edge", -4);
                if (testing::Test::HasFailure()) return;
                exact_timed[planar][vf] += got.path == ContactPath::certified_exact_time;
                contacts[planar][vf] += want.has_value();
            }
    for (int planar = 0; planar < 2; ++planar)
        for (int vf = 0; vf < 2; ++vf) {
            std::printf("tiny motion, %s %s: contacts %d, timed exactly %d\n", planar ? "planar" : "3D",
                        vf ? "vertex-face" : "edge-edge", contacts[planar][vf], exact_timed[planar][vf]);
            EXPECT_GT(contacts[planar][vf], 1000);
            EXPECT_GT(exact_timed[planar][vf], contacts[planar][vf] / 2);
        }
}

// The staged narrow phase on every Sample-Queries query (EXTERNAL ground truth: the gt column),
// on the doubles (every upstream coordinate is one): 0 false positives, 0 false negatives, and
// a time of impact exactly the exact check's wherever a step other than the bracketed filter
// decided.
TEST(PairContact, AgreesWithEverySampleQueriesGroundTruthLabel)
{
    FIXDEC_REQUIRE_DATA();
    const auto files = test::sample_query_files();
    ASSERT_FALSE(files.empty());
    std::size_t total = 0, fp = 0, fn = 0;
    std::map<ContactPath, int> paths;
    for (const auto& file : files) {
        for (const SampleQuery& sq : read_sample_queries(file.path)) {
            if (!sq.exact_doubles) continue;
            const Query& q = sq.doubles;
            const bool vf = file.kind == QueryKind::vertex_face;
            const PairContact got = vf ? staged_vf(q) : staged_ee(q);
            ++total;
            ++paths[got.path];
            fp += got.t.has_value() && !sq.expected;
            fn += !got.t.has_value() && sq.expected;
            EXPECT_EQ(got.t.has_value(), sq.expected) << file.path.string() << ":" << sq.line;
            const std::optional<double> want = vf ? exact_vf(q) : exact_ee(q);
            expect_same(got, want, q, vf ? "sample vertex-face" : "sample edge-edge", -5);
        }
    }
    std::string line;
    for (const auto& [p, count] : paths)
        line += " " + std::to_string(static_cast<int>(p)) + ":" + std::to_string(count);
    std::printf("Sample-Queries through the staged narrow phase: %zu queries, FP %zu, FN %zu; paths%s\n", total, fp, fn,
                line.c_str());
    EXPECT_EQ(total, 3324u);
    EXPECT_EQ(fp, 0u);
    EXPECT_EQ(fn, 0u);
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
