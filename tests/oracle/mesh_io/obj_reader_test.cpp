#include "mesh_io_test_util.hpp"
#include "oracle/mesh_io/mesh.hpp"

#include <gtest/gtest.h>

namespace fixdec::oracle {
namespace {

using F = MeshFormat;

TEST(ObjReader, ReadsVerticesAndTriangles)
{
    const Mesh m = parse_mesh("# a triangle\nv 0 0 0\nv 1 0 0\nv 0 1 0.5\nf 1 2 3\n", "t.obj", F::obj);
    ASSERT_EQ(m.V.cols(), 3);
    ASSERT_EQ(m.F.size(), 1u);
    EXPECT_EQ(m.F[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(m.V(2, 2), 0.5);
}

TEST(ObjReader, CornerFormsWithTextureAndNormalReferences)
{
    const Mesh m = parse_mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n"
                              "f 1/1 2/1 3/1\nf 2//1 4//1 3//1\nf 1/1/1 2/1/1 4/1/1\n",
                              "t.obj", F::obj);
    ASSERT_EQ(m.F.size(), 3u);
    EXPECT_EQ(m.F[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(m.F[1], (Triangle{1, 3, 2}));
    EXPECT_EQ(m.F[2], (Triangle{0, 1, 3}));
}

TEST(ObjReader, NegativeIndicesCountBackFromTheLastVertex)
{
    const Mesh m = parse_mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -1 -2\n", "t.obj", F::obj);
    ASSERT_EQ(m.F.size(), 2u);
    EXPECT_EQ(m.F[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(m.F[1], (Triangle{0, 3, 2}));
}

TEST(ObjReader, PolygonsAreFanTriangulated)
{
    const Mesh m = parse_mesh("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4 5\n", "t.obj", F::obj);
    ASSERT_EQ(m.F.size(), 3u);
    EXPECT_EQ(m.F[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(m.F[1], (Triangle{0, 2, 3}));
    EXPECT_EQ(m.F[2], (Triangle{0, 3, 4}));
}

TEST(ObjReader, CrLfAndIgnoredStatements)
{
    const Mesh m = parse_mesh("mtllib a.mtl\r\no thing\r\ng g1\r\ns off\r\nusemtl m\r\nv 0 0 0 1\r\n"
                              "v 1 0 0 0.5 0.5 0.5\r\nv 0 1 0\r\nl 1 2\r\nf 1 2 3\r\n",
                              "t.obj", F::obj);
    EXPECT_EQ(m.V.cols(), 3);
    EXPECT_EQ(m.F.size(), 1u);
}

TEST(ObjReader, TinyCoordinatesUnderflowToTheNearestDouble)
{
    const Mesh m = parse_mesh("v 0 0 1e-310\nv 1 0 -1e-400\nv +0.5 1 0\nf 1 2 3\n", "t.obj", F::obj);
    EXPECT_EQ(m.V(2, 0), 1e-310);
    EXPECT_EQ(m.V(2, 1), 0.0);
    EXPECT_EQ(m.V(0, 2), 0.5);
}

// A face naming a vertex twice is bad input, reported at the repeating corner; zero-area faces
// with distinct indices (collinear or coincident points) are kept for certify to report.
TEST(ObjReader, FacesWithRepeatedVerticesAreRejected)
{
    const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_PARSE_ERROR(v3 + "f 1 1 2\nf 1 2 3\n", "t.obj", F::obj,
                       "t.obj:4:5: face 0 names vertex 1 twice (corners 0 and 1, counting from 0)");
    EXPECT_PARSE_ERROR(v3 + "f 1 2 3\nf 2 3 2\n", "t.obj", F::obj,
                       "t.obj:5:7: face 1 names vertex 2 twice (corners 0 and 2");
    // A relative index naming the same vertex as an absolute one.
    EXPECT_PARSE_ERROR(v3 + "f 3 -1 2\n", "t.obj", F::obj, "t.obj:4:5: face 0 names vertex 3 twice (corners 0 and 1");
    EXPECT_PARSE_ERROR(v3 + "f 1/1 2/1 1/1\n", "t.obj", F::obj, "t.obj:4:11: face 0 names vertex 1 twice");
    // Polygons: the first corner that repeats an earlier one is reported, even when its fan
    // triangles would all have distinct indices (1 2 3 2 fans into (1 2 3), (1 3 2)).
    const std::string v5 = v3 + "v 1 1 0\nv -1 0 0\n";
    EXPECT_PARSE_ERROR(v5 + "f 1 2 3 2\n", "t.obj", F::obj, "t.obj:6:9: face 0 names vertex 2 twice (corners 1 and 3");
    EXPECT_PARSE_ERROR(v5 + "f 4 5 1 2 5 4\n", "t.obj", F::obj,
                       "t.obj:6:11: face 0 names vertex 5 twice (corners 1 and 4");
    EXPECT_PARSE_ERROR(v5 + "f 1 2 3 4 5 1\n", "t.obj", F::obj,
                       "t.obj:6:13: face 0 names vertex 1 twice (corners 0 and 5");
}

TEST(ObjReader, ZeroAreaFacesWithDistinctVerticesAreKept)
{
    const Mesh collinear = parse_mesh("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "t.obj", F::obj);
    EXPECT_EQ(collinear.F.size(), 1u);
    const Mesh coincident = parse_mesh("v 0 0 0\nv 0 0 0\nv 0 0 0\nv 1 1 1\nf 1 2 3 4\n", "t.obj", F::obj);
    EXPECT_EQ(coincident.F.size(), 2u);
    EXPECT_EQ(coincident.F[1], (Triangle{0, 2, 3}));
}

TEST(ObjReader, ForwardReferencesResolveAtTheEnd)
{
    const Mesh m = parse_mesh("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "t.obj", F::obj);
    EXPECT_EQ(m.F.size(), 1u);
}

TEST(ObjReader, Errors)
{
    EXPECT_PARSE_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "t.obj", F::obj,
                       "t.obj:4:7: vertex index 4 is out of range");
    EXPECT_PARSE_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "t.obj", F::obj, "t.obj:4:7: relative vertex index -4");
    EXPECT_PARSE_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "t.obj", F::obj, "t.obj:4:3: vertex index 0 is invalid");
    EXPECT_PARSE_ERROR("v 0 0 0\nv 1 nan 0\n", "t.obj", F::obj, "t.obj:2:5: coordinate is not finite");
    EXPECT_PARSE_ERROR("v 0 0 inf\n", "t.obj", F::obj, "t.obj:1:7: coordinate is not finite");
    EXPECT_PARSE_ERROR("v 0 0 1e999\n", "t.obj", F::obj, "t.obj:1:7: number '1e999' overflows");
    EXPECT_PARSE_ERROR("v 0 0\n", "t.obj", F::obj, "t.obj:1:6: a vertex needs 3 coordinates");
    EXPECT_PARSE_ERROR("v 0 0 x\n", "t.obj", F::obj, "t.obj:1:7: expected a number");
    EXPECT_PARSE_ERROR("v 0 0 0\nv 1 0 0\nf 1 2\n", "t.obj", F::obj, "t.obj:3:1: a face needs at least 3 vertices");
    EXPECT_PARSE_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/x\n", "t.obj", F::obj, "t.obj:4:7: malformed face corner");
    EXPECT_PARSE_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 a\n", "t.obj", F::obj, "t.obj:4:7: expected an integer");
    EXPECT_PARSE_ERROR("v 0 0 0\ncurv 0 1 1 2\n", "t.obj", F::obj, "t.obj:2:1: unsupported OBJ statement 'curv'");
    EXPECT_PARSE_ERROR("v 0 0 0\nv 1 0 0\n", "t.obj", F::obj, "t.obj:3:1: no faces found");
    EXPECT_PARSE_ERROR("", "t.obj", F::obj, "t.obj:1:1: no faces found");
    // A forward reference past the end is reported where it was written.
    EXPECT_PARSE_ERROR("f 1 2 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "t.obj", F::obj,
                       "t.obj:1:7: vertex index 9 is out of range");
    // A truncated last line (no newline, half a number) is still located.
    EXPECT_PARSE_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1 1e", "t.obj", F::obj, "t.obj:5:5: expected a number");
}

// A binary blob read as OBJ: the message names the place and shows the token escaped and cut, not
// the raw bytes (a megabyte without a blank used to be copied whole into the message).
TEST(ObjReader, BinaryGarbageGivesAShortPrintableMessage)
{
    std::string blob = "v 0 0 ";
    for (int k = 0; k < 1 << 20; ++k) blob += static_cast<char>(0x80 + (k * 37) % 0x7F);
    blob += "\n";
    const std::string msg = test::parse_error(blob, "t.obj", F::obj);
    EXPECT_TRUE(test::starts_with(msg, "t.obj:1:7: expected a number, found '\\x80\\xa5")) << msg.substr(0, 200);
    EXPECT_NE(msg.find("... (1048576 bytes)"), std::string::npos) << msg.substr(0, 200);
    EXPECT_LT(msg.size(), 250u);
    for (const char c : msg)
        EXPECT_TRUE(c >= 0x20 && c < 0x7F) << "byte " << static_cast<int>(static_cast<unsigned char>(c));
    // Control characters and the backslash itself are escaped too; short tokens are shown whole.
    EXPECT_PARSE_ERROR(std::string("v 0 0 a\x01\\b\n"), "t.obj", F::obj,
                       "t.obj:1:7: expected a number, found 'a\\x01\\x5cb'");
    EXPECT_PARSE_ERROR(std::string("v 0 0 0\n\x7f\xff 1\n"), "t.obj", F::obj,
                       "t.obj:2:1: unsupported OBJ statement '\\x7f\\xff'");
}

}  // namespace
}  // namespace fixdec::oracle
