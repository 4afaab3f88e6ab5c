// The engine's continuous check (core/collision/swept_ccd.hpp, swept_check) on every
// Sample-Queries query (EXTERNAL ground truth: the gt column of the upstream benchmark): no false
// negative at separation 0 and at positive separations (a pair that touches comes within any
// separation). And classify_min_distance, which splits the engine's false positives in
// `fixdec queries --check engine`, on pairs whose minimum distance is known in closed form.
#include "app/query_checks.hpp"
#include "core/collision/swept_ccd.hpp"
#include "oracle/continuous/sample_queries.hpp"
#include "support/data_dir.hpp"
#include "support/sample_query_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fixdec::app {
namespace {

namespace fs = std::filesystem;
using oracle::QueryKind;

using test::sample_query_files;

TEST(EngineCcdQueries, NoFalseNegativeOnAnySampleQuery)
{
    FIXDEC_REQUIRE_DATA();
    const auto files = sample_query_files();
    ASSERT_FALSE(files.empty());
    // 0: the files' question (contact); the others: a separation only adds "close" answers, so a
    // contact must be caught at every separation.
    for (const double sep : {0.0, 1e-9, 1e-3}) {
        std::size_t total = 0, gt_positives = 0, fn = 0, close = 0;
        for (const auto& f : files) {
            for (const auto& q : oracle::read_sample_queries(f.path)) {
                // Every upstream coordinate is a double (the files were written from doubles), so
                // the engine sees the query exactly and the file's gt judges it.
                ASSERT_TRUE(q.exact_doubles) << f.path.string() << ":" << q.line;
                const EngineInput in = engine_input(f.kind, q);
                const SweptCheck r = swept_check(in.kind, in.x0, in.x1, sep);
                ++total;
                gt_positives += q.expected;
                close += r.close;
                if (q.expected && !r.close) {
                    ++fn;
                    ADD_FAILURE() << "false negative at separation " << sep << ": " << f.path.string() << ":" << q.line;
                }
            }
        }
        // The upstream README's totals (EXTERNAL, quoted in tests/data/README.txt).
        EXPECT_EQ(total, 3324u);
        EXPECT_EQ(gt_positives, 355u);
        EXPECT_EQ(fn, 0u) << "separation " << sep;
        EXPECT_GE(close, gt_positives);
    }
}

// Static triangle (0,0,0), (1,0,0), (0,1,0); the vertex moves from p0 to p1.
EngineInput vertex_over_triangle(const Vec3& p0, const Vec3& p1)
{
    EngineInput in;
    in.kind = PrimitivePair::vertex_face;
    in.x0 = {p0, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    in.x1 = {p1, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    return in;
}

TEST(EngineCcdQueries, MinDistanceClassifiesKnownMinima)
{
    // Sliding parallel to the face at height 0.01: the minimum distance is 0.01 throughout.
    const EngineInput slide = vertex_over_triangle(Vec3(0.2, 0.2, 0.01), Vec3(0.3, 0.2, 0.01));
    EXPECT_EQ(classify_min_distance(slide, 0.02), MinDistance::within);
    EXPECT_EQ(classify_min_distance(slide, 0.005), MinDistance::farther);
    // Exactly at the minimum: inside the rounding margin, neither can be shown.
    EXPECT_EQ(classify_min_distance(slide, 0.01), MinDistance::undetermined);

    // Through the face's plane beside it: closest at t = 1/2, to the hypotenuse's midpoint
    // (0.5, 0.5, 0) from (2, 2, 0): 1.5 sqrt(2) = 2.1213.
    const EngineInput beside = vertex_over_triangle(Vec3(2, 2, 1), Vec3(2, 2, -1));
    EXPECT_EQ(classify_min_distance(beside, 2.2), MinDistance::within);
    EXPECT_EQ(classify_min_distance(beside, 2.1), MinDistance::farther);

    // Edge b (along y at height z) comes down from z = 1 to z = 0.5 over edge a (along x): the
    // minimum 0.5 is reached only at t = 1, so a bound must reach the end of the step.
    EngineInput ee;
    ee.kind = PrimitivePair::edge_edge;
    ee.x0 = {Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 1), Vec3(0, 1, 1)};
    ee.x1 = {Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0.5), Vec3(0, 1, 0.5)};
    EXPECT_EQ(classify_min_distance(ee, 0.51), MinDistance::within);
    EXPECT_EQ(classify_min_distance(ee, 0.49), MinDistance::farther);

    // Non-finite input cannot be judged.
    EngineInput bad = slide;
    bad.x1[0].x() = std::nan("");
    EXPECT_EQ(classify_min_distance(bad, 0.02), MinDistance::undetermined);
}

}  // namespace
}  // namespace fixdec::app
