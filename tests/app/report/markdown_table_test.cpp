// Markdown tables: marker with the row count, alignment row, escaped cells, padded rows.
#include "app/report/markdown_table.hpp"

#include <gtest/gtest.h>

namespace fixdec::app::report {
namespace {

TEST(MarkdownTable, RendersMarkerHeaderAlignmentAndRows)
{
    MarkdownTable t;
    t.id = "x";
    t.headers = {"a", "b"};
    t.aligns = {Align::Left, Align::Right};
    t.add_row({"1|2", "3"});
    t.add_row({"line\nbreak"});
    EXPECT_EQ(render_markdown_table(t),
              "<!-- table:x rows=2 -->\n| a | b |\n|---|---:|\n| 1\\|2 | 3 |\n| line break |  |\n");
}

TEST(MarkdownTable, ExtraCellsAreCutToTheHeader)
{
    MarkdownTable t;
    t.id = "y";
    t.headers = {"only"};
    t.add_row({"a", "b", "c"});
    EXPECT_EQ(render_markdown_table(t), "<!-- table:y rows=1 -->\n| only |\n|---|\n| a |\n");
}

}  // namespace
}  // namespace fixdec::app::report
