// A GitHub-flavoured markdown table. A marker comment `<!-- table:ID rows=N -->` precedes it so
// tools (and the report's test) can find a table and check its row count without guessing.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fixdec::app::report {

enum class Align { Left, Right };

struct MarkdownTable {
    std::string id;
    std::vector<std::string> headers;
    std::vector<Align> aligns;  // missing entries: Left
    std::vector<std::vector<std::string>> rows;

    void add_row(std::vector<std::string> cells) { rows.push_back(std::move(cells)); }
};

// A cell's text made safe inside a table row: '|' escaped, line breaks turned into spaces.
std::string markdown_cell(const std::string& s);

// Rows shorter than the header are padded with empty cells; longer rows are an error of the
// caller and are cut to the header's width so the table stays well-formed.
std::string render_markdown_table(const MarkdownTable& t);

}  // namespace fixdec::app::report
