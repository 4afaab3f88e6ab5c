#include "oracle/oracle.hpp"

#include <gtest/gtest.h>

namespace fixdec::oracle {
namespace {

TEST(OracleRegistry, EveryNameMakesItsOracle)
{
    EXPECT_EQ(oracle_names(),
              (std::vector<std::string>{"cgal", "contacts", "proximity", "fcl", "libccd", "continuous"}));
    for (const std::string& n : oracle_names()) {
        auto o = make_oracle(n);
        ASSERT_TRUE(o);
        EXPECT_EQ(o->name(), n);
    }
}

TEST(OracleRegistry, UnknownNameIsAnInputErrorNamingTheValidOnes)
{
    try {
        make_oracle("bullet");
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cgal, contacts, proximity, fcl, libccd, continuous"), std::string::npos);
    }
}

TEST(OracleRegistry, EveryOracleRejectsAFrameWithoutPositions)
{
    for (const std::string& n : oracle_names()) {
        FrameInput in;
        FrameVerdict v;
        EXPECT_THROW(make_oracle(n)->check(in, v), InputError) << n;
    }
}

TEST(OracleRegistry, EveryOracleHandlesADegenerateFrame)
{
    // All vertices at one point, every triangle degenerate: no crash, no NaN in any record.
    Positions x = Positions::Zero(3, 9);
    std::vector<Triangle> F{{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 0, 1}};
    FrameInput in;
    in.x = &x;
    in.triangles = &F;
    in.thickness = 0.1;
    for (const std::string& n : oracle_names()) {
        FrameVerdict v;
        make_oracle(n)->check(in, v);
        for (const Discrepancy& d : v.discrepancies) {
            EXPECT_TRUE(std::isfinite(d.distance)) << n;
            for (const Vec3& c : d.coordinates) EXPECT_TRUE(c.allFinite()) << n;
        }
        if (n == "cgal") {
            // Each collapsed to the one point: the pairs that share no vertex meet there (0-1,
            // 0-2, 1-2, 1-3, 2-3); 0 and 3 share the vertices 0 and 1 and nothing beyond them.
            EXPECT_EQ(v.penetrations, 5u);
        }
    }
}

}  // namespace
}  // namespace fixdec::oracle
