// FixDeC's near list alone (core/broadphase/details/fixdec_near_list.hpp): the back-off rule on
// scripted call sequences, and the list's hold test, validation and filter on real positions.
#include "broadphase_test_support.hpp"

#include "core/broadphase/details/fixdec_near_list.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

namespace fixdec {
namespace {

using namespace broadphase_backends::fixdec_details;
using Action = NearListAction;

constexpr Action R = Action::reuse, P = Action::plain_pass, B = Action::build;

// A call: whether a list was valid, whether it holds, and the step as a fraction of r skin.
struct Call {
    bool valid, holds;
    double step;
};

std::vector<Action> run_rule(const std::vector<Call>& calls)
{
    NearListRule rule;
    std::vector<Action> actions;
    const double skin_r = 1.0;
    for (const Call& c : calls) actions.push_back(rule.next(c.valid, c.holds, c.step * skin_r, skin_r));
    return actions;
}

std::string show(const std::vector<Action>& a)
{
    std::string s;
    for (Action x : a) s += x == R ? 'R' : x == P ? 'P' : 'B';
    return s;
}

// The script drives the rule the way find_contacts does: after a build the list is valid; it
// holds for a few calls, then breaks (valid, not holding); plain passes leave no list.
TEST(FixdecNearList, BackoffDoublesUpToSixteenPlainPassesAndResetsOnceAListPays)
{
    const Call none{false, false, 0.0}, hold{true, true, 0.1}, broke{true, false, 0.1};
    std::vector<Call> calls = {none, hold, hold, hold, broke};  // B R R R: paid, so B at once
    std::string want = "BRRRB";
    // A list that serves one call: 1 plain pass, then a build; serving none: 2, 4, 8, 16, 16.
    calls.insert(calls.end(), {hold, broke, none});
    want += "RPB";
    for (int backoff : {2, 4, 8, 16, 16}) {
        calls.push_back(broke);
        want += 'P';
        for (int k = 1; k < backoff; ++k) calls.push_back(none), want += 'P';
        calls.push_back(none);
        want += 'B';
    }
    // Two reuses pay again: no plain pass after the break.
    calls.insert(calls.end(), {hold, hold, broke});
    want += "RRB";
    EXPECT_EQ(show(run_rule(calls)), want);
}

TEST(FixdecNearList, NoListIsBuiltWhileParticlesWouldOutrunItWithinTwoCalls)
{
    // The first call knows no motion (step 0) and builds; later steps above half the skin make
    // plain passes, however long, until the motion slows down.
    const std::vector<Call> calls = {{false, false, 0.0},  {true, false, 3.0},  {false, false, 0.51},
                                     {false, false, 0.51}, {false, false, 0.5}, {true, true, 0.1},
                                     {true, true, 0.1}};
    // The list broken at call 1 served no call: one plain pass of back-off, then the fast calls.
    EXPECT_EQ(show(run_rule(calls)), "BPPPBRR");
}

BroadphaseInput input_at(const SyntheticConfiguration& c, const Positions& x)
{
    BroadphaseInput in = test::input_of(c);
    in.x = &x;
    return in;
}

TEST(FixdecNearList, HoldsWhileEveryParticleStaysWithinTheSkinOfItsPass)
{
    const SyntheticConfiguration c = crumpled_ball(24, 3);
    const double skin = 0.25, r = c.thickness;
    NearList list(skin);
    const BroadphaseInput first = input_at(c, c.x);
    ASSERT_EQ(list.decide(first, "fixdec"), B);
    // The pairs of the build pass: the brute-force contacts at r (1 + 2 skin).
    const double r_near = list.build_distance(r);
    EXPECT_DOUBLE_EQ(r_near, r * 1.5);
    BroadphaseInput wide = first;
    wide.thickness = r_near;
    list.pairs() = test::run_backend(BroadphaseBackend::brute, wide).contacts;
    BroadphaseStats pass{};
    pass.clusters = 11;
    pass.border_clusters = 7;
    pass.noise_points = 5;
    list.keep(first, r_near, pass);
    ASSERT_TRUE(list.valid());

    // One particle moved by just under r skin (the allowance): the list holds and gives brute
    // force's contacts; then by just over: it breaks.
    Positions x = c.x;
    x.col(100).x() += 0.999 * skin * r;
    const BroadphaseInput moved = input_at(c, x);
    ASSERT_EQ(list.decide(moved, "fixdec"), R);
    std::vector<ParticlePair> contacts;
    BroadphaseStats stats{};
    list.restore_stats(stats);
    EXPECT_EQ(stats.clusters, 11u);
    EXPECT_EQ(stats.border_clusters, 7u);
    EXPECT_EQ(stats.noise_points, 5u);
    list.filter(moved, contacts, stats);
    EXPECT_EQ(contacts, test::run_backend(BroadphaseBackend::brute, moved).contacts);
    EXPECT_EQ(stats.candidates, list.pairs().size());
    ASSERT_EQ(list.decide(moved, "fixdec"), R);  // second reuse: the list paid

    Positions y = c.x;
    y.col(100).x() += 1.001 * skin * r;
    // Broken after paying: a new list at once (the step since the last call, 0.002 r skin, is slow).
    EXPECT_EQ(list.decide(input_at(c, y), "fixdec"), B);
    EXPECT_FALSE(list.valid());
}

TEST(FixdecNearList, AnyChangeOfGridThicknessRingsOrBoundBreaksTheList)
{
    const SyntheticConfiguration c = flat_sheet(12);
    for (int change = 0; change < 4; ++change) {
        NearList list(0.25);
        BroadphaseInput in = test::input_of(c);
        ASSERT_EQ(list.decide(in, "fixdec"), B);
        list.keep(in, list.build_distance(in.thickness), BroadphaseStats{});
        ASSERT_EQ(list.decide(in, "fixdec"), R) << change;
        if (change == 0) in.thickness *= 0.5;
        if (change == 1) in.neighbour_rings = 3;
        if (change == 2) in.max_spring_length *= 1.01;
        if (change == 3) in.grid = GridTopology{c.grid.ny * 2, c.grid.nx / 2};
        EXPECT_NE(list.decide(in, "fixdec"), R) << change;
    }
}

TEST(FixdecNearList, AnInvalidPositionIsRejectedWhileAListIsKept)
{
    const SyntheticConfiguration c = flat_sheet(12);
    NearList list(0.25);
    const BroadphaseInput in = test::input_of(c);
    ASSERT_EQ(list.decide(in, "fixdec"), B);
    list.keep(in, list.build_distance(in.thickness), BroadphaseStats{});
    Positions x = c.x;
    x.col(30).z() = std::numeric_limits<double>::quiet_NaN();
    try {
        list.decide(input_at(c, x), "fixdec");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("30"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace fixdec
