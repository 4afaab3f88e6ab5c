#include "oracle/contact_ground_truth.hpp"

#include "core/cloth/synthetic_configurations.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <cmath>

namespace fixdec::oracle {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

// Independent reference: all pairs, exact squared distance with Epeck.
std::vector<ParticlePair> brute_force(const Positions& x, const GridTopology& grid, int rings, double r)
{
    std::vector<ParticlePair> out;
    const EK::FT r2 = EK::FT(r) * EK::FT(r);
    for (std::uint32_t i = 0; i < x.cols(); ++i)
        for (std::uint32_t j = i + 1; j < x.cols(); ++j) {
            if (grid.are_neighbours(i, j, rings)) continue;
            const EK::Point_3 p(x(0, i), x(1, i), x(2, i)), q(x(0, j), x(1, j), x(2, j));
            if (CGAL::squared_distance(p, q) < r2) out.push_back({i, j});
        }
    return out;
}

TEST(ContactGroundTruth, MatchesBruteForceOnACrumpledSheet)
{
    const SyntheticConfiguration c = crumpled_ball(24, 3);
    FrameInput in;
    in.x = &c.x;
    in.grid = c.grid;
    in.neighbour_rings = c.neighbour_rings;
    in.thickness = c.thickness;
    const auto truth = ground_truth_contacts(in);
    EXPECT_EQ(truth, brute_force(c.x, c.grid, c.neighbour_rings, c.thickness));
    EXPECT_GT(truth.size(), 100u);
}

// Two particles of a 1 x 8 strip, far apart on the grid, placed a given distance apart.
struct Strip {
    Positions x;
    GridTopology grid{8, 1};
    explicit Strip(double d)
    {
        x.resize(3, 8);
        for (int i = 0; i < 8; ++i) x.col(i) = Vec3(0.1 * i, 0, 0);
        // Fold the strip: particle 7 comes back to lie d above particle 0.
        x.col(7) = Vec3(0, 0, d);
        x.col(6) = Vec3(0.1, 0, 0.5);
    }
};

TEST(ContactGroundTruth, ThresholdOnePartIn2To40EitherSide)
{
    const double r = 0.01;
    for (const auto& [d, expected] : {std::pair{r * (1 - std::ldexp(1.0, -40)), true},
                                      std::pair{r * (1 + std::ldexp(1.0, -40)), false}, std::pair{r, false}}) {
        Strip s(d);
        FrameInput in;
        in.x = &s.x;
        in.grid = s.grid;
        in.thickness = r;
        const auto truth = ground_truth_contacts(in);
        const bool found = std::find(truth.begin(), truth.end(), ParticlePair{0, 7}) != truth.end();
        EXPECT_EQ(found, expected) << d;
    }
}

TEST(ContactGroundTruth, NeighboursAreNeverContacts)
{
    // All particles of a 4 x 4 grid at one point: only pairs more than 2 rings apart count.
    Positions x = Positions::Zero(3, 16);
    FrameInput in;
    in.x = &x;
    in.grid = GridTopology{4, 4};
    in.thickness = 0.1;
    const auto truth = ground_truth_contacts(in);
    for (const ParticlePair& p : truth) EXPECT_GT(in.grid.chebyshev(p.i, p.j), 2);
    // Pairs at Chebyshev distance 3: rows/columns 0 and 3.
    std::size_t expected = 0;
    for (std::uint32_t i = 0; i < 16; ++i)
        for (std::uint32_t j = i + 1; j < 16; ++j) expected += in.grid.chebyshev(i, j) > 2;
    EXPECT_EQ(truth.size(), expected);
}

TEST(ContactGroundTruth, MeshNeighboursShareATriangle)
{
    // Two triangles sharing an edge, all at one point, plus a lone-triangle vertex far off.
    Positions x = Positions::Zero(3, 7);
    x.col(6) = Vec3(5, 5, 5);
    const std::vector<Triangle> F{{0, 1, 2}, {1, 2, 3}, {4, 5, 6}};
    FrameInput in;
    in.x = &x;
    in.triangles = &F;
    in.thickness = 0.1;
    const auto truth = ground_truth_contacts(in);
    // 0-3 share no triangle; 4, 5 are with no one of 0..3; 4-5 share a triangle.
    const std::vector<ParticlePair> expected{{0, 3}, {0, 4}, {0, 5}, {1, 4}, {1, 5}, {2, 4}, {2, 5}, {3, 4}, {3, 5}};
    EXPECT_EQ(truth, expected);
}

TEST(ContactGroundTruth, OracleReportsMissedAndExtraContacts)
{
    const SyntheticConfiguration c = crumpled_ball(16, 5);
    FrameInput in;
    in.frame = 2;
    in.x = &c.x;
    in.grid = c.grid;
    in.neighbour_rings = c.neighbour_rings;
    in.thickness = c.thickness;
    const auto truth = ground_truth_contacts(in);
    ASSERT_GT(truth.size(), 3u);

    // The engine lost two contacts, reported one neighbour pair, one far pair and one invalid one.
    std::vector<ParticlePair> engine(truth.begin() + 2, truth.end());
    engine.push_back({0, 1});
    std::uint32_t far = 0;
    for (std::uint32_t j = 1; j < c.x.cols(); ++j)
        if (!c.grid.are_neighbours(0, j, 2) && (c.x.col(0) - c.x.col(j)).norm() > 2 * c.thickness) far = j;
    ASSERT_GT(far, 0u);
    engine.push_back({0, far});
    engine.push_back({3, 1000000});
    std::sort(engine.begin(), engine.end());
    in.engine_contacts = &engine;

    FrameVerdict v;
    auto oracle = make_oracle("contacts");
    oracle->check(in, v);
    EXPECT_EQ(v.contacts, truth.size());
    EXPECT_EQ(v.missed_contacts, 2u);
    int missed = 0, neighbour = 0, not_close = 0, invalid = 0;
    for (const Discrepancy& d : v.discrepancies) {
        EXPECT_EQ(d.frame, 2);
        if (d.kind == DiscrepancyKind::missed_contact) {
            ++missed;
            EXPECT_TRUE(
                (ParticlePair{static_cast<std::uint32_t>(d.ids[0]), static_cast<std::uint32_t>(d.ids[1])} == truth[0] ||
                 ParticlePair{static_cast<std::uint32_t>(d.ids[0]), static_cast<std::uint32_t>(d.ids[1])} == truth[1]));
            EXPECT_LT(d.distance, c.thickness);
            EXPECT_EQ(d.coordinates.size(), 2u);
        } else if (d.kind == DiscrepancyKind::extra_contact) {
            neighbour += d.detail.find("neighbour") != std::string::npos;
            not_close += d.detail.find("not closer") != std::string::npos;
            invalid += d.detail.find("invalid") != std::string::npos;
        }
    }
    EXPECT_EQ(missed, 2);
    EXPECT_EQ(neighbour, 1);
    EXPECT_EQ(not_close, 1);
    EXPECT_EQ(invalid, 1);
    EXPECT_EQ(v.oracle_disagreements, 0u);
}

// A 8 x 1 strip folded twice by hand: particle 7 lies 0.01 above particle 0 and particle 6 0.02
// above particle 1; every other non-neighbour pair is at least 0.1 apart. With r = 0.05 the
// ground truth is exactly {0, 7} and {1, 6}.
struct FoldedStrip {
    Positions x{3, 8};
    FrameInput in;
    FoldedStrip()
    {
        for (int i = 0; i < 6; ++i) x.col(i) = Vec3(0.1 * i, 0, 0);
        x.col(7) = Vec3(0, 0, 0.01);
        x.col(6) = Vec3(0.1, 0, 0.02);
        in.frame = 3;
        in.substep = 2;
        in.x = &x;
        in.grid = GridTopology{8, 1};
        in.neighbour_rings = 2;
        in.thickness = 0.05;
    }
};

struct DetectionCounts {
    int missed = 0, extra = 0, duplicate = 0, neighbour = 0, not_close = 0, invalid = 0;
};

DetectionCounts records(const FrameVerdict& v, int substep)
{
    DetectionCounts c;
    for (const Discrepancy& d : v.discrepancies) {
        EXPECT_EQ(d.frame, 3);
        EXPECT_EQ(d.substep, substep);
        EXPECT_EQ(d.oracle, "contacts");
        EXPECT_EQ(d.ids.size(), 2u);
        if (d.kind == DiscrepancyKind::missed_contact) ++c.missed;
        if (d.kind == DiscrepancyKind::duplicate_contact) ++c.duplicate;
        if (d.kind == DiscrepancyKind::extra_contact) {
            ++c.extra;
            c.neighbour += d.detail.find("neighbour") != std::string::npos;
            c.not_close += d.detail.find("not closer") != std::string::npos;
            c.invalid += d.detail.find("invalid") != std::string::npos;
        }
    }
    return c;
}

TEST(ContactDetection, FoldedStripGroundTruthIsTheTwoFolds)
{
    FoldedStrip s;
    EXPECT_EQ(ground_truth_contacts(s.in), (std::vector<ParticlePair>{{0, 7}, {1, 6}}));
}

TEST(ContactDetection, MissedPairAndReversedPair)
{
    FoldedStrip s;
    const std::vector<ParticlePair> engine{{7, 0}};  // reversed, and {1, 6} missing
    s.in.engine_contacts = &engine;
    auto oracle = make_oracle("contacts");
    ASSERT_TRUE(oracle->judges_detections());
    FrameVerdict v;
    oracle->check_detection(s.in, v);
    EXPECT_EQ(v.detections_judged, 1u);
    EXPECT_EQ(v.contacts, 0u);  // the end-of-frame ground truth only
    EXPECT_EQ(v.missed_contacts, 1u);
    EXPECT_EQ(v.extra_contacts, 0u);
    EXPECT_EQ(v.duplicate_contacts, 0u);
    ASSERT_EQ(v.discrepancies.size(), 1u);
    const Discrepancy& d = v.discrepancies[0];
    EXPECT_EQ(d.kind, DiscrepancyKind::missed_contact);
    EXPECT_EQ(d.ids, (std::vector<std::int64_t>{1, 6}));
    EXPECT_NEAR(d.distance, 0.02, 1e-15);
    EXPECT_EQ(records(v, 2).missed, 1);
}

TEST(ContactDetection, DuplicatesCountEveryCopyBeyondTheFirstInEitherOrder)
{
    FoldedStrip s;
    const std::vector<ParticlePair> engine{{1, 6}, {7, 0}, {0, 7}, {6, 1}, {0, 7}};
    s.in.engine_contacts = &engine;
    FrameVerdict v;
    make_oracle("contacts")->check_detection(s.in, v);
    EXPECT_EQ(v.missed_contacts, 0u);
    EXPECT_EQ(v.extra_contacts, 0u);
    EXPECT_EQ(v.duplicate_contacts, 3u);  // {0, 7} twice more, {1, 6} once more
    const DetectionCounts c = records(v, 2);
    EXPECT_EQ(c.duplicate, 3);
    EXPECT_EQ(c.missed + c.extra, 0);
}

TEST(ContactDetection, ExtraPairsSayWhy)
{
    FoldedStrip s;
    // A neighbour pair, a far pair (0.3 apart), a particle with itself and an index past the end.
    const std::vector<ParticlePair> engine{{0, 7}, {2, 0}, {1, 6}, {0, 3}, {4, 4}, {100, 2}};
    s.in.engine_contacts = &engine;
    FrameVerdict v;
    make_oracle("contacts")->check_detection(s.in, v);
    EXPECT_EQ(v.missed_contacts, 0u);
    EXPECT_EQ(v.extra_contacts, 4u);
    EXPECT_EQ(v.duplicate_contacts, 0u);
    const DetectionCounts c = records(v, 2);
    EXPECT_EQ(c.extra, 4);
    EXPECT_EQ(c.neighbour, 1);
    EXPECT_EQ(c.not_close, 1);
    EXPECT_EQ(c.invalid, 2);
    // Each pair with its own reason.
    for (const Discrepancy& d : v.discrepancies) {
        if (d.ids == std::vector<std::int64_t>{0, 2}) {
            EXPECT_NE(d.detail.find("neighbour"), std::string::npos);
        }
        if (d.ids == std::vector<std::int64_t>{0, 3}) {
            EXPECT_NE(d.detail.find("not closer"), std::string::npos);
            EXPECT_NEAR(d.distance, 0.3, 1e-15);
        }
    }
}

TEST(ContactDetection, EndOfFrameCheckCountsExtraAndDuplicates)
{
    FoldedStrip s;
    s.in.substep = -1;
    const std::vector<ParticlePair> engine{{6, 1}, {0, 7}, {1, 6}, {0, 2}};
    s.in.engine_contacts = &engine;
    FrameVerdict v;
    make_oracle("contacts")->check(s.in, v);
    EXPECT_EQ(v.contacts, 2u);
    EXPECT_EQ(v.detections_judged, 1u);  // the end-of-frame detection was compared
    FrameVerdict alone;
    s.in.engine_contacts = nullptr;
    make_oracle("contacts")->check(s.in, alone);
    EXPECT_EQ(alone.detections_judged, 0u);  // nothing to compare
    s.in.engine_contacts = &engine;
    EXPECT_EQ(v.missed_contacts, 0u);
    EXPECT_EQ(v.extra_contacts, 1u);
    EXPECT_EQ(v.duplicate_contacts, 1u);
    const DetectionCounts c = records(v, -1);
    EXPECT_EQ(c.extra, 1);
    EXPECT_EQ(c.neighbour, 1);
    EXPECT_EQ(c.duplicate, 1);
}

TEST(ContactDetection, ReusedBuffersDoNotLeakBetweenCalls)
{
    // One oracle judges detection after detection: each verdict depends on its own input only.
    FoldedStrip s;
    auto oracle = make_oracle("contacts");
    const std::vector<ParticlePair> bad{{0, 1}, {0, 7}, {0, 7}};
    const std::vector<ParticlePair> good{{6, 1}, {0, 7}};
    s.in.engine_contacts = &bad;
    FrameVerdict first;
    oracle->check_detection(s.in, first);
    EXPECT_EQ(first.missed_contacts + first.extra_contacts + first.duplicate_contacts, 3u);
    s.in.engine_contacts = &good;
    FrameVerdict second;
    oracle->check_detection(s.in, second);
    EXPECT_EQ(second.detections_judged, 1u);
    EXPECT_TRUE(second.discrepancies.empty());
    EXPECT_EQ(second.missed_contacts + second.extra_contacts + second.duplicate_contacts, 0u);
}

TEST(ContactDetection, MeshNeighbourPairIsExtra)
{
    // On a mesh frame (grid.nx == 0) vertices sharing a triangle are neighbours; the adjacency
    // built for the first detection serves the next.
    Positions x(3, 4);
    x << 0, 1, 0, 0.001, 0, 0, 1, 0.001, 0, 0, 0, 0.001;
    const std::vector<Triangle> F{{0, 1, 2}};
    FrameInput in;
    in.x = &x;
    in.triangles = &F;
    in.thickness = 0.01;
    in.substep = 0;
    const std::vector<ParticlePair> engine{{0, 3}, {0, 1}};
    in.engine_contacts = &engine;
    auto oracle = make_oracle("contacts");
    for (int call = 0; call < 2; ++call) {
        FrameVerdict v;
        oracle->check_detection(in, v);
        EXPECT_EQ(v.missed_contacts, 0u);
        EXPECT_EQ(v.extra_contacts, 1u);
        ASSERT_EQ(v.discrepancies.size(), 1u);
        EXPECT_NE(v.discrepancies[0].detail.find("neighbour"), std::string::npos);
    }
}

TEST(ContactGroundTruth, BadInput)
{
    Positions x = Positions::Zero(3, 4);
    FrameInput in;
    in.x = &x;
    in.grid = GridTopology{3, 3};  // 9 != 4
    in.thickness = 0.1;
    EXPECT_THROW(ground_truth_contacts(in), InputError);
    in.grid = GridTopology{2, 2};
    in.thickness = -1;
    EXPECT_THROW(ground_truth_contacts(in), InputError);
    in.thickness = std::nan("");
    EXPECT_THROW(ground_truth_contacts(in), InputError);
    in.thickness = 0.0;
    EXPECT_TRUE(ground_truth_contacts(in).empty());
    in.grid = GridTopology{};  // a mesh frame needs triangles
    in.thickness = 0.1;
    EXPECT_THROW(ground_truth_contacts(in), InputError);
}

}  // namespace
}  // namespace fixdec::oracle
