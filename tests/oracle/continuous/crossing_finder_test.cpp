// CrossingFinder against find_crossings (the same exact answer, the same order) on random small
// meshes, one call at a time and along a sequence of substeps where its candidate list is reused.
#include "oracle/continuous/crossing_finder.hpp"

#include "oracle/continuous/certified_filter.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <tuple>

namespace fixdec::oracle {
namespace {

struct Mesh {
    Positions x;
    std::vector<Triangle> F;
};

// n x n vertices, spacing h, at height z, squares split along one diagonal; appended to m.
void add_sheet(Mesh& m, int n, double h, const Vec3& corner)
{
    const auto base = std::uint32_t(m.x.cols());
    m.x.conservativeResize(3, m.x.cols() + n * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) m.x.col(base + j * n + i) = corner + Vec3(h * i, h * j, 0.0);
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const std::uint32_t a = base + j * n + i, b = a + 1, c = a + n, d = c + 1;
            m.F.push_back({a, b, d});
            m.F.push_back({a, d, c});
        }
}

void expect_same(const std::vector<Crossing>& got, const std::vector<Crossing>& want, const std::string& what)
{
    ASSERT_EQ(got.size(), want.size()) << what;
    for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].kind, want[k].kind) << what;
        EXPECT_EQ(got[k].ids, want[k].ids) << what;
        // The same time bit for bit, or one certified by the filter (pair_contact.hpp, step 4):
        // within kCertifiedTimeError of the exact root, so within 2^-44 of the exact double.
        EXPECT_NEAR(got[k].t, want[k].t, kCertifiedTimeError + 0x1p-52) << what;
        EXPECT_EQ(got[k].t == 0.0, want[k].t == 0.0) << what;  // what the oracle's t = 0 rule sees
    }
}

// One substep of a sequence: the finder's answer against find_crossings'; returns the latter.
std::vector<Crossing> judged_substep(CrossingFinder& finder, const Positions& x0, const Positions& x1, const Mesh& m,
                                     int s)
{
    std::vector<Crossing> got;
    finder.find(x0, x1, m.F, got);
    std::vector<Crossing> want = find_crossings(x0, x1, m.F);
    expect_same(got, want, "substep " + std::to_string(s));
    return want;
}

// Two 4 x 4 sheets 0.3 apart with jittered vertices, moved by random displacements of up to
// `step` per axis: both finders on the same substep.
TEST(CrossingFinder, AgreesWithFindCrossingsOnRandomMeshes)
{
    std::size_t total = 0;
    for (unsigned seed = 1; seed <= 40; ++seed) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> jitter(-0.1, 0.1), move(-0.6, 0.6);
        Mesh m;
        add_sheet(m, 4, 1.0, Vec3(0, 0, 0));
        add_sheet(m, 4, 1.0, Vec3(0.4, 0.3, 0.3));
        for (Eigen::Index v = 0; v < m.x.cols(); ++v) m.x.col(v) += Vec3(jitter(rng), jitter(rng), jitter(rng));
        Positions x1 = m.x;
        for (Eigen::Index v = 0; v < x1.cols(); ++v) x1.col(v) += Vec3(move(rng), move(rng), move(rng));
        CrossingFinder finder;
        std::vector<Crossing> got;
        finder.find(m.x, x1, m.F, got);
        const std::vector<Crossing> want = find_crossings(m.x, x1, m.F);
        expect_same(got, want, "seed " + std::to_string(seed));
        total += want.size();
    }
    EXPECT_GT(total, 100u);  // the meshes do cross: the comparison is not of two empty lists
}

// One finder along 60 substeps of a random walk: the candidate list is reused while the motion
// stays inside its margin and rebuilt when it leaves it; every answer matches find_crossings.
TEST(CrossingFinder, ReusedCandidatesAgreeAlongASequenceOfSubsteps)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-0.1, 0.1), move(-0.08, 0.08);
    Mesh m;
    add_sheet(m, 5, 1.0, Vec3(0, 0, 0));
    add_sheet(m, 4, 1.0, Vec3(0.6, 0.5, 0.15));
    for (Eigen::Index v = 0; v < m.x.cols(); ++v) m.x.col(v) += Vec3(jitter(rng), jitter(rng), jitter(rng));
    // The upper sheet sinks through the lower one over the sequence.
    const auto lower = Eigen::Index(25);
    CrossingFinder finder;
    Positions x0 = m.x;
    std::size_t total = 0;
    for (int s = 0; s < 60; ++s) {
        Positions x1 = x0;
        for (Eigen::Index v = 0; v < x1.cols(); ++v)
            x1.col(v) += Vec3(move(rng), move(rng), move(rng)) + (v >= lower ? Vec3(0, 0, -0.01) : Vec3::Zero());
        const std::vector<Crossing> want = judged_substep(finder, x0, x1, m, s);
        total += want.size();
        x0 = x1;
    }
    EXPECT_GT(total, 0u);
    EXPECT_EQ(finder.stats().calls, 60u);
    EXPECT_GT(finder.stats().rebuilds, 1u);   // the walk leaves the margin
    EXPECT_LT(finder.stats().rebuilds, 60u);  // and the list is reused in between
}

// start_contacts = false (the continuous oracle after its first substep): exactly
// find_crossings' answer less its contacts at t = 0. Two overlapping sheets in the plane z = 0
// sliding in it touch all along (contacts at t = 0) and cross edges within steps.
TEST(CrossingFinder, WithoutStartContactsDropsExactlyTheContactsAtTimeZero)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> move(-0.05, 0.05);
    Mesh m;
    add_sheet(m, 4, 1.0, Vec3(0, 0, 0));
    add_sheet(m, 4, 1.0, Vec3(0.37, 0.41, 0.0));
    CrossingFinder finder;
    std::vector<Crossing> got;
    Positions x0 = m.x;
    std::size_t at_zero = 0, later = 0;
    for (int s = 0; s < 12; ++s) {
        Positions x1 = x0;
        for (Eigen::Index v = 0; v < x1.cols(); ++v) x1.col(v) += Vec3(move(rng), move(rng), 0.0);
        finder.find(x0, x1, m.F, got, false);
        std::vector<Crossing> want;
        for (const Crossing& c : find_crossings(x0, x1, m.F)) {
            if (c.t == 0.0) {
                ++at_zero;
                continue;
            }
            want.push_back(c);
        }
        expect_same(got, want, "substep " + std::to_string(s));
        later += want.size();
        x0 = x1;
    }
    EXPECT_GT(at_zero, 50u);  // there were contacts at t = 0 to leave out
    EXPECT_GT(later, 0u);     // and crossings within steps to keep
}

// Partial rebuilds: two 12 x 12 sheets drifting slowly (inside their margins), and each substep
// two random vertices of a patch of the upper one jump through the lower one (out of their boxes), so their
// faces and edges get new pairs from a partial rebuild (the grids of the clean primitives, and
// the ones changed since directly) and cross the lower sheet. Every answer matches
// find_crossings; most rebuilds are partial.
TEST(CrossingFinder, PartialRebuildsAgreeWithFindCrossings)
{
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> jitter(-0.1, 0.1), drift(-0.004, 0.004), jump(-0.3, 0.3);
    Mesh m;
    add_sheet(m, 12, 1.0, Vec3(0, 0, 0));
    add_sheet(m, 12, 1.0, Vec3(0.4, 0.3, 0.25));
    for (Eigen::Index v = 0; v < m.x.cols(); ++v) m.x.col(v) += Vec3(jitter(rng), jitter(rng), 0.2 * jitter(rng));
    const int lower = 144;
    // From a 4 x 4 patch, so that the faces changed by one partial rebuild meet vertices changed
    // by earlier ones (their grid entries stale).
    std::uniform_int_distribution<int> pick(0, 15);
    CrossingFinder finder;
    Positions x0 = m.x;
    std::size_t total = 0, jumped = 0;
    for (int s = 0; s < 80; ++s) {
        Positions x1 = x0;
        for (Eigen::Index v = 0; v < x1.cols(); ++v) x1.col(v) += Vec3(drift(rng), drift(rng), drift(rng));
        int moved[2];
        for (int& v : moved) {
            const int k = pick(rng);
            v = lower + (4 + k / 4) * 12 + 4 + k % 4;
            // Down through the lower sheet (z = 0), or back up when below it.
            const double z = x1(2, v);
            x1.col(v) += Vec3(jump(rng), jump(rng), z > 0.0 ? -0.5 - z : 0.5 - z);
        }
        const std::vector<Crossing> want = judged_substep(finder, x0, x1, m, s);
        if (testing::Test::HasFailure()) return;
        total += want.size();
        for (const Crossing& c : want)
            for (const std::int64_t id : c.ids) jumped += id == moved[0] || id == moved[1];
        x0 = x1;
    }
    std::printf("crossings %zu (%zu ids of jumping vertices); rebuilds %llu, partial %llu of %llu calls\n", total,
                jumped, static_cast<unsigned long long>(finder.stats().rebuilds),
                static_cast<unsigned long long>(finder.stats().partial_rebuilds),
                static_cast<unsigned long long>(finder.stats().calls));
    EXPECT_GT(jumped, 100u);  // the jumping vertices' primitives do cross
    EXPECT_GT(finder.stats().partial_rebuilds, 40u);
    EXPECT_LT(finder.stats().rebuilds, 20u);
}

// Temporal coherence: two sheets side by side in the plane z = 0 (their neighbouring pairs
// decided by in-plane separating axes, which leave still-apart thresholds), the second sliding
// into the first a little each substep, sometimes with a jump between one call's end and the
// next call's start (inside the cached boxes). A pair kept apart by its threshold must have been
// apart: every answer matches find_crossings, and the thresholds do decide pairs.
TEST(CrossingFinder, StillApartThresholdsAgreeWithFindCrossings)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> wobble(-0.004, 0.004);
    Mesh m;
    add_sheet(m, 6, 1.0, Vec3(0, 0, 0));
    add_sheet(m, 5, 1.0, Vec3(5.4, 0.5, 0));
    const auto second = Eigen::Index(36);
    CrossingFinder finder(0.5);
    Positions x0 = m.x;
    std::size_t total = 0;
    for (int s = 0; s < 90; ++s) {
        if (s % 5 == 3)  // not where the previous call ended
            for (Eigen::Index v = second; v < x0.cols(); ++v) x0(0, v) -= 0.15;
        Positions x1 = x0;
        for (Eigen::Index v = 0; v < x1.cols(); ++v) {
            x1(0, v) += wobble(rng) + (v >= second ? -0.01 : 0.0);
            x1(1, v) += wobble(rng);
        }
        const std::vector<Crossing> want = judged_substep(finder, x0, x1, m, s);
        if (testing::Test::HasFailure()) return;
        total += want.size();
        x0 = x1;
    }
    std::printf("crossings %zu; still apart %llu, separating axis %llu; rebuilds %llu, partial %llu\n", total,
                static_cast<unsigned long long>(finder.stats().still_apart),
                static_cast<unsigned long long>(finder.stats().separating_axis),
                static_cast<unsigned long long>(finder.stats().rebuilds),
                static_cast<unsigned long long>(finder.stats().partial_rebuilds));
    EXPECT_GT(total, 20u);                        // the sheets do meet
    EXPECT_GT(finder.stats().still_apart, 500u);  // and thresholds decide many pairs
}

// Still apart by the pair's shape: two stacked sheets 0.3 apart carried together along x, 0.05
// a substep (their travel soon exceeds every gap, so travel alone decides nothing), with a
// wobble, and from substep 30 on the upper one sinking through the lower one (before that, some
// calls start with it below the lower one, not where the previous call ended). The pairs whose
// shape barely changes stay decided without a test; those that approach are tested again and
// their crossings found: every answer matches find_crossings.
TEST(CrossingFinder, ShapeCertificatesAgreeWithFindCrossings)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> wobble(-0.002, 0.002);
    Mesh m;
    add_sheet(m, 6, 1.0, Vec3(0, 0, 0));
    add_sheet(m, 5, 1.0, Vec3(0.45, 0.55, 0.3));
    for (Eigen::Index v = 0; v < m.x.cols(); ++v) m.x(2, v) += m.x(0, v);  // tilted: boxes meet
    const auto upper = Eigen::Index(36);
    CrossingFinder finder(0.5);
    Positions x0 = m.x;
    std::size_t total = 0;
    for (int s = 0; s < 60; ++s) {
        Positions x1 = x0;
        for (Eigen::Index v = 0; v < x1.cols(); ++v) {
            x1.col(v) += Vec3(0.05 + wobble(rng), wobble(rng), wobble(rng));
            if (v >= upper && s >= 30) x1(2, v) -= 0.03;
        }
        // Now and then a call starts with the upper sheet below the lower one and ends where it
        // would have (inside its cached boxes): its shape at the end is unchanged, at the start it is
        // not (and it crosses).
        if (s % 7 == 4 && s < 30)
            for (Eigen::Index v = upper; v < x0.cols(); ++v) x0(2, v) -= 0.4;
        const std::vector<Crossing> want = judged_substep(finder, x0, x1, m, s);
        if (testing::Test::HasFailure()) return;
        total += want.size();
        x0 = x1;
    }
    std::printf("crossings %zu; still apart %llu, by shape %llu; rebuilds %llu\n", total,
                static_cast<unsigned long long>(finder.stats().still_apart),
                static_cast<unsigned long long>(finder.stats().still_apart_shape),
                static_cast<unsigned long long>(finder.stats().rebuilds));
    EXPECT_GT(total, 20u);                              // the sheets do cross
    EXPECT_GT(finder.stats().still_apart_shape, 300u);  // and shapes decide many pairs
}

TEST(CrossingFinder, BadInputIsRejectedLikeFindCrossings)
{
    Positions x0 = Positions::Zero(3, 3), x1 = Positions::Zero(3, 4);
    const std::vector<Triangle> F{{0, 1, 2}};
    CrossingFinder finder;
    std::vector<Crossing> out;
    EXPECT_THROW(finder.find(x0, x1, F, out), InputError);
    x1 = x0;
    x1(1, 2) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(finder.find(x0, x1, F, out), InputError);
    const std::vector<Triangle> past{{0, 1, 3}};
    EXPECT_THROW(finder.find(x0, x0, past, out), InputError);
}

}  // namespace
}  // namespace fixdec::oracle
