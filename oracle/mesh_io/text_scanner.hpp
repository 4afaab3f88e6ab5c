// Line and token scanning shared by the text mesh readers. Every token remembers its line and
// column (both 1-based) so that each error names the exact place: "FILE:LINE:COL: what".
#pragma once

#include "core/types.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace fixdec::oracle::mesh_io {

struct Token {
    std::string_view text;
    std::size_t line = 0;
    std::size_t col = 0;
};

// A token as an error message shows it: printable ASCII kept, every other byte written \xNN
// (a binary file read as text is not copied into the message raw), and cut after 40 bytes with
// the token's length given, so a megabyte without a blank gives a one-line message.
std::string printable_token(std::string_view text);

[[noreturn]] void fail_at(const std::string& name, std::size_t line, std::size_t col, const std::string& what);

// Splits a buffer into lines ("\n" or "\r\n"); a final line without a newline is a line too.
class LineScanner {
public:
    explicit LineScanner(std::string_view bytes, std::size_t first_line = 1) : m_bytes(bytes), m_line(first_line - 1) {}

    // False at the end of the buffer.
    bool next(std::string_view& line);
    std::size_t line_number() const { return m_line; }
    std::size_t remaining_bytes() const { return m_bytes.size() - m_pos; }
    std::size_t offset() const { return m_pos; }

private:
    std::string_view m_bytes;
    std::size_t m_pos = 0;
    std::size_t m_line = 0;
};

// Whitespace-separated tokens of one line; text from `comment` (if not '\0') to the end of the
// line is ignored.
class TokenScanner {
public:
    TokenScanner(std::string_view line, std::size_t line_number, char comment = '#');
    bool next(Token& token);
    // The column just past the last character of the line (for "missing value" errors).
    std::size_t end_col() const { return m_line.size() + 1; }
    std::size_t line_number() const { return m_line_number; }

private:
    std::string_view m_line;
    std::size_t m_line_number;
    std::size_t m_pos = 0;
};

// Strict number parsing: the whole token must be the number. NaN and infinite values (and
// values that overflow a double) are rejected with the token's position.
double parse_finite_double(const std::string& name, const Token& token);
std::int64_t parse_int64(const std::string& name, const Token& token);
std::uint64_t parse_count(const std::string& name, const Token& token);

// "vertex index I is out of range (the file has N vertices)": every reader's message for a face
// corner that names no vertex (I as the file numbers vertices).
std::string vertex_out_of_range(std::int64_t index, std::uint64_t vertices);
// A 0-based vertex index (OFF, ASCII PLY): an integer in [0, vertices), else the error at the
// token.
std::uint32_t parse_vertex_index(const std::string& name, const Token& token, std::uint64_t vertices);

// True for an empty line or one holding only whitespace and a comment.
bool is_blank(std::string_view line, char comment = '#');

}  // namespace fixdec::oracle::mesh_io
