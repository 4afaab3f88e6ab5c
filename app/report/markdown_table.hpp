// A GitHub-flavoured markdown table. A marker comment `<!-- table:ID rows=N -->` precedes it so
// tools (and the report's test) can find a table and check its row count without guessing.
#pragma once

#include <string>
#include <vector>

namespace fixdec::app::report {

enum class Align { Left, Right };

struct MarkdownTable {
    std::string id;
    std::vector<std::string> headers;
    std::vector<Align> aligns;                 // missing entries: Left
    std::vector<std::vector<std::string>> rows;

    void add_row(std::vector<std::string> cells) { rows.push_back(std::move(cells)); }
};

// A cell's text made safe inside a table row: '|' escaped, line breaks turned into spaces.
inline std::string markdown_cell(const std::string& s)
{
    std::string o;
    for (char c : s) {
        if (c == '|') o += "\\|";
        else if (c == '\n' || c == '\r') o += ' ';
        else o += c;
    }
    return o;
}

// Rows shorter than the header are padded with empty cells; longer rows are an error of the
// caller and are cut to the header's width so the table stays well-formed.
inline std::string render_markdown_table(const MarkdownTable& t)
{
    std::string o = "<!-- table:" + t.id + " rows=" + std::to_string(t.rows.size()) + " -->\n|";
    auto cell = [&o](const std::string& text) {
        o += ' ';
        o += markdown_cell(text);
        o += " |";
    };
    for (const auto& h : t.headers) cell(h);
    o += "\n|";
    for (std::size_t c = 0; c < t.headers.size(); ++c)
        o += c < t.aligns.size() && t.aligns[c] == Align::Right ? "---:|" : "---|";
    o += "\n";
    for (const auto& r : t.rows) {
        o += "|";
        for (std::size_t c = 0; c < t.headers.size(); ++c) cell(c < r.size() ? r[c] : std::string());
        o += "\n";
    }
    return o;
}

} // namespace fixdec::app::report
