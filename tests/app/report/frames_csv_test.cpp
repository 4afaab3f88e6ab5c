// frames.csv column means, and loud failures on malformed rows.
#include "app/report/frames_csv.hpp"

#include <gtest/gtest.h>

namespace fixdec::app::report {
namespace {

TEST(FramesCsv, ColumnMeans)
{
    const auto t = parse_frames_csv("frame,step_ms,x\n1,2.0,0\n2,4.0,1e-3\n", "f.csv");
    EXPECT_EQ(t.rows, 2);
    EXPECT_EQ(t.columns, (std::vector<std::string>{"frame", "step_ms", "x"}));
    EXPECT_DOUBLE_EQ(t.mean("step_ms"), 3.0);
    EXPECT_DOUBLE_EQ(t.mean("x"), 0.0005);
    EXPECT_FALSE(t.has("missing"));
}

// A column the file lacks is an error naming the file and the column, never a column of zeros.
TEST(FramesCsv, MissingColumnIsAnInputError)
{
    const auto t = parse_frames_csv("frame,step_ms\n1,2.0\n", "run/frames.csv");
    try {
        t.mean("self_collision_ms");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("run/frames.csv"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'self_collision_ms'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(t.mean_if_measured("self_collision_ms"), InputError);
}

// An empty cell is "not measured": left out of the mean, not read as 0.
TEST(FramesCsv, EmptyCellIsNotMeasured)
{
    const auto t = parse_frames_csv("frame,crossings,penetrations\n1,,4\n2,,\n3,,8\n", "f.csv");
    EXPECT_EQ(t.rows, 3);
    EXPECT_FALSE(t.mean_if_measured("crossings").has_value());
    EXPECT_THROW(t.mean("crossings"), InputError);
    EXPECT_DOUBLE_EQ(t.mean("penetrations"), 6.0);  // over the two measured frames, not 12 / 3
    EXPECT_DOUBLE_EQ(*t.mean_if_measured("frame"), 2.0);
}

TEST(FramesCsv, HeaderOnlyGivesZeroMeans)
{
    const auto t = parse_frames_csv("a,b\n", "f.csv");
    EXPECT_EQ(t.rows, 0);
    EXPECT_DOUBLE_EQ(t.mean("a"), 0.0);
}

TEST(FramesCsv, MalformedInputThrowsNamingFileAndLine)
{
    EXPECT_THROW(parse_frames_csv("", "f.csv"), std::runtime_error);
    try {
        parse_frames_csv("a,b\n1,2\n3\n", "f.csv");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("f.csv:3"), std::string::npos) << e.what();
    }
    EXPECT_THROW(parse_frames_csv("a\nnan\n", "f.csv"), std::runtime_error);
    EXPECT_THROW(parse_frames_csv("a\n1x\n", "f.csv"), std::runtime_error);
    EXPECT_THROW(parse_frames_csv("a,a\n1,2\n", "f.csv"), std::runtime_error);
}

}  // namespace
}  // namespace fixdec::app::report
