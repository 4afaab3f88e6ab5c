// Object File Format: a header keyword (OFF, or COFF/NOFF/CNOFF whose extra per-vertex values
// are read past), the counts "#V #F [#E]" (on the header line or the next non-comment line),
// then one vertex per line (x y z, extra values ignored) and one face per line
// ("k i1 ... ik", optional colour values after the indices ignored). Comments start with '#'.
// Binary OFF and 4D / n-dimensional variants are rejected.
#include "oracle/mesh_io/mesh_builder.hpp"
#include "oracle/mesh_io/readers.hpp"
#include "oracle/mesh_io/text_scanner.hpp"

#include <limits>
#include <string>
#include <vector>

namespace fixdec::oracle::mesh_io {

namespace {

// The next line that holds a token; false at the end of the file.
bool next_content_line(LineScanner& lines, std::string_view& line)
{
    while (lines.next(line))
        if (!is_blank(line)) return true;
    return false;
}

// A declared count larger than the bytes left could hold is rejected before anything is
// allocated for it: each record needs at least `min_bytes` characters.
void check_count_fits(const std::string& name, const Token& at, std::uint64_t count, std::size_t remaining,
                      std::size_t min_bytes, const char* what)
{
    if (count > remaining / min_bytes + 1)
        fail_at(name, at.line, at.col,
                std::string("declares ") + std::to_string(count) + " " + what + " but only " +
                    std::to_string(remaining) + " bytes follow");
}

}  // namespace

Mesh parse_off(std::string_view bytes, const std::string& name)
{
    LineScanner lines(bytes);
    std::string_view line;
    if (!next_content_line(lines, line)) fail_at(name, 1, 1, "empty file (expected the OFF header)");
    TokenScanner header(line, lines.line_number());
    Token keyword;
    header.next(keyword);
    if (keyword.text != "OFF" && keyword.text != "COFF" && keyword.text != "NOFF" && keyword.text != "CNOFF" &&
        keyword.text != "NCOFF")
        fail_at(name, keyword.line, keyword.col,
                "expected the header 'OFF' (or COFF, NOFF, CNOFF), found '" + printable_token(keyword.text) + "'");

    // Counts may follow the keyword on the same line.
    std::vector<Token> counts;
    Token t;
    while (header.next(t)) {
        if (t.text == "BINARY") fail_at(name, t.line, t.col, "binary OFF is not supported");
        counts.push_back(t);
    }
    if (counts.empty()) {
        if (!next_content_line(lines, line))
            fail_at(name, lines.line_number() + 1, 1, "truncated file: missing the vertex and face counts");
        TokenScanner count_tokens(line, lines.line_number());
        while (count_tokens.next(t)) counts.push_back(t);
    }
    if (counts.size() < 2 || counts.size() > 3)
        fail_at(name, counts.empty() ? lines.line_number() : counts[0].line, counts.empty() ? 1 : counts[0].col,
                "expected '#vertices #faces [#edges]'");
    const std::uint64_t nv = parse_count(name, counts[0]);
    const std::uint64_t nf = parse_count(name, counts[1]);
    if (counts.size() == 3) parse_count(name, counts[2]);
    if (nv >= std::numeric_limits<std::uint32_t>::max())
        fail_at(name, counts[0].line, counts[0].col, "too many vertices");
    check_count_fits(name, counts[0], nv, lines.remaining_bytes(), 6, "vertices");
    check_count_fits(name, counts[1], nf, lines.remaining_bytes(), 8, "faces");

    MeshBuilder builder;
    builder.reserve(nv, nf);
    for (std::uint64_t i = 0; i < nv; ++i) {
        if (!next_content_line(lines, line))
            fail_at(name, lines.line_number() + 1, 1,
                    "truncated file: expected vertex " + std::to_string(i) + " of " + std::to_string(nv));
        TokenScanner tokens(line, lines.line_number());
        double xyz[3];
        for (int k = 0; k < 3; ++k) {
            if (!tokens.next(t)) fail_at(name, lines.line_number(), tokens.end_col(), "a vertex needs 3 coordinates");
            xyz[k] = parse_finite_double(name, t);
        }
        while (tokens.next(t)) parse_finite_double(name, t);
        builder.add_vertex(xyz[0], xyz[1], xyz[2]);
    }

    std::vector<std::uint32_t> polygon;
    std::vector<Token> corners;
    for (std::uint64_t f = 0; f < nf; ++f) {
        if (!next_content_line(lines, line))
            fail_at(name, lines.line_number() + 1, 1,
                    "truncated file: expected face " + std::to_string(f) + " of " + std::to_string(nf));
        TokenScanner tokens(line, lines.line_number());
        tokens.next(t);
        const std::uint64_t k = parse_count(name, t);
        if (k < 3) fail_at(name, t.line, t.col, "a face needs at least 3 vertices, found " + std::to_string(k));
        polygon.clear();
        corners.clear();
        for (std::uint64_t c = 0; c < k; ++c) {
            if (!tokens.next(t))
                fail_at(name, lines.line_number(), tokens.end_col(),
                        "face declares " + std::to_string(k) + " vertices, found " + std::to_string(c));
            polygon.push_back(parse_vertex_index(name, t, nv));
            corners.push_back(t);
        }
        while (tokens.next(t)) parse_finite_double(name, t);
        if (const auto r = builder.add_polygon(polygon))
            fail_at(name, corners[r->second].line, corners[r->second].col,
                    repeated_corner_message(f, polygon[r->second], *r));
    }
    if (next_content_line(lines, line)) {
        TokenScanner tokens(line, lines.line_number());
        tokens.next(t);
        fail_at(name, t.line, t.col, "unexpected data after the last face");
    }
    if (builder.triangle_count() == 0) fail_at(name, lines.line_number() + 1, 1, "no faces found");
    return builder.finish();
}

}  // namespace fixdec::oracle::mesh_io
