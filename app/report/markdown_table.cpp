#include "app/report/markdown_table.hpp"

namespace fixdec::app::report {

std::string markdown_cell(const std::string& s)
{
    std::string o;
    for (char c : s) {
        if (c == '|')
            o += "\\|";
        else if (c == '\n' || c == '\r')
            o += ' ';
        else
            o += c;
    }
    return o;
}

std::string render_markdown_table(const MarkdownTable& t)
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

}  // namespace fixdec::app::report
