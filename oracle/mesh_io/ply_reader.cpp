// Stanford PLY, ascii and binary (little- and big-endian). The header declares elements with
// scalar and list properties; only `vertex` (x, y, z of any numeric type) and `face` (a list
// property named vertex_indices or vertex_index, any integer count and index types) are used;
// every other property and element is read past. Errors in the header and in ascii data are
// located by line and column, errors in binary data by the byte offset in the file.
#include "oracle/mesh_io/mesh_builder.hpp"
#include "oracle/mesh_io/readers.hpp"
#include "oracle/mesh_io/text_scanner.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace fixdec::oracle::mesh_io {

namespace {

enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<Scalar> scalar_from_name(std::string_view s)
{
    if (s == "char" || s == "int8") return Scalar::i8;
    if (s == "uchar" || s == "uint8") return Scalar::u8;
    if (s == "short" || s == "int16") return Scalar::i16;
    if (s == "ushort" || s == "uint16") return Scalar::u16;
    if (s == "int" || s == "int32") return Scalar::i32;
    if (s == "uint" || s == "uint32") return Scalar::u32;
    if (s == "float" || s == "float32") return Scalar::f32;
    if (s == "double" || s == "float64") return Scalar::f64;
    return std::nullopt;
}

std::size_t size_of(Scalar s)
{
    switch (s) {
    case Scalar::i8:
    case Scalar::u8: return 1;
    case Scalar::i16:
    case Scalar::u16: return 2;
    case Scalar::i32:
    case Scalar::u32:
    case Scalar::f32: return 4;
    case Scalar::f64: return 8;
    }
    return 8;
}

bool is_integer(Scalar s) { return s != Scalar::f32 && s != Scalar::f64; }

struct Property {
    std::string name;
    bool list = false;
    Scalar type = Scalar::f64;       // the value type (the item type of a list)
    Scalar count_type = Scalar::u8;  // lists only
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> props;
    Token at;  // where it was declared, for count errors
};

enum class Encoding { ascii, binary_le, binary_be };

struct Header {
    Encoding encoding = Encoding::ascii;
    std::vector<Element> elements;
    std::size_t data_offset = 0;
    std::size_t lines = 0;  // header lines, so ascii data line numbers continue from there
};

Header parse_header(std::string_view bytes, const std::string& name)
{
    Header h;
    LineScanner lines(bytes);
    std::string_view line;
    if (!lines.next(line) || line != "ply") fail_at(name, 1, 1, "not a PLY file (the first line must be 'ply')");
    bool have_format = false;
    bool ended = false;
    while (lines.next(line)) {
        TokenScanner tokens(line, lines.line_number(), '\0');
        Token key;
        if (!tokens.next(key)) continue;
        Token t;
        if (key.text == "comment" || key.text == "obj_info") continue;
        if (key.text == "end_header") {
            ended = true;
            break;
        }
        if (key.text == "format") {
            if (!tokens.next(t)) fail_at(name, key.line, tokens.end_col(), "missing the format name");
            if (t.text == "ascii")
                h.encoding = Encoding::ascii;
            else if (t.text == "binary_little_endian")
                h.encoding = Encoding::binary_le;
            else if (t.text == "binary_big_endian")
                h.encoding = Encoding::binary_be;
            else
                fail_at(name, t.line, t.col, "unknown PLY format '" + printable_token(t.text) + "'");
            if (!tokens.next(t) || t.text != "1.0")
                fail_at(name, key.line, tokens.end_col(), "expected format version 1.0");
            have_format = true;
        } else if (key.text == "element") {
            Element e;
            if (!tokens.next(t)) fail_at(name, key.line, tokens.end_col(), "missing the element name");
            e.name = std::string(t.text);
            if (!tokens.next(t)) fail_at(name, key.line, tokens.end_col(), "missing the element count");
            e.count = parse_count(name, t);
            e.at = t;
            h.elements.push_back(std::move(e));
        } else if (key.text == "property") {
            if (h.elements.empty()) fail_at(name, key.line, key.col, "property before any element");
            Property p;
            if (!tokens.next(t)) fail_at(name, key.line, tokens.end_col(), "missing the property type");
            if (t.text == "list") {
                p.list = true;
                if (!tokens.next(t)) fail_at(name, key.line, tokens.end_col(), "missing the list count type");
                const auto count_type = scalar_from_name(t.text);
                if (!count_type || !is_integer(*count_type))
                    fail_at(name, t.line, t.col,
                            "list count type must be an integer type, found '" + printable_token(t.text) + "'");
                p.count_type = *count_type;
                if (!tokens.next(t)) fail_at(name, key.line, tokens.end_col(), "missing the list item type");
            }
            const auto type = scalar_from_name(t.text);
            if (!type) fail_at(name, t.line, t.col, "unknown property type '" + printable_token(t.text) + "'");
            p.type = *type;
            if (!tokens.next(t)) fail_at(name, key.line, tokens.end_col(), "missing the property name");
            p.name = std::string(t.text);
            h.elements.back().props.push_back(std::move(p));
        } else {
            fail_at(name, key.line, key.col, "unknown header line '" + printable_token(key.text) + "'");
        }
    }
    if (!ended) fail_at(name, lines.line_number() + 1, 1, "truncated header (no end_header)");
    if (!have_format) fail_at(name, 2, 1, "missing the format line");
    h.data_offset = lines.offset();
    h.lines = lines.line_number();
    return h;
}

// Which properties of `vertex` and `face` carry the mesh.
struct Layout {
    const Element* vertex = nullptr;
    const Element* face = nullptr;
    int xyz[3] = {-1, -1, -1};
    int indices = -1;
};

Layout find_layout(const Header& h, const std::string& name)
{
    Layout L;
    for (const Element& e : h.elements) {
        if (e.name == "vertex") {
            if (L.vertex) fail_at(name, e.at.line, e.at.col, "a second vertex element");
            L.vertex = &e;
            for (int i = 0; i < static_cast<int>(e.props.size()); ++i)
                for (int k = 0; k < 3; ++k)
                    if (e.props[i].name == std::string(1, static_cast<char>('x' + k))) {
                        if (e.props[i].list) fail_at(name, e.at.line, e.at.col, "vertex coordinate is a list");
                        L.xyz[k] = i;
                    }
            for (int k = 0; k < 3; ++k)
                if (L.xyz[k] < 0)
                    fail_at(name, e.at.line, e.at.col,
                            std::string("the vertex element has no property '") + static_cast<char>('x' + k) + "'");
        } else if (e.name == "face") {
            if (L.face) fail_at(name, e.at.line, e.at.col, "a second face element");
            L.face = &e;
            for (int i = 0; i < static_cast<int>(e.props.size()); ++i)
                if (e.props[i].list && (e.props[i].name == "vertex_indices" || e.props[i].name == "vertex_index"))
                    L.indices = i;
            if (L.indices < 0)
                fail_at(name, e.at.line, e.at.col, "the face element has no list property vertex_indices");
            if (!is_integer(e.props[L.indices].type))
                fail_at(name, e.at.line, e.at.col, "face vertex indices must have an integer type");
        }
    }
    if (!L.face || L.face->count == 0) fail_at(name, h.lines, 1, "no faces found (no face element or 0 faces)");
    if (!L.vertex) fail_at(name, h.lines, 1, "faces but no vertex element");
    if (L.vertex->count >= std::numeric_limits<std::uint32_t>::max())
        fail_at(name, L.vertex->at.line, L.vertex->at.col, "too many vertices");
    return L;
}

// Binary data: every value is read with a bounds check; errors carry the byte offset.
class ByteReader {
public:
    ByteReader(std::string_view bytes, std::size_t pos, bool big_endian, const std::string& name)
        : m_bytes(bytes), m_pos(pos), m_big(big_endian), m_name(name)
    {}

    [[noreturn]] void fail(std::size_t at, const std::string& what) const
    {
        throw InputError(m_name + ":byte " + std::to_string(at) + ": " + what);
    }
    std::size_t pos() const { return m_pos; }
    std::size_t remaining() const { return m_bytes.size() - m_pos; }

    void need(std::size_t n, const char* what) const
    {
        if (n > remaining())
            fail(m_pos, std::string("truncated file: expected ") + what + " (" + std::to_string(n) + " bytes, " +
                            std::to_string(remaining()) + " left)");
    }
    void skip(std::size_t n, const char* what)
    {
        need(n, what);
        m_pos += n;
    }

    double read_real(Scalar s, const char* what)
    {
        switch (s) {
        case Scalar::f32: return static_cast<double>(std::bit_cast<float>(read_bits<std::uint32_t>(what)));
        case Scalar::f64: return std::bit_cast<double>(read_bits<std::uint64_t>(what));
        default: return static_cast<double>(read_int(s, what));
        }
    }
    std::int64_t read_int(Scalar s, const char* what)
    {
        switch (s) {
        case Scalar::i8: return static_cast<std::int8_t>(read_bits<std::uint8_t>(what));
        case Scalar::u8: return read_bits<std::uint8_t>(what);
        case Scalar::i16: return static_cast<std::int16_t>(read_bits<std::uint16_t>(what));
        case Scalar::u16: return read_bits<std::uint16_t>(what);
        case Scalar::i32: return static_cast<std::int32_t>(read_bits<std::uint32_t>(what));
        case Scalar::u32: return read_bits<std::uint32_t>(what);
        default: fail(m_pos, std::string(what) + " must have an integer type");
        }
    }

private:
    template <class U>
    U read_bits(const char* what)
    {
        need(sizeof(U), what);
        U v;
        std::memcpy(&v, m_bytes.data() + m_pos, sizeof(U));
        m_pos += sizeof(U);
        if (m_big) v = byteswap(v);
        return v;
    }
    template <class U>
    static U byteswap(U v)
    {
        U r = 0;
        for (std::size_t i = 0; i < sizeof(U); ++i) r = static_cast<U>((r << 8) | ((v >> (8 * i)) & 0xFF));
        return r;
    }

    std::string_view m_bytes;
    std::size_t m_pos;
    bool m_big;
    const std::string& m_name;
};

std::size_t min_binary_size(const Element& e)
{
    std::size_t n = 0;
    for (const Property& p : e.props) n += size_of(p.list ? p.count_type : p.type);
    return n;
}

Mesh parse_binary(std::string_view bytes, const std::string& name, const Header& h, const Layout& L)
{
    ByteReader in(bytes, h.data_offset, h.encoding == Encoding::binary_be, name);
    // Bound every declared count by the bytes left before anything is allocated for it.
    {
        std::size_t left = in.remaining();
        for (const Element& e : h.elements) {
            const std::size_t min_size = min_binary_size(e);
            if (min_size == 0) continue;
            if (e.count > left / min_size)
                fail_at(name, e.at.line, e.at.col,
                        "declares " + std::to_string(e.count) + " " + printable_token(e.name) + " elements (at least " +
                            std::to_string(min_size) + " bytes each) but only " + std::to_string(left) +
                            " bytes of data follow");
            left -= static_cast<std::size_t>(e.count) * min_size;
        }
    }
    MeshBuilder builder;
    builder.reserve(static_cast<std::size_t>(L.vertex->count), static_cast<std::size_t>(L.face->count));
    const std::uint64_t nv = L.vertex->count;
    std::vector<std::uint32_t> polygon;
    std::vector<std::size_t> corner_at;  // byte offset of each index
    for (const Element& e : h.elements) {
        if (e.props.empty()) continue;
        for (std::uint64_t item = 0; item < e.count; ++item) {
            double xyz[3] = {0, 0, 0};
            for (int p = 0; p < static_cast<int>(e.props.size()); ++p) {
                const Property& prop = e.props[p];
                if (!prop.list) {
                    if (&e == L.vertex && (p == L.xyz[0] || p == L.xyz[1] || p == L.xyz[2])) {
                        const std::size_t at = in.pos();
                        const double v = in.read_real(prop.type, "a vertex coordinate");
                        if (!std::isfinite(v))
                            in.fail(at, "vertex " + std::to_string(item) + " has a coordinate that is not finite");
                        xyz[p == L.xyz[0] ? 0 : p == L.xyz[1] ? 1 : 2] = v;
                    } else {
                        in.skip(size_of(prop.type), "a property value");
                    }
                    continue;
                }
                const std::size_t at = in.pos();
                const std::int64_t count = in.read_int(prop.count_type, "a list count");
                if (count < 0) in.fail(at, "negative list count " + std::to_string(count));
                const std::size_t item_size = size_of(prop.type);
                if (static_cast<std::uint64_t>(count) > in.remaining() / item_size)
                    in.fail(at, "truncated file: list of " + std::to_string(count) + " values does not fit in the " +
                                    std::to_string(in.remaining()) + " bytes left");
                if (&e == L.face && p == L.indices) {
                    if (count < 3)
                        in.fail(at, "face " + std::to_string(item) + " has " + std::to_string(count) +
                                        " vertices (at least 3 needed)");
                    polygon.clear();
                    corner_at.clear();
                    for (std::int64_t c = 0; c < count; ++c) {
                        const std::size_t iat = in.pos();
                        const std::int64_t index = in.read_int(prop.type, "a vertex index");
                        if (index < 0 || static_cast<std::uint64_t>(index) >= nv)
                            in.fail(iat, vertex_out_of_range(index, nv));
                        polygon.push_back(static_cast<std::uint32_t>(index));
                        corner_at.push_back(iat);
                    }
                    if (const auto r = builder.add_polygon(polygon))
                        in.fail(corner_at[r->second], repeated_corner_message(item, polygon[r->second], *r));
                } else {
                    in.skip(static_cast<std::size_t>(count) * item_size, "list values");
                }
            }
            if (&e == L.vertex) builder.add_vertex(xyz[0], xyz[1], xyz[2]);
        }
    }
    if (in.remaining() != 0)
        in.fail(in.pos(), std::to_string(in.remaining()) + " unexpected bytes after the last element");
    return builder.finish();
}

Mesh parse_ascii(std::string_view bytes, const std::string& name, const Header& h, const Layout& L)
{
    const std::string_view data = bytes.substr(h.data_offset);
    // Each item is one line of at least one token per property: 2 bytes per token.
    for (const Element& e : h.elements) {
        if (e.props.empty()) continue;
        const std::size_t min_size = 2 * e.props.size();
        if (e.count > data.size() / min_size + 1)
            fail_at(name, e.at.line, e.at.col,
                    "declares " + std::to_string(e.count) + " " + printable_token(e.name) + " elements but only " +
                        std::to_string(data.size()) + " bytes of data follow");
    }
    MeshBuilder builder;
    builder.reserve(static_cast<std::size_t>(L.vertex->count), static_cast<std::size_t>(L.face->count));
    const std::uint64_t nv = L.vertex->count;
    LineScanner lines(data, h.lines + 1);
    std::string_view line;
    std::vector<std::uint32_t> polygon;
    std::vector<Token> corners;
    for (const Element& e : h.elements) {
        if (e.props.empty()) continue;
        for (std::uint64_t item = 0; item < e.count; ++item) {
            do {
                if (!lines.next(line))
                    fail_at(name, lines.line_number() + 1, 1,
                            "truncated file: expected " + printable_token(e.name) + " " + std::to_string(item) +
                                " of " + std::to_string(e.count));
            } while (is_blank(line, '\0'));
            TokenScanner tokens(line, lines.line_number(), '\0');
            Token t;
            auto next = [&](const char* what) {
                if (!tokens.next(t))
                    fail_at(name, lines.line_number(), tokens.end_col(), std::string("missing ") + what);
                return t;
            };
            double xyz[3] = {0, 0, 0};
            for (int p = 0; p < static_cast<int>(e.props.size()); ++p) {
                const Property& prop = e.props[p];
                if (!prop.list) {
                    next("a property value");
                    if (&e == L.vertex && (p == L.xyz[0] || p == L.xyz[1] || p == L.xyz[2]))
                        xyz[p == L.xyz[0] ? 0 : p == L.xyz[1] ? 1 : 2] = parse_finite_double(name, t);
                    continue;
                }
                const std::uint64_t count = parse_count(name, next("a list count"));
                if (&e == L.face && p == L.indices) {
                    if (count < 3)
                        fail_at(name, t.line, t.col,
                                "a face needs at least 3 vertices, found " + std::to_string(count));
                    polygon.clear();
                    corners.clear();
                    for (std::uint64_t c = 0; c < count; ++c) {
                        polygon.push_back(parse_vertex_index(name, next("a vertex index"), nv));
                        corners.push_back(t);
                    }
                    if (const auto r = builder.add_polygon(polygon))
                        fail_at(name, corners[r->second].line, corners[r->second].col,
                                repeated_corner_message(item, polygon[r->second], *r));
                } else {
                    for (std::uint64_t c = 0; c < count; ++c) next("a list value");
                }
            }
            if (tokens.next(t))
                fail_at(name, t.line, t.col, "more values than the header declares for " + printable_token(e.name));
            if (&e == L.vertex) builder.add_vertex(xyz[0], xyz[1], xyz[2]);
        }
    }
    while (lines.next(line)) {
        if (is_blank(line, '\0')) continue;
        TokenScanner tokens(line, lines.line_number(), '\0');
        Token t;
        tokens.next(t);
        fail_at(name, t.line, t.col, "unexpected data after the last element");
    }
    return builder.finish();
}

}  // namespace

Mesh parse_ply(std::string_view bytes, const std::string& name)
{
    const Header h = parse_header(bytes, name);
    const Layout L = find_layout(h, name);
    return h.encoding == Encoding::ascii ? parse_ascii(bytes, name, h, L) : parse_binary(bytes, name, h, L);
}

}  // namespace fixdec::oracle::mesh_io
