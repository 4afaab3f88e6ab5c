// `fixdec certify` end to end through the built binary: exit codes 0 / 1 / 2, the certificate's
// structure, and nothing written on bad input.
#include "support/data_dir.hpp"
#include "support/run_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fixdec {
namespace {

using test::run_process;

std::string bin() { return test::fixdec_binary().string(); }
std::string data(const std::string& rel) { return (test::data_dir() / rel).string(); }

nlohmann::json certificate(const test::TempDir& dir)
{
    return nlohmann::json::parse(test::read_text(dir.path / "certificate.json"));
}

TEST(CertifyCommand, CleanMeshExitsZero)
{
    FIXDEC_REQUIRE_DATA();
    test::TempDir dir;
    const auto r = run_process(bin() + " certify " + data("ipc_toolkit_tests_data/two-cubes-close.ply") +
                               " --thickness 0.001 --out " + dir.path.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto c = certificate(dir);
    EXPECT_EQ(c["version"], FIXDEC_VERSION);
    EXPECT_EQ(c["verdict"], "clean");
    EXPECT_EQ(c["thickness"].get<double>(), 0.001);
    ASSERT_EQ(c["frames"].size(), 1u);
    const auto& f = c["frames"][0];
    for (const char* key : {"file", "sha256", "triangles", "degenerate_triangles", "intersecting_pairs", "by_adjacency",
                            "proximity_pairs", "pairs"})
        EXPECT_TRUE(f.contains(key)) << key;
    for (const char* key : {"disjoint", "shared_vertex", "shared_edge"})
        EXPECT_TRUE(f["by_adjacency"].contains(key)) << key;
    EXPECT_EQ(f["sha256"].get<std::string>().size(), 64u);
    EXPECT_EQ(f["intersecting_pairs"], 0);
    EXPECT_NE(r.output.find("clean"), std::string::npos);
}

TEST(CertifyCommand, IntersectingMeshExitsOne)
{
    FIXDEC_REQUIRE_DATA();
    test::TempDir dir;
    const auto r = run_process(bin() + " certify " + data("ipc_toolkit_tests_data/two-cubes-intersecting.obj") +
                               " --thickness 0.001 --oracle fcl --oracle libccd --out " + dir.path.string());
    ASSERT_EQ(r.exit_code, 1) << r.output;
    const auto c = certificate(dir);
    EXPECT_EQ(c["verdict"], "violations");
    const auto& f = c["frames"][0];
    EXPECT_GT(f["intersecting_pairs"].get<int>(), 0);  // EXTERNAL: has_intersections == true
    EXPECT_EQ(f["pairs"].size(), f["intersecting_pairs"].get<std::size_t>());
    EXPECT_TRUE(f["cross_checks"].contains("fcl"));
    EXPECT_TRUE(f["cross_checks"].contains("libccd"));
}

TEST(CertifyCommand, SequenceReportsCrossingsAndExitsOne)
{
    FIXDEC_REQUIRE_DATA();
    test::TempDir dir;
    // EXTERNAL: the close -> intersecting step of ipc-toolkit's test is not collision-free.
    const auto r = run_process(bin() + " certify " + data("ipc_toolkit_tests_data/two-cubes-close.ply") + " " +
                               data("ipc_toolkit_tests_data/two-cubes-intersecting.ply") + " --thickness 0.001 --out " +
                               dir.path.string());
    ASSERT_EQ(r.exit_code, 1) << r.output;
    const auto c = certificate(dir);
    EXPECT_EQ(c["frames"].size(), 2u);
    ASSERT_TRUE(c.contains("crossings"));
    EXPECT_GT(c["crossings"].size(), 0u);
    const auto& x = c["crossings"][0];
    for (const char* key : {"from", "to", "kind", "ids", "t"}) EXPECT_TRUE(x.contains(key)) << key;
}

TEST(CertifyCommand, DegenerateTriangleIsReportedNotAViolation)
{
    FIXDEC_REQUIRE_DATA();
    test::TempDir dir;
    const auto r = run_process(bin() + " certify " + data("cgal_pmp_test_data/degtri_single.off") +
                               " --thickness 0.1 --out " + dir.path.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(certificate(dir)["frames"][0]["degenerate_triangles"], 1);
}

TEST(CertifyCommand, BadInputExitsTwoAndWritesNothing)
{
    FIXDEC_REQUIRE_DATA();
    const std::string cube = data("ipc_toolkit_tests_data/cube.obj");
    const std::vector<std::string> bad{
        "/nonexistent/mesh.obj --thickness 0.1",                                               // unreadable
        cube + " " + data("ipc_toolkit_tests_data/two-cubes-close.obj") + " --thickness 0.1",  // different topology
        cube + " --thickness -1",                                                              // bad thickness
        cube + " --thickness nan",
        cube + " --thickness abc",
        cube + " --thickness 0.1 --oracle nope",  // unknown oracle
        cube,                                     // missing --thickness
        data("README.txt") + " --thickness 0.1",  // not a mesh format
    };
    for (const std::string& args : bad) {
        test::TempDir dir;
        const auto out = dir.path / "out";
        const auto r = run_process(bin() + " certify " + args + " --out " + out.string());
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_FALSE(std::filesystem::exists(out / "certificate.json")) << args;
    }
    // A malformed file names the place.
    test::TempDir dir;
    test::write_text(dir.path / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    const auto r = run_process(bin() + " certify " + (dir.path / "bad.obj").string() + " --thickness 0.1 --out " +
                               (dir.path / "out").string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("bad.obj:4:7:"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path / "out"));
}

// Without external data: a collinear triangle with distinct indices is reported as degenerate
// (exit 0); the same file with a face naming a vertex twice is bad input (exit 2, located).
TEST(CertifyCommand, RepeatedVertexFaceExitsTwoZeroAreaFaceIsDegenerate)
{
    test::TempDir dir;
    const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 3 3 3\nv 4 4 4\nv 5 5 5\n";
    const auto good = dir.path / "collinear.obj";
    test::write_text(good, vertices + "f 1 2 3\nf 4 5 6\n");
    auto r = run_process(bin() + " certify " + good.string() + " --thickness 0.01 --out " + (dir.path / "a").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto c = nlohmann::json::parse(test::read_text(dir.path / "a" / "certificate.json"));
    EXPECT_EQ(c["frames"][0]["degenerate_triangles"], 1);
    EXPECT_EQ(c["frames"][0]["degenerate_triangle_ids"], (std::vector<int>{1}));

    for (const std::string face : {"f 4 5 5\n", "f 6 -1 4\n", "f 4 5 6 4\n"}) {
        const auto bad = dir.path / "repeated.obj";
        test::write_text(bad, vertices + "f 1 2 3\n" + face);
        const auto out = dir.path / "b";
        r = run_process(bin() + " certify " + bad.string() + " --thickness 0.01 --out " + out.string());
        EXPECT_EQ(r.exit_code, 2) << face << r.output;
        EXPECT_NE(r.output.find(bad.string() + ":8:"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("face 1 names vertex"), std::string::npos) << r.output;
        EXPECT_FALSE(std::filesystem::exists(out / "certificate.json")) << face;
    }
}

TEST(CertifyCommand, HelpDescribesEveryOption)
{
    const auto r = run_process(bin() + " certify --help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* s : {"--thickness", "--out", "--oracle", "MESH", "Exit codes", "fcl", "ccd", "contacts"})
        EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace fixdec
