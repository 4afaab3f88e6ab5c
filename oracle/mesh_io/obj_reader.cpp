// Wavefront OBJ: "v x y z [w | r g b]" and "f" lines whose corners are "i", "i/t", "i//n" or
// "i/t/n"; negative indices count back from the last vertex defined so far (-1 = the last one).
// Texture coordinates, normals, groups, materials, smoothing groups, lines and points are read
// past; any other statement (free-form curves and surfaces, which have no triangle meaning here)
// is an error, so that no geometry is silently dropped.
#include "oracle/mesh_io/mesh_builder.hpp"
#include "oracle/mesh_io/readers.hpp"
#include "oracle/mesh_io/text_scanner.hpp"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace fixdec::oracle::mesh_io {

namespace {

bool ignored_statement(std::string_view k)
{
    static constexpr std::array<std::string_view, 13> names{"vt",     "vn", "vp", "g",  "o",   "s",         "usemtl",
                                                            "mtllib", "l",  "p",  "mg", "lod", "shadow_obj"};
    for (std::string_view n : names)
        if (k == n) return true;
    return false;
}

// The vertex part of a face corner: the text before the first '/'; what follows must be
// "/[int]" or "/[int]/[int]" (texture and normal references, not checked further).
std::string_view corner_vertex(const std::string& name, const Token& t)
{
    const std::size_t slash = t.text.find('/');
    const std::string_view rest = slash == std::string_view::npos ? std::string_view{} : t.text.substr(slash);
    int slashes = 0;
    for (char c : rest) {
        if (c == '/')
            ++slashes;
        else if (!(c == '-' || (c >= '0' && c <= '9')))
            fail_at(name, t.line, t.col, "malformed face corner '" + printable_token(t.text) + "'");
    }
    if (slashes > 2) fail_at(name, t.line, t.col, "malformed face corner '" + printable_token(t.text) + "'");
    return t.text.substr(0, slash);
}

}  // namespace

Mesh parse_obj(std::string_view bytes, const std::string& name)
{
    MeshBuilder builder;
    LineScanner lines(bytes);
    std::string_view line;
    std::vector<std::uint32_t> polygon;
    std::vector<Token> corners;
    // A positive index may name a vertex defined further down (allowed by common readers); the
    // largest one is checked once every vertex is known, and reported where it appeared.
    std::int64_t max_forward = 0;
    Token max_forward_at;

    while (lines.next(line)) {
        TokenScanner tokens(line, lines.line_number());
        Token key;
        if (!tokens.next(key)) continue;
        if (key.text == "v") {
            double xyz[3];
            Token t;
            int count = 0;
            while (tokens.next(t)) {
                const double value = parse_finite_double(name, t);
                if (count < 3) xyz[count] = value;
                if (++count > 7) fail_at(name, t.line, t.col, "too many values on a vertex line");
            }
            if (count < 3)
                fail_at(name, lines.line_number(), tokens.end_col(),
                        "a vertex needs 3 coordinates, found " + std::to_string(count));
            if (builder.vertex_count() >= std::numeric_limits<std::uint32_t>::max())
                fail_at(name, key.line, key.col, "too many vertices");
            builder.add_vertex(xyz[0], xyz[1], xyz[2]);
        } else if (key.text == "f") {
            polygon.clear();
            corners.clear();
            Token t;
            while (tokens.next(t)) {
                const std::string_view vtext = corner_vertex(name, t);
                const std::int64_t index = parse_int64(name, Token{vtext, t.line, t.col});
                const auto defined = static_cast<std::int64_t>(builder.vertex_count());
                std::int64_t zero_based = 0;
                if (index > 0) {
                    zero_based = index - 1;
                    if (index > defined && index > max_forward) {
                        max_forward = index;
                        max_forward_at = t;
                    }
                    if (zero_based >= std::numeric_limits<std::uint32_t>::max())
                        fail_at(name, t.line, t.col, "vertex index " + std::to_string(index) + " is out of range");
                } else if (index < 0) {
                    zero_based = defined + index;
                    if (zero_based < 0)
                        fail_at(name, t.line, t.col,
                                "relative vertex index " + std::to_string(index) + " is out of range (" +
                                    std::to_string(defined) + " vertices defined so far)");
                } else {
                    fail_at(name, t.line, t.col, "vertex index 0 is invalid (OBJ indices start at 1)");
                }
                polygon.push_back(static_cast<std::uint32_t>(zero_based));
                corners.push_back(t);
            }
            if (polygon.size() < 3)
                fail_at(name, key.line, key.col,
                        "a face needs at least 3 vertices, found " + std::to_string(polygon.size()));
            const std::uint64_t face = builder.polygon_count();
            if (const auto r = builder.add_polygon(polygon)) {
                const Token& at = corners[r->second];
                fail_at(name, at.line, at.col,
                        repeated_corner_message(face, static_cast<std::int64_t>(polygon[r->second]) + 1, *r));
            }
        } else if (!ignored_statement(key.text)) {
            fail_at(name, key.line, key.col, "unsupported OBJ statement '" + printable_token(key.text) + "'");
        }
    }
    if (max_forward > static_cast<std::int64_t>(builder.vertex_count()))
        fail_at(name, max_forward_at.line, max_forward_at.col,
                vertex_out_of_range(max_forward, builder.vertex_count()));
    if (builder.triangle_count() == 0) fail_at(name, lines.line_number() + 1, 1, "no faces found");
    return builder.finish();
}

}  // namespace fixdec::oracle::mesh_io
