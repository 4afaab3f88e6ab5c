#include "oracle/certify.hpp"

#include "oracle/mesh_io/mesh.hpp"
#include "oracle/sha256.hpp"
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>

namespace fixdec::oracle {
namespace {

std::filesystem::path data(const std::string& rel) { return test::data_dir() / rel; }

TEST(Certify, ParseThickness)
{
    EXPECT_EQ(parse_thickness("0.01"), 0.01);
    EXPECT_EQ(parse_thickness("0"), 0.0);
    EXPECT_EQ(parse_thickness("1e-3"), 1e-3);
    for (const char* bad : {"", "abc", "-1", "nan", "inf", "-inf", "0.1x", " 0.1"})
        EXPECT_THROW(parse_thickness(bad), InputError) << bad;
}

// Zero-area triangles with distinct indices (collinear, coincident points) are reported as
// degenerate, not violations; a face naming a vertex twice is bad input before any result.
TEST(Certify, ZeroAreaTrianglesAreDegenerateAndRepeatedIndicesAreRejected)
{
    test::TempDir dir;
    const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"   // a proper triangle
                                 "v 5 5 5\nv 6 5 5\nv 7 5 5\n"   // collinear, far away
                                 "v 9 9 9\nv 9 9 9\nv 9 9 9\n";  // one point three times
    const auto good = dir.path / "zero_area.obj";
    test::write_text(good, vertices + "f 1 2 3\nf 4 5 6\nf 7 8 9\n");
    CertifyOptions o;
    o.meshes = {good};
    o.thickness = 0.01;
    const CertifyResult r = certify(o);
    EXPECT_FALSE(r.violations);
    const auto& f = r.certificate["frames"][0];
    EXPECT_EQ(f["triangles"], 3);
    EXPECT_EQ(f["degenerate_triangles"], 2);
    EXPECT_EQ(f["degenerate_triangle_ids"], (std::vector<int>{1, 2}));
    EXPECT_EQ(f["intersecting_pairs"], 0);

    const auto bad = dir.path / "repeated.obj";
    test::write_text(bad, vertices + "f 1 2 3\nf 4 5 4\n");
    o.meshes = {bad};
    try {
        certify(o);
        ADD_FAILURE() << "a face with a repeated vertex was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ":11:7: face 1 names vertex 4 twice", 0), 0u) << e.what();
    }
}

TEST(CertifyData, CleanMesh)
{
    FIXDEC_REQUIRE_DATA();
    CertifyOptions o;
    o.meshes = {data("ipc_toolkit_tests_data/two-cubes-close.ply")};
    o.thickness = 1e-3;
    const CertifyResult r = certify(o);
    EXPECT_FALSE(r.violations);
    const auto& c = r.certificate;
    EXPECT_EQ(c["verdict"], "clean");
    EXPECT_EQ(c["version"], FIXDEC_VERSION);
    EXPECT_EQ(c["thickness"].get<double>(), 1e-3);
    ASSERT_EQ(c["frames"].size(), 1u);
    const auto& f = c["frames"][0];
    const Mesh m = read_mesh(o.meshes[0]);
    EXPECT_EQ(f["sha256"], sha256_hex(read_file_bytes(o.meshes[0])));
    EXPECT_EQ(f["triangles"].get<std::size_t>(), m.F.size());
    EXPECT_EQ(f["intersecting_pairs"], 0);
    EXPECT_TRUE(f["pairs"].empty());
    EXPECT_FALSE(c.contains("crossings"));  // a single frame has no steps
}

TEST(CertifyData, IntersectingMeshAndCrossChecks)
{
    FIXDEC_REQUIRE_DATA();
    CertifyOptions o;
    o.meshes = {data("ipc_toolkit_tests_data/two-cubes-intersecting.ply")};
    o.thickness = 1e-3;
    o.oracles = {"fcl", "libccd", "contacts", "cgal"};
    const CertifyResult r = certify(o);
    EXPECT_TRUE(r.violations);
    const auto& c = r.certificate;
    EXPECT_EQ(c["verdict"], "violations");
    const auto& f = c["frames"][0];
    EXPECT_EQ(f["intersecting_pairs"], 96);  // DERIVED regression baseline (README)
    // The file's SHA-256 as computed independently by coreutils' sha256sum.
    EXPECT_EQ(f["sha256"], "8962324347da65e9f0b529786cbf096d3ab4a48212ac66b6fb50c60cd26ed976");
    EXPECT_EQ(f["pairs"].size(), 96u);
    const auto& b = f["by_adjacency"];
    EXPECT_EQ(b["disjoint"].get<int>() + b["shared_vertex"].get<int>() + b["shared_edge"].get<int>(), 96);
    for (const auto& p : f["pairs"]) EXPECT_LT(p[0].get<int>(), p[1].get<int>());
    EXPECT_TRUE(f["cross_checks"].contains("fcl"));
    EXPECT_TRUE(f["cross_checks"].contains("libccd"));
    EXPECT_TRUE(f.contains("contacts"));
    EXPECT_EQ(c["oracles"], (std::vector<std::string>{"cgal", "proximity", "fcl", "libccd", "contacts"}));
}

TEST(CertifyData, SequenceWithCrossings)
{
    FIXDEC_REQUIRE_DATA();
    // EXTERNAL (ipc-toolkit test_ccd.py): the step from two-cubes-close to two-cubes-intersecting
    // is not collision-free.
    CertifyOptions o;
    o.meshes = {data("ipc_toolkit_tests_data/two-cubes-close.ply"),
                data("ipc_toolkit_tests_data/two-cubes-intersecting.ply")};
    o.thickness = 1e-3;
    const CertifyResult r = certify(o);
    EXPECT_TRUE(r.violations);
    const auto& c = r.certificate;
    ASSERT_TRUE(c.contains("crossings"));
    EXPECT_GT(c["crossings"].size(), 0u);
    for (const auto& x : c["crossings"]) {
        EXPECT_EQ(x["from"], 0);
        EXPECT_EQ(x["to"], 1);
        EXPECT_GE(x["t"].get<double>(), 0.0);
        EXPECT_LE(x["t"].get<double>(), 1.0);
        EXPECT_TRUE(x["kind"] == "vertex_face" || x["kind"] == "edge_edge");
    }
    EXPECT_EQ(c["violations"]["crossings"].get<std::size_t>(), c["crossings"].size());
    EXPECT_EQ(c["frames"].size(), 2u);
}

TEST(CertifyData, BadInputs)
{
    FIXDEC_REQUIRE_DATA();
    CertifyOptions o;
    o.thickness = 1e-3;
    o.meshes = {data("ipc_toolkit_tests_data/cube.ply"), data("ipc_toolkit_tests_data/two-cubes-close.ply")};
    EXPECT_THROW(certify(o), InputError);  // topology differs
    o.meshes = {data("no-such-file.obj")};
    EXPECT_THROW(certify(o), InputError);
    o.meshes = {data("ipc_toolkit_tests_data/cube.ply")};
    o.oracles = {"nope"};
    EXPECT_THROW(certify(o), InputError);
    o.oracles = {};
    o.thickness = -1;
    EXPECT_THROW(certify(o), InputError);
    o.meshes = {};
    o.thickness = 1;
    EXPECT_THROW(certify(o), InputError);
}

}  // namespace
}  // namespace fixdec::oracle
