#include "mesh_io_test_util.hpp"
#include "oracle/mesh_io/mesh.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace fixdec::oracle {
namespace {

using F = MeshFormat;

// Appends the bytes of a value in the chosen byte order.
template <class T>
void put(std::string& s, T value, bool big_endian)
{
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if (big_endian)
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    s.append(bytes, sizeof(T));
}

// A unit square split into two triangles, with an extra vertex property and an extra face
// property to skip, vertices as float or double.
std::string square_binary(bool big, bool doubles)
{
    std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\ncomment test\nelement vertex 4\nproperty " + (doubles ? "double" : "float") +
                    " x\nproperty " + (doubles ? "double" : "float") + " y\nproperty " +
                    (doubles ? "double" : "float") +
                    " z\nproperty uchar red\nelement face 2\nproperty list uchar int vertex_indices\n"
                    "property float quality\nend_header\n";
    const double xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.25}, {0, 1, 0}};
    for (const auto& v : xyz) {
        for (double c : v) {
            if (doubles)
                put<double>(s, c, big);
            else
                put<float>(s, static_cast<float>(c), big);
        }
        put<std::uint8_t>(s, 200, big);
    }
    for (const auto& f : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        put<std::uint8_t>(s, 3, big);
        for (int i : f) put<std::int32_t>(s, i, big);
        put<float>(s, 1.5f, big);
    }
    return s;
}

void expect_square(const Mesh& m)
{
    ASSERT_EQ(m.V.cols(), 4);
    ASSERT_EQ(m.F.size(), 2u);
    EXPECT_EQ(m.V(2, 2), 0.25);
    EXPECT_EQ(m.V(0, 1), 1.0);
    EXPECT_EQ(m.F[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(m.F[1], (Triangle{0, 2, 3}));
}

TEST(PlyReader, BinaryLittleEndianFloatAndDouble)
{
    expect_square(parse_mesh(square_binary(false, false), "t.ply", F::ply));
    expect_square(parse_mesh(square_binary(false, true), "t.ply", F::ply));
}

TEST(PlyReader, BinaryBigEndianFloatAndDouble)
{
    expect_square(parse_mesh(square_binary(true, false), "t.ply", F::ply));
    expect_square(parse_mesh(square_binary(true, true), "t.ply", F::ply));
}

TEST(PlyReader, Ascii)
{
    const std::string s = "ply\r\nformat ascii 1.0\r\nelement vertex 5\r\nproperty float x\r\nproperty float y\r\n"
                          "property float z\r\nproperty float nx\r\nelement face 1\r\n"
                          "property list uchar uint vertex_index\r\nelement edge 1\r\nproperty int vertex1\r\n"
                          "property int vertex2\r\nend_header\r\n"
                          "0 0 0 1\r\n1 0 0 1\r\n1 1 0.25 1\r\n0 1 0 1\r\n-1 0.5 0 1\r\n5 0 1 2 3 4\r\n0 1\r\n";
    const Mesh m = parse_mesh(s, "t.ply", F::ply);
    ASSERT_EQ(m.V.cols(), 5);
    ASSERT_EQ(m.F.size(), 3u);  // the pentagon's fan
    EXPECT_EQ(m.F[2], (Triangle{0, 3, 4}));
    EXPECT_EQ(m.V(2, 2), 0.25);
}

// int16 coordinates, uint16 list counts, uint8 indices; the second face as given.
std::string small_int_ply(std::array<int, 3> second_face)
{
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty int16 x\nproperty int16 y\n"
                    "property int16 z\nelement face 2\nproperty list uint16 uint8 vertex_indices\nend_header\n";
    for (int v : {0, 0, 0, 2, 0, 0, 0, 2, 0}) put<std::int16_t>(s, static_cast<std::int16_t>(v), false);
    put<std::uint16_t>(s, 3, false);
    for (int i : {0, 1, 2}) put<std::uint8_t>(s, static_cast<std::uint8_t>(i), false);
    put<std::uint16_t>(s, 3, false);
    for (int i : second_face) put<std::uint8_t>(s, static_cast<std::uint8_t>(i), false);
    return s;
}

TEST(PlyReader, OtherIntegerTypes)
{
    const Mesh m = parse_mesh(small_int_ply({2, 1, 0}), "t.ply", F::ply);
    EXPECT_EQ(m.V(0, 1), 2.0);
    ASSERT_EQ(m.F.size(), 2u);
    EXPECT_EQ(m.F[1], (Triangle{2, 1, 0}));
}

// A face naming a vertex twice is bad input: binary files name the face and the byte offset of
// the repeating index, ascii files its line and column.
TEST(PlyReader, FacesWithRepeatedVerticesAreRejected)
{
    const std::string s = small_int_ply({0, 0, 1});
    const std::size_t data = s.find("end_header\n") + 11;
    // 3 vertices of 3 int16, face 0 (2 + 3 bytes), face 1's count (2 bytes), its corner 0 (1 byte).
    const std::size_t corner1 = data + 9 * 2 + 5 + 2 + 1;
    EXPECT_PARSE_ERROR(s, "t.ply", F::ply,
                       "t.ply:byte " + std::to_string(corner1) +
                           ": face 1 names vertex 0 twice (corners 0 and 1, counting from 0)");

    std::string square = square_binary(true, false);
    const std::size_t header = square.find("end_header\n") + 11;
    const std::size_t slot = header + 4 * (3 * 4 + 1) + (1 + 3 * 4 + 4) + 1 + 2 * 4;  // face 1, corner 2
    const char two_be[4] = {0, 0, 0, 2};
    std::memcpy(square.data() + slot, two_be, 4);  // face 1 = (0, 2, 2)
    EXPECT_PARSE_ERROR(square, "t.ply", F::ply,
                       "t.ply:byte " + std::to_string(slot) + ": face 1 names vertex 2 twice (corners 1 and 2");

    const std::string h =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n";
    EXPECT_PARSE_ERROR(h + "3 0 2 2\n", "t.ply", F::ply, "t.ply:14:7: face 0 names vertex 2 twice (corners 1 and 2");
    EXPECT_PARSE_ERROR(h + "4 3 1 2 3\n", "t.ply", F::ply, "t.ply:14:9: face 0 names vertex 3 twice (corners 0 and 3");
    // Distinct indices on collinear points: zero area, accepted.
    const Mesh m = parse_mesh("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                              "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                              "0 0 0\n1 1 1\n2 2 2\n3 0 1 2\n",
                              "t.ply", F::ply);
    EXPECT_EQ(m.F.size(), 1u);
}

TEST(PlyReader, HeaderErrors)
{
    EXPECT_PARSE_ERROR("plx\n", "t.ply", F::ply, "t.ply:1:1: not a PLY file");
    EXPECT_PARSE_ERROR("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "t.ply", F::ply,
                       "t.ply:5:1: truncated header");
    EXPECT_PARSE_ERROR("ply\nformat binary_middle_endian 1.0\nend_header\n", "t.ply", F::ply,
                       "t.ply:2:8: unknown PLY format");
    EXPECT_PARSE_ERROR("ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\nend_header\n", "t.ply", F::ply,
                       "t.ply:4:10: unknown property type");
    EXPECT_PARSE_ERROR("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nelement face 1\n"
                       "property list uchar int vertex_indices\nend_header\n",
                       "t.ply", F::ply, "t.ply:3:16: the vertex element has no property 'z'");
    EXPECT_PARSE_ERROR("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list float int vertex_indices\nend_header\n",
                       "t.ply", F::ply, "t.ply:8:15: list count type must be an integer type");
    EXPECT_PARSE_ERROR("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "end_header\n0 0 0\n1 0 0\n0 1 0\n",
                       "t.ply", F::ply, "t.ply:7:1: no faces found");
    EXPECT_PARSE_ERROR("ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "t.ply", F::ply,
                       "t.ply:3:16: count must not be negative");
}

TEST(PlyReader, AsciiDataErrors)
{
    const std::string h =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    EXPECT_PARSE_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "t.ply", F::ply,
                       "t.ply:13:7: vertex index 3 is out of range");
    EXPECT_PARSE_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "t.ply", F::ply,
                       "t.ply:13:5: vertex index -1 is out of range");
    EXPECT_PARSE_ERROR(h + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "t.ply", F::ply, "t.ply:11:3: coordinate is not finite");
    EXPECT_PARSE_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n", "t.ply", F::ply,
                       "t.ply:13:1: truncated file: expected face 0 of 1");
    EXPECT_PARSE_ERROR(h + "0 0 0\n1 0 0\n0 1\n3 0 1 2\n", "t.ply", F::ply, "t.ply:12:4: missing a property value");
    EXPECT_PARSE_ERROR(h + "0 0 0 7\n1 0 0\n0 1 0\n3 0 1 2\n", "t.ply", F::ply,
                       "t.ply:10:7: more values than the header");
    EXPECT_PARSE_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "t.ply", F::ply,
                       "t.ply:13:1: a face needs at least 3 vertices");
    EXPECT_PARSE_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n9 9 9\n", "t.ply", F::ply,
                       "t.ply:14:1: unexpected data after");
}

TEST(PlyReader, HugeDeclaredCountsAreRejectedBeforeAllocating)
{
    EXPECT_PARSE_ERROR("ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty double x\n"
                       "property double y\nproperty double z\nelement face 1\nproperty list uchar int vertex_indices\n"
                       "end_header\n\x01\x02",
                       "t.ply", F::ply, "t.ply:3:16: declares 4000000000 vertex elements");
    EXPECT_PARSE_ERROR(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 900000000000\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n",
        "t.ply", F::ply, "t.ply:7:14: declares 900000000000 face elements");
}

TEST(PlyReader, BinaryDataErrorsGiveTheByteOffset)
{
    const std::string good = square_binary(false, false);
    const std::size_t header = good.find("end_header\n") + 11;
    const std::size_t vertex_size = 3 * 4 + 1;
    const std::size_t face_size = 1 + 3 * 4 + 4;

    // Truncated in the middle of the second face (its count byte, then 4 of 12 index bytes remain).
    const std::string truncated = good.substr(0, header + 4 * vertex_size + face_size + 5);
    EXPECT_PARSE_ERROR(truncated, "t.ply", F::ply,
                       "t.ply:byte " + std::to_string(header + 4 * vertex_size + face_size) + ": truncated file");

    // An index of 7 in the first face's second slot.
    std::string bad_index = good;
    const std::size_t slot = header + 4 * vertex_size + 1 + 4;
    const std::int32_t seven = 7;
    std::memcpy(bad_index.data() + slot, &seven, 4);
    EXPECT_PARSE_ERROR(bad_index, "t.ply", F::ply,
                       "t.ply:byte " + std::to_string(slot) + ": vertex index 7 is out of range");

    // A NaN coordinate (vertex 1, y).
    std::string nan_coord = good;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::size_t at = header + vertex_size + 4;
    std::memcpy(nan_coord.data() + at, &nan, 4);
    EXPECT_PARSE_ERROR(nan_coord, "t.ply", F::ply,
                       "t.ply:byte " + std::to_string(at) + ": vertex 1 has a coordinate that is not finite");

    // A face with 2 vertices.
    std::string two = good;
    two[header + 4 * vertex_size] = 2;
    EXPECT_PARSE_ERROR(two, "t.ply", F::ply,
                       "t.ply:byte " + std::to_string(header + 4 * vertex_size) + ": face 0 has 2 vertices");

    // A huge list count that the remaining bytes cannot hold.
    std::string huge = good;
    huge[header + 4 * vertex_size] = static_cast<char>(250);
    EXPECT_PARSE_ERROR(huge, "t.ply", F::ply,
                       "t.ply:byte " + std::to_string(header + 4 * vertex_size) + ": truncated file: list of 250");

    EXPECT_PARSE_ERROR(good + "xx", "t.ply", F::ply,
                       "t.ply:byte " + std::to_string(good.size()) + ": 2 unexpected bytes");
}

}  // namespace
}  // namespace fixdec::oracle
