// Reading the external data files (shared/data) by path, in every format.
#include "oracle/mesh_io/mesh.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

namespace fixdec::oracle {
namespace {

TEST(ReadMesh, FormatFromExtension)
{
    EXPECT_EQ(mesh_format_from_path("a/b.OBJ"), MeshFormat::obj);
    EXPECT_EQ(mesh_format_from_path("b.ply"), MeshFormat::ply);
    EXPECT_EQ(mesh_format_from_path("b.Off"), MeshFormat::off);
    EXPECT_THROW(mesh_format_from_path("b.stl"), InputError);
    EXPECT_THROW(mesh_format_from_path("b"), InputError);
}

TEST(ReadMesh, MissingFileAndDirectoryAreInputErrors)
{
    EXPECT_THROW(read_mesh("/nonexistent/fixdec/x.obj"), InputError);
    EXPECT_THROW(read_file_bytes("/"), InputError);
}

TEST(ReadMesh, ExternalFilesInEveryFormat)
{
    FIXDEC_REQUIRE_DATA();
    const auto d = test::data_dir();
    // Counts stated by the data README (EXTERNAL file descriptions) or by the file headers.
    const Mesh cube_obj = read_mesh(d / "ipc_toolkit_tests_data/cube.obj");
    const Mesh cube_ply = read_mesh(d / "ipc_toolkit_tests_data/cube.ply");
    EXPECT_EQ(cube_obj.V.cols(), 8);
    EXPECT_EQ(cube_obj.F.size(), 12u);
    EXPECT_EQ(cube_ply.V.cols(), 8);
    EXPECT_EQ(cube_ply.F.size(), 12u);
    // The OBJ and the binary PLY of the same cube hold the same coordinates.
    EXPECT_EQ(cube_obj.V, cube_ply.V);

    const Mesh t0 = read_mesh(d / "ipc_toolkit_tests_data/thick-cloth/t0.ply");
    EXPECT_EQ(t0.V.cols(), 233);
    EXPECT_EQ(t0.F.size(), 404u);

    const Mesh knight = read_mesh(d / "libigl_tests_data/decimated-knight.obj");
    EXPECT_EQ(knight.F.size(), 1000u);

    const Mesh fold = read_mesh(d / "libigl_tests_data/cube_with_fold.ply");
    EXPECT_EQ(fold.V.cols(), 26);
    EXPECT_EQ(fold.F.size(), 48u);
    const Mesh boxes = read_mesh(d / "libigl_tests_data/two-boxes-bad-self-union.ply");
    EXPECT_EQ(boxes.V.cols(), 486);
    EXPECT_EQ(boxes.F.size(), 708u);

    const Mesh overlap = read_mesh(d / "cgal_pmp_test_data/overlapping_triangles.off");
    EXPECT_EQ(overlap.V.cols(), 4);
    EXPECT_EQ(overlap.F.size(), 2u);
    const Mesh degenerate = read_mesh(d / "cgal_pmp_test_data/degtri_single.off");
    EXPECT_EQ(degenerate.F.size(), 1u);

    const Mesh square = read_mesh(d / "codim_ipc_cloth/square21.obj");
    EXPECT_EQ(square.V.cols(), 441);
    EXPECT_EQ(square.F.size(), 800u);
    const Mesh card = read_mesh(d / "codim_ipc_cloth/card15x7.obj");
    EXPECT_EQ(card.V.cols(), 105);
    EXPECT_EQ(card.F.size(), 168u);
    const Mesh skirt = read_mesh(d / "codim_ipc_cloth/skirt16x64.obj");
    EXPECT_EQ(skirt.V.cols(), 1024);
    EXPECT_EQ(skirt.F.size(), 1920u);
}

}  // namespace
}  // namespace fixdec::oracle
