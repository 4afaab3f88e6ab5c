// Tables I and II keep the seed's rows and put the measured values beside them.
#include "app/report/seed_tables.hpp"

#include "app/report/synthetic_measurements.hpp"

#include <gtest/gtest.h>

namespace fixdec::app::report {
namespace {

TEST(SeedTables, TableOneHasTheSeedsSixRowsWithOurTimes)
{
    const auto t = seed_table_1_reproduced(test::seed_group(10.0, 1.0, 1.5, 0));
    ASSERT_EQ(t.rows.size(), 6u);
    EXPECT_EQ(t.rows[0][0], "PCM (one hanging cloth)");
    EXPECT_EQ(t.rows[0][2], "6");
    EXPECT_EQ(t.rows[0][3], "9.90 / 10.00 / 10.10");   // brute, PCM
    EXPECT_EQ(t.rows[1][3], "14.85 / 15.00 / 15.15");  // brute, IM = 1.5 x
    EXPECT_EQ(t.rows[5][2], "18");
}

TEST(SeedTables, TableTwoRatiosAgainstBruteForce)
{
    const auto t = seed_table_2_reproduced(test::seed_group(10.0, 2.0, 1.0, 0));
    ASSERT_EQ(t.rows.size(), 9u);
    const auto col = [&](const std::string& h) {
        for (std::size_t c = 0; c < t.headers.size(); ++c)
            if (t.headers[c] == h) return c;
        throw std::runtime_error("no column " + h);
    };
    EXPECT_EQ(t.rows[0][col("seed (ms)")], "160");
    EXPECT_EQ(t.rows[0][col("ours: fixdec (min / median / max)")], "2.00");
    EXPECT_EQ(t.rows[0][col("ours: brute force (median)")], "10.00");
    EXPECT_EQ(t.rows[0][col("brute / fixdec")], "5.00x");
    EXPECT_EQ(t.rows[1][col("seed (ms)")], "245");
    EXPECT_EQ(t.rows[2][col("seed (ms)")], "260");
    EXPECT_EQ(t.rows[3][0], "FixDeC with PCM (one hanging cloth)");
    EXPECT_EQ(t.rows[3][col("brute / fixdec")], "5.00x");
}

TEST(SeedTables, MissingRunsSayNotMeasured)
{
    const auto t1 = seed_table_1_reproduced({});
    ASSERT_EQ(t1.rows.size(), 6u);
    EXPECT_EQ(t1.rows[0][3], "not measured");
    const auto t2 = seed_table_2_reproduced({});
    ASSERT_EQ(t2.rows.size(), 9u);
    EXPECT_EQ(t2.rows[0][3], "not measured");
}

}  // namespace
}  // namespace fixdec::app::report
