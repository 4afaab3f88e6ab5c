// At least 200 mutated scene files (`fixdec run`) and 200 mutated mesh files (`fixdec certify`:
// OBJ, OFF, PLY ascii and binary) through the real binary: each is rejected with exit 2 and a
// message naming the file, never a crash or a hang, and nothing is left behind that claims
// success (no summary.json, no certificate.json).
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <random>

namespace fixdec {
namespace {

std::string bin() { return test::fixdec_binary().string(); }

const char* kBase = R"(name = "base"
description = "a valid scene the mutations start from"
seed = 3
oracles = ["cgal", "contacts"]
[cloth]
nx = 8
ny = 8
width = 0.5
height = 0.5
mass = 0.2
origin = [0.0, 1.0, 0.0]
thickness = 0.02
strain_limit = 0.1
[time]
dt = 0.016
substeps = 2
frames = 3
[[pins]]
node = [0, 0]
[[effects]]
type = "gravity"
g = [0.0, -9.81, 0.0]
[[effects]]
type = "springs"
iterations = 4
[[effects]]
type = "self_collision"
broadphase = "fixdec"
response = "im"
k = 2
[[effects]]
type = "strain_limit"
iterations = 50
)";

// Every mutation below makes the scene invalid by construction.
std::vector<std::string> scene_mutations()
{
    std::vector<std::string> out;
    const std::string base = kBase;
    // Replace the value of each `key = value` line with each bad literal.
    const std::vector<std::string> bad_values{"nan",      "inf",    "-inf",    "1e400",   "-1", "-1e9",
                                              "\"text\"", "[1, 2]", "{a = 1}", "1e-400x", "",   "[nan, 0, 0]"};
    std::size_t pos = 0;
    while ((pos = base.find(" = ", pos)) != std::string::npos) {
        const std::size_t line_start = base.rfind('\n', pos) + 1;
        const std::size_t line_end = base.find('\n', pos);
        const std::string key = base.substr(line_start, pos - line_start);
        for (const auto& v : bad_values) {
            // Some bad literals are valid for some keys (a string for `name`, -1 for a vec3's
            // component is not at the key level): skip the ones that could be valid.
            if ((key == "name" || key == "description" || key == "type" || key == "broadphase" || key == "response") &&
                v == "\"text\"")
                continue;
            if ((key == "description") && v.empty()) continue;
            if (key == "seed" && v == "-1e9") continue;  // a float for an integer: still invalid, keep
            if (key == "origin" && (v == "-1" || v == "-1e9")) continue;
            if (key == "node" && v == "[1, 2]") continue;
            out.push_back(base.substr(0, pos + 3) + v + base.substr(line_end));
        }
        pos = line_end;
    }
    // Structural damage: unknown keys, truncations inside a string, huge grids, pins out of range.
    out.push_back(base + "colour = 3\n");
    // Inputs on which toml++ 3.3.0 trips its own internal assert before reporting the error
    // (found by the libFuzzer target): the Release binary must still report them cleanly.
    for (const char* s : {"[\n", "[[\n", "a.\n", "[cloth\n", "x = [1,\n"}) out.push_back(s);
    // Where toml++ 3.3.0 reached an unreachable point (libFuzzer): a non-ASCII letter then NULs.
    out.push_back(std::string("\xc8\xba\0\0", 4));
    out.push_back(std::string("a = \"\xed\xa0\x80\"\n"));   // an encoded surrogate: not UTF-8
    out.push_back(std::string("seed = 1\xc3\xa9\n"));       // U+00E9 outside a string (toml++ UB)
    out.push_back(std::string("seed = 1 \xef\xb0\x90\n"));  // U+FC10 outside a string
    out.push_back("[cloth]\nnx = 100000\nny = 100000\n");   // 1e10 particles: over max_particles
    out.push_back("[cloth]\nnx = 1000000000\nny = 1\n");
    out.push_back(std::string(kBase).replace(std::string(kBase).find("node = [0, 0]"), 13, "node = [99, 0]"));
    out.push_back(std::string(kBase).replace(std::string(kBase).find("node = [0, 0]"), 13, "node = [-1, 0]"));
    const std::size_t quote = base.find("a valid scene");
    std::mt19937_64 rng(12345);
    for (int k = 0; k < 20; ++k) out.push_back(base.substr(0, quote + 1 + rng() % 10));  // unterminated string
    for (int k = 0; k < 20; ++k) {
        std::string garbage(64 + rng() % 512, '\0');
        for (auto& ch : garbage) ch = static_cast<char>(rng() | 0x80);  // never valid UTF-8 TOML
        out.push_back(garbage);
    }
    for (int k = 0; k < 10; ++k) {
        std::string s = base;
        s[base.find("[time]") + 1 + (k % 3)] = '\x01';
        out.push_back(s);
    }
    return out;
}

TEST(MutatedInput, EveryMutatedSceneIsRejectedCleanly)
{
    const auto mutations = scene_mutations();
    ASSERT_GE(mutations.size(), 200u);
    test::TempDir dir;
    for (std::size_t k = 0; k < mutations.size(); ++k) {
        const auto scene = dir.path / (std::string("m").append(std::to_string(k)).append(".toml"));
        const auto out = dir.path / std::string("out").append(std::to_string(k));
        test::write_text(scene, mutations[k]);
        const auto r = test::run_process("timeout 20 " + bin() + " run " + scene.string() + " --out " + out.string());
        ASSERT_EQ(r.exit_code, 2) << "mutation " << k << ":\n" << mutations[k] << "\n--- output:\n" << r.output;
        EXPECT_NE(r.output.find(scene.string()), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
        EXPECT_FALSE(std::filesystem::exists(out / "summary.json")) << "mutation " << k;
    }
}

// ---- Mesh files ------------------------------------------------------------------------------
// A unit square in two triangles, written in each format from the same parts, so that each
// mutation below changes exactly one part of a valid file. Every mutation is invalid by
// construction: the comment at each one says which rule of the reader it breaks.

using Vertices = std::vector<std::array<std::string, 3>>;
using Faces = std::vector<std::vector<std::string>>;  // OFF / PLY: the count first, as written

const Vertices kVertices = {{"0", "0", "0"}, {"1", "0", "0"}, {"1", "1", "0.5"}, {"0", "1", "0"}};
const Faces kObjFaces = {{"1", "2", "3"}, {"1", "3", "4"}};         // 1-based, no count
const Faces kFaces = {{"3", "0", "1", "2"}, {"3", "0", "2", "3"}};  // 0-based, with count

struct MeshMutation {
    std::string ext;  // obj, off, ply
    std::string bytes;
    std::string what;  // shown when the binary accepts it
};

std::string obj_text(const Vertices& v, const Faces& f)
{
    std::string s = "# a unit square\n";
    for (const auto& p : v) s += "v " + p[0] + " " + p[1] + " " + p[2] + "\n";
    for (const auto& face : f) {
        s += "f";
        for (const auto& i : face) s += " " + i;
        s += "\n";
    }
    return s;
}

std::string off_text(const Vertices& v, const Faces& f, const std::string& counts = "4 2 0",
                     const std::string& keyword = "OFF")
{
    std::string s = keyword + "\n# a unit square\n" + counts + "\n";
    for (const auto& p : v) s += p[0] + " " + p[1] + " " + p[2] + "\n";
    for (const auto& face : f) {
        for (std::size_t k = 0; k < face.size(); ++k) s += (k ? " " : "") + face[k];
        s += "\n";
    }
    return s;
}

struct PlyHeader {
    std::string magic = "ply";
    std::string format = "ascii 1.0";
    std::string vertices = "4";
    std::string faces = "2";
    std::vector<std::string> vertex_props = {"property float x", "property float y", "property float z"};
    std::string face_prop = "property list uchar int vertex_indices";
    std::string end = "end_header";
    std::string text() const
    {
        std::string s = magic + "\nformat " + format + "\nelement vertex " + vertices + "\n";
        for (const auto& p : vertex_props) s += p + "\n";
        s += "element face " + faces + "\n";
        if (!face_prop.empty()) s += face_prop + "\n";
        return s + end + "\n";
    }
};

std::string ply_ascii(const Vertices& v, const Faces& f, const PlyHeader& h = {})
{
    std::string s = h.text();
    for (const auto& p : v) s += p[0] + " " + p[1] + " " + p[2] + "\n";
    for (const auto& face : f) {
        for (std::size_t k = 0; k < face.size(); ++k) s += (k ? " " : "") + face[k];
        s += "\n";
    }
    return s;
}

// Binary little-endian: float x y z, then per face a uint8 count and int32 indices.
struct BinaryFace {
    std::uint8_t count;
    std::vector<std::int32_t> indices;
};
using BinaryVertices = std::vector<std::array<float, 3>>;
const BinaryVertices kBinaryVertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5f}, {0, 1, 0}};
const std::vector<BinaryFace> kBinaryFaces = {{3, {0, 1, 2}}, {3, {0, 2, 3}}};

template <class T>
void put_le(std::string& s, T value)
{
    static_assert(std::endian::native == std::endian::little, "the test writes little-endian data");
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    s.append(b, sizeof(T));
}

std::string ply_binary(const BinaryVertices& v, const std::vector<BinaryFace>& f, PlyHeader h = {})
{
    if (h.format == "ascii 1.0") h.format = "binary_little_endian 1.0";
    std::string s = h.text();
    for (const auto& p : v)
        for (float c : p) put_le(s, c);
    for (const auto& face : f) {
        put_le(s, face.count);
        for (std::int32_t i : face.indices) put_le(s, i);
    }
    return s;
}

// Deterministic garbage, every byte with the high bit set: never a line break, a space or
// ASCII, so no reader can find its header or a statement in it.
std::string garbage(std::mt19937_64& rng)
{
    std::string g(64 + rng() % 448, '\0');
    for (auto& ch : g) ch = static_cast<char>(rng() | 0x80);
    return g;
}

// Offsets k in [lo, hi] (the file cut to its first k bytes), every `stride`-th plus both ends.
std::vector<std::size_t> cuts(std::size_t lo, std::size_t hi, std::size_t stride)
{
    std::vector<std::size_t> out;
    for (std::size_t k = lo; k <= hi; k += stride) out.push_back(k);
    if (out.empty() || out.back() != hi) out.push_back(hi);
    return out;
}

std::vector<MeshMutation> mesh_mutations()
{
    std::vector<MeshMutation> out;
    const auto add = [&](std::string ext, std::string bytes, std::string what) {
        out.push_back({std::move(ext), std::move(bytes), std::move(what)});
    };
    std::mt19937_64 rng(777);

    // Not numbers, or numbers that are not finite: each replaces one coordinate ("" drops it,
    // leaving a vertex of 2 coordinates).
    const std::vector<std::string> bad_coordinates{"nan",      "-nan",  "NaN",    "inf",   "-inf",
                                                   "Infinity", "1e400", "-1e400", "1e309", "1.0.0",
                                                   "",         "--1",   "1e",     "0x",    std::string("0\x01", 2)};
    // Bad indices for OFF / PLY (0-based, 4 vertices): out of range, negative, overflowing, not
    // integers.
    const std::vector<std::string> bad_indices{"4", "-1", "1000000000", "99999999999999999999", "1.5", "x", "0x1"};
    // Faces naming a vertex twice (with the count first), and faces whose count does not match.
    const Faces repeated{{"3", "0", "0", "1"}, {"3", "0", "1", "0"}, {"3", "2", "3", "3"}, {"4", "0", "1", "2", "1"}};

    // ---- OBJ ----
    {
        const std::string base = obj_text(kVertices, kObjFaces);
        // Cut anywhere before the first face's third index: no face, or a face of < 3 corners.
        const std::size_t first_face = base.find("f 1 2 3");
        for (std::size_t k : cuts(0, first_face + 6, 3)) add("obj", base.substr(0, k), "cut at " + std::to_string(k));
        // Cut inside the second face line before its third index: a face of < 3 corners.
        const std::size_t second_face = base.find("f 1 3 4");
        for (std::size_t k = second_face + 1; k <= second_face + 6; ++k)
            add("obj", base.substr(0, k), "cut at " + std::to_string(k));
        for (const auto& c : bad_coordinates)
            for (const auto& [vi, ci] : {std::pair{1, 1}, std::pair{3, 2}}) {
                Vertices v = kVertices;
                v[vi][ci] = c;
                add("obj", obj_text(v, kObjFaces), "coordinate " + c);
            }
        // 1-based with relative indices: 0, beyond the 4 vertices, relative beyond the start,
        // overflowing, not integers, malformed corners.
        for (const std::string i :
             {"0", "5", "-5", "1000000000", "99999999999999999999", "1.5", "x", "1/x", "1/2/3/4", "/1", "a/1"})
            for (int slot : {0, 2}) {
                Faces f = kObjFaces;
                f[1][slot] = i;
                add("obj", obj_text(kVertices, f), "index " + i);
            }
        // Repeated vertices, also through a relative index (-4 is vertex 1 after 4 vertices)
        // and in a polygon whose fan triangles would all be distinct.
        for (const Faces& f : {Faces{{"1", "1", "2"}, {"1", "3", "4"}}, Faces{{"1", "2", "3"}, {"1", "3", "1"}},
                               Faces{{"1", "2", "3"}, {"3", "4", "4"}}, Faces{{"1", "2", "3"}, {"1", "3", "-4"}},
                               Faces{{"1", "2", "3", "2"}}, Faces{{"1", "2", "3"}, {"4", "1", "4"}}})
            add("obj", obj_text(kVertices, f), "repeated vertex");
        // Faces of fewer than 3 corners.
        for (const Faces& f : {Faces{{"1", "2"}}, Faces{{"1", "2", "3"}, {"1"}}, Faces{{"1", "2", "3"}, {}}})
            add("obj", obj_text(kVertices, f), "short face");
        // Vertices with too few or too many values, statements with no triangle meaning.
        add("obj", obj_text({{"0", "0", "0"}, {"1", "0", "0"}, {"1", "1", "0 5 6 7 8 9"}, {"0", "1", "0"}}, kObjFaces),
            "9 values on a vertex line");
        for (const char* extra : {"curv 0 1 1 2\n", "surf 0 1 0 1 1 2\n", "bmat u 1 0\n", "cstype bezier\n"})
            add("obj", std::string(extra) + base, "unsupported statement");
        for (int k = 0; k < 8; ++k) add("obj", garbage(rng), "garbage");
        for (int k = 0; k < 3; ++k) add("obj", base + garbage(rng), "garbage after the faces");
    }

    // ---- OFF ----
    {
        const std::string base = off_text(kVertices, kFaces);
        // The header declares 2 faces: every cut before the last index leaves the file short.
        const std::size_t last_index = base.size() - 2;
        for (std::size_t k : cuts(0, last_index, 3)) add("off", base.substr(0, k), "cut at " + std::to_string(k));
        for (const auto& c : bad_coordinates)
            for (const auto& [vi, ci] : {std::pair{1, 1}, std::pair{3, 2}}) {
                Vertices v = kVertices;
                v[vi][ci] = c;
                add("off", off_text(v, kFaces), "coordinate " + c);
            }
        // Counts: negative, huge (1e9 vertices or faces that the file cannot hold), overflowing,
        // not integers, too many of them, and counts that do not match the lines (5 vertices:
        // one line short; 3 vertices: a vertex line read as a face of 0 corners; 3 faces: one
        // short; 1 or 0 faces: data after the last face).
        for (const char* counts : {"-4 2 0", "4 -2 0", "4 2 -1", "1000000000 2 0", "4 1000000000 0",
                                   "1000000000 1000000000 0", "99999999999999999999 2 0", "4.0 2 0", "x 2 0", "4",
                                   "4 2 0 0", "5 2 0", "3 2 0", "4 3 0", "4 1 0", "4 0 0"})
            add("off", off_text(kVertices, kFaces, counts), std::string("counts ") + counts);
        for (const char* keyword : {"OFX", "off", "OFF BINARY", "4OFF", "PLY"})
            add("off", off_text(kVertices, kFaces, "4 2 0", keyword), std::string("keyword ") + keyword);
        for (const auto& i : bad_indices)
            for (int slot : {1, 3}) {
                Faces f = kFaces;
                f[1][slot] = i;
                add("off", off_text(kVertices, f), "index " + i);
            }
        for (const auto& r : repeated) add("off", off_text(kVertices, {kFaces[0], r}), "repeated vertex");
        // A face whose count does not match its indices (extra values after the indices would
        // be colours, so only counts larger than the indices given, or below 3).
        for (const Faces& f :
             {Faces{{"4", "0", "2", "3"}}, Faces{{"2", "0", "2"}}, Faces{{"3", "0", "2"}}, Faces{{"0"}},
              Faces{{"5", "0", "1", "2", "3"}}, Faces{{"1000000000", "0", "1", "2"}}, Faces{{"-3", "0", "1", "2"}}})
            add("off", off_text(kVertices, {kFaces[0], f[0]}), "face count mismatch");
        for (int k = 0; k < 8; ++k) add("off", garbage(rng), "garbage");
        for (int k = 0; k < 3; ++k) add("off", base + garbage(rng), "garbage after the faces");
    }

    // ---- PLY ascii ----
    {
        const std::string base = ply_ascii(kVertices, kFaces);
        const std::size_t last_index = base.size() - 2;
        for (std::size_t k : cuts(0, last_index, 5)) add("ply", base.substr(0, k), "ascii cut at " + std::to_string(k));
        for (const auto& c : bad_coordinates)
            for (const auto& [vi, ci] : {std::pair{1, 1}, std::pair{3, 2}}) {
                Vertices v = kVertices;
                v[vi][ci] = c;
                add("ply", ply_ascii(v, kFaces), "ascii coordinate " + c);
            }
        for (const auto& i : bad_indices)
            for (int slot : {1, 3}) {
                Faces f = kFaces;
                f[1][slot] = i;
                add("ply", ply_ascii(kVertices, f), "ascii index " + i);
            }
        for (const auto& r : repeated) add("ply", ply_ascii(kVertices, {kFaces[0], r}), "ascii repeated vertex");
        // Counts larger than the indices given, smaller (values left over), below 3, negative.
        for (const Faces& f : {Faces{{"4", "0", "2", "3"}}, Faces{{"3", "0", "2", "3", "1"}}, Faces{{"2", "0", "2"}},
                               Faces{{"0"}}, Faces{{"255", "0", "1", "2"}}, Faces{{"-3", "0", "1", "2"}}})
            add("ply", ply_ascii(kVertices, {kFaces[0], f[0]}), "ascii face count mismatch");
        // Header counts: negative, 1e9 (more than the file holds), beyond 32-bit indices,
        // overflowing, not integers; off by one (5 vertices: a face line has 4 values for 3
        // properties; 3 vertices: a vertex line read as a face of 0 corners; 3 faces: one
        // short; 1 or 0 faces: data left over, or no face at all).
        for (const char* nv : {"-4", "1000000000", "4000000000", "99999999999999999999", "x", "5", "3"}) {
            PlyHeader h;
            h.vertices = nv;
            add("ply", ply_ascii(kVertices, kFaces, h), std::string("ascii vertex count ") + nv);
        }
        for (const char* nf : {"-2", "1000000000", "3", "1", "0"}) {
            PlyHeader h;
            h.faces = nf;
            add("ply", ply_ascii(kVertices, kFaces, h), std::string("ascii face count ") + nf);
        }
    }

    // ---- PLY header damage, both encodings ----
    for (bool binary : {false, true}) {
        const auto file = [&](const PlyHeader& h) {
            return binary ? ply_binary(kBinaryVertices, kBinaryFaces, h) : ply_ascii(kVertices, kFaces, h);
        };
        const std::string enc = binary ? "binary_little_endian 1.0" : "ascii 1.0";
        std::vector<PlyHeader> headers(12);
        for (auto& h : headers) h.format = enc;
        headers[0].magic = "plx";
        headers[1].magic = "PLY";
        headers[2].format = binary ? "binary_little_endian 2.0" : "ascii 2.0";
        headers[3].format = "binary_middle_endian 1.0";
        headers[4].vertex_props[2] = "property float128 z";
        headers[5].vertex_props.pop_back();  // no z
        headers[6].face_prop = "property list float int vertex_indices";
        headers[7].face_prop = "property list uchar float vertex_indices";
        headers[8].face_prop = "";  // a face element without indices
        headers[9].end = "end_headr";
        headers[10].vertex_props[0] = "property list uchar float x";
        headers[11].face_prop = "property list uchar int";  // no property name
        for (const auto& h : headers) add("ply", file(h), std::string(binary ? "binary" : "ascii") + " header");
    }

    // ---- PLY binary ----
    {
        const std::string base = ply_binary(kBinaryVertices, kBinaryFaces);
        // The data must be exactly what the header declares: every cut is short.
        const std::size_t header = base.find("end_header\n") + 11;
        for (std::size_t k : cuts(0, header - 1, 7))
            add("ply", base.substr(0, k), "binary cut at " + std::to_string(k));
        for (std::size_t k : cuts(header, base.size() - 1, 2))
            add("ply", base.substr(0, k), "binary cut at " + std::to_string(k));
        const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
        for (float bad : {nan, -nan, inf, -inf, std::numeric_limits<float>::signaling_NaN()})
            for (const auto& [vi, ci] : {std::pair{0, 0}, std::pair{2, 2}}) {
                BinaryVertices v = kBinaryVertices;
                v[vi][ci] = bad;
                add("ply", ply_binary(v, kBinaryFaces), "binary non-finite coordinate");
            }
        std::string ff = base;
        std::fill(ff.begin() + static_cast<std::ptrdiff_t>(header), ff.end(), '\xff');  // NaN coordinates
        add("ply", ff, "binary data all 0xff");
        for (std::int32_t i :
             {4, -1, 1000000000, std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::min()})
            for (int slot : {0, 2}) {
                auto f = kBinaryFaces;
                f[1].indices[slot] = i;
                add("ply", ply_binary(kBinaryVertices, f), "binary index " + std::to_string(i));
            }
        for (const auto& r : std::vector<std::vector<std::int32_t>>{{0, 0, 1}, {0, 1, 0}, {2, 3, 3}, {0, 1, 2, 1}}) {
            auto f = kBinaryFaces;
            f[1] = {static_cast<std::uint8_t>(r.size()), r};
            add("ply", ply_binary(kBinaryVertices, f), "binary repeated vertex");
        }
        // Counts below 3 (the indices then are read as the next face's bytes, but the face is
        // already rejected), and counts whose indices do not fit in the bytes left.
        for (std::uint8_t c : {0, 1, 2}) {
            auto f = kBinaryFaces;
            f[0].count = c;
            add("ply", ply_binary(kBinaryVertices, f), "binary first face count " + std::to_string(c));
        }
        for (std::uint8_t c : {4, 200, 255}) {
            auto f = kBinaryFaces;
            f[1].count = c;
            add("ply", ply_binary(kBinaryVertices, f), "binary last face count " + std::to_string(c));
        }
        // Header counts: negative, 1e9 and 4e9 vertices or faces the data cannot hold, 3 vertices
        // (the first face's count byte is then vertex 3's x = 0.0f: a face of 0 corners), 3 faces
        // (one short), 1 face (13 bytes left over), 0 faces.
        for (const char* nv : {"-4", "1000000000", "4000000000", "3"}) {
            PlyHeader h;
            h.vertices = nv;
            add("ply", ply_binary(kBinaryVertices, kBinaryFaces, h), std::string("binary vertex count ") + nv);
        }
        for (const char* nf : {"-2", "1000000000", "3", "1", "0"}) {
            PlyHeader h;
            h.faces = nf;
            add("ply", ply_binary(kBinaryVertices, kBinaryFaces, h), std::string("binary face count ") + nf);
        }
        // Little-endian data declared big-endian: index 1 reads as 16777216, out of range.
        {
            PlyHeader h;
            h.format = "binary_big_endian 1.0";
            add("ply", ply_binary(kBinaryVertices, kBinaryFaces, h), "binary wrong byte order");
        }
        for (int k = 0; k < 8; ++k) add("ply", garbage(rng), "garbage");
        for (int k = 0; k < 3; ++k) add("ply", base + garbage(rng), "garbage after the data");
        for (int k = 0; k < 3; ++k) add("ply", ply_ascii(kVertices, kFaces) + garbage(rng), "garbage after ascii data");
    }
    return out;
}

// Control: the unmutated files the mutations start from are valid meshes (exit 0), so each
// mutation, not the base, is what the binary rejects.
TEST(MutatedInput, BaseMeshesAreValid)
{
    test::TempDir dir;
    const std::vector<std::pair<std::string, std::string>> bases{{"obj", obj_text(kVertices, kObjFaces)},
                                                                 {"off", off_text(kVertices, kFaces)},
                                                                 {"ply", ply_ascii(kVertices, kFaces)},
                                                                 {"ply", ply_binary(kBinaryVertices, kBinaryFaces)}};
    for (std::size_t k = 0; k < bases.size(); ++k) {
        const auto mesh = dir.path / ("base" + std::to_string(k) + "." + bases[k].first);
        const auto out = dir.path / ("out" + std::to_string(k));
        test::write_text(mesh, bases[k].second);
        const auto r = test::run_process("timeout 20 " + bin() + " certify " + mesh.string() +
                                         " --thickness 0.01 --out " + out.string());
        EXPECT_EQ(r.exit_code, 0) << mesh << "\n" << r.output;
        EXPECT_TRUE(std::filesystem::exists(out / "certificate.json")) << mesh;
    }
}

TEST(MutatedInput, EveryMutatedMeshIsRejectedCleanly)
{
    const auto mutations = mesh_mutations();
    ASSERT_GE(mutations.size(), 200u);
    std::map<std::string, int> per_format;
    for (const auto& m : mutations) ++per_format[m.ext];
    EXPECT_GE(per_format["obj"], 50);
    EXPECT_GE(per_format["off"], 50);
    EXPECT_GE(per_format["ply"], 100);  // ascii and binary
    test::TempDir dir;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < mutations.size(); ++k) {
        const MeshMutation& m = mutations[k];
        const auto mesh = dir.path / ("m" + std::to_string(k) + "." + m.ext);
        const auto out = dir.path / ("out" + std::to_string(k));
        test::write_text(mesh, m.bytes);
        const auto r = test::run_process("timeout 20 " + bin() + " certify " + mesh.string() +
                                         " --thickness 0.01 --out " + out.string());
        ASSERT_EQ(r.exit_code, 2) << "mutation " << k << " (" << m.what << ", " << m.bytes.size() << " bytes):\n"
                                  << m.bytes.substr(0, 400) << "\n--- output:\n"
                                  << r.output;
        EXPECT_NE(r.output.find(mesh.string()), std::string::npos) << "mutation " << k << ": " << r.output;
        EXPECT_NE(r.output.find("error"), std::string::npos) << "mutation " << k << ": " << r.output;
        EXPECT_FALSE(std::filesystem::exists(out / "certificate.json")) << "mutation " << k;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    RecordProperty("mutations", static_cast<int>(mutations.size()));
    RecordProperty("milliseconds", static_cast<int>(seconds * 1000));
}

}  // namespace
}  // namespace fixdec
