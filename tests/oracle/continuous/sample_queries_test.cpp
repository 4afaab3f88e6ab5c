// The Sample-Queries reader, and the exact continuous checks against every Sample-Queries file
// (EXTERNAL ground truth: the gt column of the upstream benchmark).
#include "oracle/continuous/sample_queries.hpp"

#include "core/types.hpp"
#include "support/data_dir.hpp"
#include "support/sample_query_files.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fixdec::oracle {
namespace {

namespace fs = std::filesystem;

using test::sample_query_files;

// Expects the InputError message of parse_sample_queries to start with "name:LINE:COL:".
void expect_error_at(const std::string& text, const std::string& where)
{
    try {
        parse_sample_queries(text, "q.csv");
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("q.csv:" + where + ":", 0), 0u) << e.what();
    }
}

std::string rows(int n, const std::string& row = "1,2,-3,4,5,1,0")
{
    std::string s;
    for (int k = 0; k < n; ++k) s += row + "\n";
    return s;
}

TEST(SampleQueries, ParsesRationalsAndGroupsRowsByEight)
{
    std::string text = "1,2,-3,4,5,1,1\r\n" + rows(7, "0,1,0,7,0,3,1");
    text += "123456789012345678901234567890,81129638414606681695789005144064,+2,-4,0,9,0\n" + rows(7, "0,1,0,1,0,1,0");
    const auto q = parse_sample_queries(text, "q.csv");
    ASSERT_EQ(q.size(), 2u);
    EXPECT_TRUE(q[0].expected);
    EXPECT_FALSE(q[1].expected);
    EXPECT_EQ(q[0].line, 1u);
    EXPECT_EQ(q[1].line, 9u);
    EXPECT_EQ(q[0].points[0][0], Rational(1, 2));
    EXPECT_EQ(q[0].points[0][1], Rational(-3, 4));
    EXPECT_EQ(q[0].points[0][2], Rational(5));
    Rational big(mpz_class("123456789012345678901234567890"), mpz_class("81129638414606681695789005144064"));
    big.canonicalize();
    EXPECT_EQ(q[1].points[0][0], big);
    EXPECT_EQ(q[1].points[0][1], Rational(-1, 2));
}

TEST(SampleQueries, MalformedRowsReportFileLineColumn)
{
    expect_error_at(rows(3) + "1,2,3,4,5,6\n" + rows(4), "4:12");      // 6 columns
    expect_error_at(rows(3) + "1,2,3,4,5,6,0,0\n" + rows(4), "4:15");  // 8 columns
    expect_error_at(rows(1) + "1,2,3,0,5,6,0\n" + rows(6), "2:7");     // zero denominator
    expect_error_at(rows(1) + "1,2,3.5,1,5,6,0\n" + rows(6), "2:5");   // not an integer
    expect_error_at(rows(1) + "1,2,,1,5,6,0\n" + rows(6), "2:5");      // empty field
    expect_error_at(rows(1) + "1,2,3,1,5,6,2\n" + rows(6), "2:13");    // gt not 0/1
    expect_error_at(rows(1) + "1,2,3,1,5,6,1\n" + rows(6), "2:13");    // gt differs in a query
    expect_error_at(rows(12), "12:1");                                 // 12 rows
    expect_error_at(rows(2) + "\n" + rows(5), "3:1");                  // empty row
    expect_error_at("", "1:1");                                        // no rows
    EXPECT_THROW(read_sample_queries(test::source_dir() / "no-such-file.csv"), InputError);
}

// The engine's check sees the nearest doubles of a file's rationals; mpq_get_d alone truncates.
TEST(SampleQueries, NearestDoubleRoundsToNearestTiesToEven)
{
    // C++ literals and correctly rounded divisions are nearest doubles.
    EXPECT_EQ(nearest_double(Rational(1, 10)), 0.1);  // truncation would give the double below
    EXPECT_EQ(nearest_double(Rational(9, 10)), 0.9);
    EXPECT_EQ(nearest_double(Rational(-9, 10)), -0.9);
    EXPECT_EQ(nearest_double(Rational(1, 3)), 1.0 / 3.0);
    EXPECT_EQ(nearest_double(Rational(-2, 3)), -2.0 / 3.0);
    EXPECT_EQ(nearest_double(Rational(7, 4)), 1.75);  // exact
    const auto pow2 = [](int e) {
        mpz_class z = 1;
        mpq_class q;
        if (e >= 0) {
            mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<unsigned long>(e));
            q = Rational(z);
        } else {
            mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<unsigned long>(-e));
            q = Rational(mpz_class(1), z);
        }
        return q;
    };
    // Halfway cases go to the even neighbour.
    EXPECT_EQ(nearest_double(1 + pow2(-53)), 1.0);
    EXPECT_EQ(nearest_double(1 + 3 * pow2(-53)), 1.0 + 0x1p-51);
    EXPECT_EQ(nearest_double(1 + pow2(-53) + pow2(-100)), 1.0 + 0x1p-52);  // just above half: up
    EXPECT_EQ(nearest_double(-(1 + pow2(-53) + pow2(-100))), -(1.0 + 0x1p-52));
    // The ends of the range: below half the least subnormal goes to 0, past DBL_MAX + half an ulp
    // to infinity (DBL_MAX is odd, so the tie goes up).
    EXPECT_EQ(nearest_double(pow2(-1080)), 0.0);
    EXPECT_EQ(nearest_double(3 * pow2(-1076)), 0x1p-1074);
    EXPECT_EQ(nearest_double(Rational(DBL_MAX) + pow2(969)), DBL_MAX);
    EXPECT_EQ(nearest_double(Rational(DBL_MAX) + pow2(970)), HUGE_VAL);
    EXPECT_EQ(nearest_double(-pow2(1100)), -HUGE_VAL);
}

// Every Sample-Queries file: zero false negatives (the requirement). The checks are exact (the
// certified filter answers only what it proves, the exact rational check the rest; see
// certified_filter.hpp and vertex_face_ccd.hpp), so the justified bound on false positives is
// also 0: a measured FP would be a bug here or a wrong gt label. Times are printed per file.
TEST(SampleQueries, ExactChecksAgreeWithEveryGroundTruthLabel)
{
    FIXDEC_REQUIRE_DATA();
    const auto files = sample_query_files();
    ASSERT_FALSE(files.empty());
    std::size_t total = 0, positives = 0, expected_positives = 0, fp = 0, fn = 0;
    double seconds = 0.0;
    for (const auto& file : files) {
        const auto queries = read_sample_queries(file.path);
        std::size_t file_fp = 0, file_fn = 0;
        const auto start = std::chrono::steady_clock::now();
        for (const auto& q : queries) {
            const bool hit = collides(file.kind, q);
            positives += hit;
            expected_positives += q.expected;
            if (hit && !q.expected) {
                ++file_fp;
                ADD_FAILURE() << "false positive: " << file.path.string() << ":" << q.line;
            }
            if (!hit && q.expected) {
                ++file_fn;
                ADD_FAILURE() << "false negative: " << file.path.string() << ":" << q.line;
            }
        }
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        seconds += s;
        total += queries.size();
        fp += file_fp;
        fn += file_fn;
        std::printf("  %-60s %4zu queries  FP %zu  FN %zu  %8.1f us/query\n",
                    fs::relative(file.path, test::data_dir()).string().c_str(), queries.size(), file_fp, file_fn,
                    1e6 * s / double(queries.size()));
    }
    std::printf("  total %zu queries, %zu positives (gt %zu), FP %zu, FN %zu, %.1f us/query\n", total, positives,
                expected_positives, fp, fn, 1e6 * seconds / double(total));
    // The upstream README's totals (EXTERNAL, quoted in shared/data/README.txt).
    EXPECT_EQ(total, 3324u);
    EXPECT_EQ(expected_positives, 355u);
    EXPECT_EQ(fn, 0u);
    EXPECT_EQ(fp, 0u);
}

}  // namespace
}  // namespace fixdec::oracle
