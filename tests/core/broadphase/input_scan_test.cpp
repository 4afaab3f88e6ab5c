#include "core/broadphase/input_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fixdec {
namespace {

TEST(InputScan, BoundingBoxAndContactPossibility)
{
    Positions x(3, 4);
    x << 0, 1, -2, 3,  //
        5, -1, 0, 0,   //
        0, 0, 7, -7;
    BroadphaseInput in;
    in.x = &x;
    in.grid = GridTopology{2, 2};
    in.thickness = 0.1;
    const InputScan scan = scan_input(in, "test");
    EXPECT_EQ(scan.count, 4u);
    EXPECT_TRUE(scan.lo.isApprox(Vec3(-2, -1, -7)));
    EXPECT_TRUE(scan.hi.isApprox(Vec3(3, 5, 7)));
    EXPECT_TRUE(scan.any_contact_possible);
    in.thickness = 0.0;
    EXPECT_FALSE(scan_input(in, "test").any_contact_possible);
}

TEST(InputScan, RejectionsNameTheBackendAndTheParticle)
{
    Positions x = Positions::Zero(3, 6);
    BroadphaseInput in;
    in.x = &x;
    in.grid = GridTopology{3, 2};
    in.thickness = 0.1;
    x(1, 4) = std::nan("");
    try {
        scan_input(in, "grid");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'grid'"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("particle 4"), std::string::npos);
    }
    x(1, 4) = 0.0;
    in.thickness = 0x1p-401;
    EXPECT_THROW(scan_input(in, "grid"), InputError);
    in.thickness = 0x1p+401;
    EXPECT_THROW(scan_input(in, "grid"), InputError);
    in.thickness = -0x1p+401;  // non-positive: valid, no contact possible
    EXPECT_NO_THROW(scan_input(in, "grid"));
    in.thickness = 0.1;
    x(0, 0) = 0x1p+401;
    EXPECT_THROW(scan_input(in, "grid"), InputError);
    x(0, 0) = 0x1p+400;
    EXPECT_NO_THROW(scan_input(in, "grid"));
    in.grid = GridTopology{-3, -2};
    EXPECT_THROW(scan_input(in, "grid"), InputError);
}

}  // namespace
}  // namespace fixdec
