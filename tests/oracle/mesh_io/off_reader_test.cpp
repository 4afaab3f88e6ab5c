#include "mesh_io_test_util.hpp"
#include "oracle/mesh_io/mesh.hpp"

#include <gtest/gtest.h>

namespace fixdec::oracle {
namespace {

using F = MeshFormat;

TEST(OffReader, ReadsCommentsPolygonsAndColours)
{
    const Mesh m = parse_mesh("OFF\n# comment\n5 2 0\n\n0 0 0\n1 0 0\n1 1 0.5 # tail comment\n0 1 0\n-1 0.5 0\n"
                              "3 0 1 2\n4 0 2 3 4 255 0 0\n",
                              "t.off", F::off);
    ASSERT_EQ(m.V.cols(), 5);
    ASSERT_EQ(m.F.size(), 3u);
    EXPECT_EQ(m.F[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(m.F[1], (Triangle{0, 2, 3}));
    EXPECT_EQ(m.F[2], (Triangle{0, 3, 4}));
    EXPECT_EQ(m.V(2, 2), 0.5);
}

TEST(OffReader, CountsOnTheHeaderLineAndColourVertices)
{
    const Mesh m =
        parse_mesh("COFF 3 1\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n", "t.off", F::off);
    EXPECT_EQ(m.F.size(), 1u);
    EXPECT_EQ(m.V(1, 2), 1.0);
}

TEST(OffReader, RepeatedVertexFaceIsRejectedAndZeroAreaFaceKept)
{
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n2 0 0\n1 0 0\n3 0 1 1\n", "t.off", F::off,
                       "t.off:6:7: face 0 names vertex 1 twice (corners 1 and 2, counting from 0)");
    EXPECT_PARSE_ERROR("OFF\n4 2 0\n0 0 0\n2 0 0\n1 0 0\n0 1 0\n3 0 1 2\n4 3 0 2 0 255 0 0\n", "t.off", F::off,
                       "t.off:8:9: face 1 names vertex 0 twice (corners 1 and 3");
    // The same points with distinct indices: collinear, zero area, accepted.
    const Mesh m = parse_mesh("OFF\n3 1 0\n0 0 0\n2 0 0\n1 0 0\n3 0 1 2\n", "t.off", F::off);
    ASSERT_EQ(m.F.size(), 1u);
    EXPECT_EQ(m.F[0], (Triangle{0, 1, 2}));
}

TEST(OffReader, Errors)
{
    EXPECT_PARSE_ERROR("", "t.off", F::off, "t.off:1:1: empty file");
    EXPECT_PARSE_ERROR("PLY\n", "t.off", F::off, "t.off:1:1: expected the header 'OFF'");
    EXPECT_PARSE_ERROR("OFF BINARY\n", "t.off", F::off, "t.off:1:5: binary OFF is not supported");
    EXPECT_PARSE_ERROR("OFF\n", "t.off", F::off, "t.off:2:1: truncated file: missing the vertex and face counts");
    EXPECT_PARSE_ERROR("OFF\n3\n", "t.off", F::off, "t.off:2:1: expected '#vertices #faces [#edges]'");
    EXPECT_PARSE_ERROR("OFF\n3 -1 0\n", "t.off", F::off, "t.off:2:3: count must not be negative");
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "t.off", F::off,
                       "t.off:6:7: vertex index 3 is out of range");
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "t.off", F::off,
                       "t.off:6:5: vertex index -1 is out of range");
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n1 0 -nan\n0 1 0\n3 0 1 2\n", "t.off", F::off,
                       "t.off:4:5: coordinate is not finite");
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "t.off", F::off,
                       "t.off:4:4: a vertex needs 3 coordinates");
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n", "t.off", F::off,
                       "t.off:5:1: truncated file: expected vertex 2 of 3");
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", "t.off", F::off,
                       "t.off:6:1: truncated file: expected face 0 of 1");
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "t.off", F::off,
                       "t.off:6:8: face declares 4 vertices, found 3");
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "t.off", F::off,
                       "t.off:6:1: a face needs at least 3 vertices");
    EXPECT_PARSE_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "t.off", F::off,
                       "t.off:7:1: unexpected data after the last face");
    EXPECT_PARSE_ERROR("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "t.off", F::off, "t.off:6:1: no faces found");
    // Never allocate for a declared count the file cannot hold.
    EXPECT_PARSE_ERROR("OFF\n2000000000 1 0\n0 0 0\n", "t.off", F::off, "t.off:2:1: declares 2000000000 vertices");
    EXPECT_PARSE_ERROR("OFF\n3 3000000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off", F::off,
                       "t.off:2:3: declares 3000000000000 faces");
}

}  // namespace
}  // namespace fixdec::oracle
