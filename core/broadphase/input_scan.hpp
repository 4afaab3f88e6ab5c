// Validation of a BroadphaseInput, shared by every backend, and the bounding box the spatial
// backends need (computed in the same pass).
#pragma once

#include "core/broadphase/broadphase.hpp"

#include <cmath>
#include <cstdint>
#include <string_view>

namespace fixdec {

// The supported range: |coordinate| <= 2^400 and, for a positive thickness, 2^-400 <= r <= 2^400.
// Inside it every squared distance the backends form (at most about 2^804) and r^2 (at least
// 2^-800) are normal doubles, so relative error bounds hold everywhere and nothing overflows, and
// the narrow test can skip its own range checks (closer_than_in_range); the exact narrow test
// itself has no range limit (geometry/exact_distance.hpp).
inline constexpr double kBroadphaseMaxCoordinate = 0x1p+400;
inline constexpr double kBroadphaseMinThickness = 0x1p-400;
inline constexpr double kBroadphaseMaxThickness = 0x1p+400;

struct InputScan {
    std::uint32_t count = 0;  // particles
    Vec3 lo = Vec3::Zero();   // bounding box (zero when there are no particles)
    Vec3 hi = Vec3::Zero();
    bool any_contact_possible = false;  // r > 0 and at least two particles
};

// Throws InputError (naming `backend`) when the input is malformed: no positions, a grid whose
// size differs from the number of positions, negative neighbour_rings, a non-finite or
// out-of-range thickness or coordinate. A thickness <= 0 is valid: nothing is closer than it.
InputScan scan_input(const BroadphaseInput& in, std::string_view backend);

// The same checks without the pass over the positions (no bounding box): for a backend that
// visits every particle anyway and checks each with position_in_range, then reports the first
// bad one with reject_position.
void check_input_header(const BroadphaseInput& in, std::string_view backend);
inline bool position_in_range(const Vec3& v)
{
    // One quiet comparison per coordinate rejects NaN, infinities and out-of-range values alike,
    // without raising a floating-point exception on NaN.
    return std::islessequal(std::fabs(v.x()), kBroadphaseMaxCoordinate) &&
           std::islessequal(std::fabs(v.y()), kBroadphaseMaxCoordinate) &&
           std::islessequal(std::fabs(v.z()), kBroadphaseMaxCoordinate);
}
[[noreturn]] void reject_position(std::uint32_t particle, std::string_view backend);

}  // namespace fixdec
