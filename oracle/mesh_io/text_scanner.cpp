#include "oracle/mesh_io/text_scanner.hpp"

#include "oracle/fp_traps_suspended.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace fixdec::oracle::mesh_io {

void fail_at(const std::string& name, std::size_t line, std::size_t col, const std::string& what)
{
    throw InputError(name + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
}

std::string printable_token(std::string_view text)
{
    constexpr std::size_t kShown = 40;
    std::string out;
    for (std::size_t k = 0; k < text.size() && k < kShown; ++k) {
        const auto c = static_cast<unsigned char>(text[k]);
        if (c >= 0x20 && c < 0x7F && c != '\\') {
            out += static_cast<char>(c);
        } else {
            static const char hex[] = "0123456789abcdef";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 0xF];
        }
    }
    if (text.size() > kShown) out += "... (" + std::to_string(text.size()) + " bytes)";
    return out;
}

bool LineScanner::next(std::string_view& line)
{
    if (m_pos >= m_bytes.size()) return false;
    const std::size_t nl = m_bytes.find('\n', m_pos);
    const std::size_t end = nl == std::string_view::npos ? m_bytes.size() : nl;
    line = m_bytes.substr(m_pos, end - m_pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    m_pos = nl == std::string_view::npos ? m_bytes.size() : nl + 1;
    ++m_line;
    return true;
}

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
}  // namespace

TokenScanner::TokenScanner(std::string_view line, std::size_t line_number, char comment)
    : m_line(line), m_line_number(line_number)
{
    if (comment != '\0') {
        const std::size_t c = m_line.find(comment);
        if (c != std::string_view::npos) m_line = m_line.substr(0, c);
    }
}

bool TokenScanner::next(Token& token)
{
    while (m_pos < m_line.size() && is_space(m_line[m_pos])) ++m_pos;
    if (m_pos >= m_line.size()) return false;
    const std::size_t begin = m_pos;
    while (m_pos < m_line.size() && !is_space(m_line[m_pos])) ++m_pos;
    token = Token{m_line.substr(begin, m_pos - begin), m_line_number, begin + 1};
    return true;
}

bool is_blank(std::string_view line, char comment)
{
    TokenScanner scanner(line, 0, comment);
    Token t;
    return !scanner.next(t);
}

namespace {
// from_chars rejects a leading '+', which some writers emit.
std::string_view strip_plus(std::string_view s)
{
    if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    return s;
}
}  // namespace

double parse_finite_double(const std::string& name, const Token& token)
{
    const std::string_view s = strip_plus(token.text);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ptr != s.data() + s.size() || (ec != std::errc{} && ec != std::errc::result_out_of_range))
        fail_at(name, token.line, token.col, "expected a number, found '" + printable_token(token.text) + "'");
    if (ec == std::errc::result_out_of_range) {
        // Out of range is either an overflow (rejected) or an underflow to a tiny value, which
        // strtod rounds to the nearest representable number (kept). strtod signals the overflow
        // or underflow through the floating-point flags, which must not trap here.
        const std::string copy(s);
        {
            const FpTrapsSuspended no_traps;
            value = std::strtod(copy.c_str(), nullptr);
        }
        if (!std::isfinite(value))
            fail_at(name, token.line, token.col, "number '" + printable_token(copy) + "' overflows a double");
    }
    if (!std::isfinite(value))
        fail_at(name, token.line, token.col, "coordinate is not finite ('" + printable_token(token.text) + "')");
    return value;
}

std::int64_t parse_int64(const std::string& name, const Token& token)
{
    const std::string_view s = strip_plus(token.text);
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range)
        fail_at(name, token.line, token.col, "integer '" + printable_token(token.text) + "' is out of range");
    if (ec != std::errc{} || ptr != s.data() + s.size())
        fail_at(name, token.line, token.col, "expected an integer, found '" + printable_token(token.text) + "'");
    return value;
}

std::string vertex_out_of_range(std::int64_t index, std::uint64_t vertices)
{
    return "vertex index " + std::to_string(index) + " is out of range (the file has " + std::to_string(vertices) +
           " vertices)";
}

std::uint32_t parse_vertex_index(const std::string& name, const Token& token, std::uint64_t vertices)
{
    const std::int64_t index = parse_int64(name, token);
    if (index < 0 || static_cast<std::uint64_t>(index) >= vertices)
        fail_at(name, token.line, token.col, vertex_out_of_range(index, vertices));
    return static_cast<std::uint32_t>(index);
}

std::uint64_t parse_count(const std::string& name, const Token& token)
{
    const std::int64_t v = parse_int64(name, token);
    if (v < 0) fail_at(name, token.line, token.col, "count must not be negative, found " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
}

}  // namespace fixdec::oracle::mesh_io
