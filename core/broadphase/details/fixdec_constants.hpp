// Constants of FixDeC's tiles and pair kernels, shared by its parts (core/broadphase/fixdec.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <limits>

namespace fixdec::broadphase_backends::fixdec_details {

inline constexpr float kFar = 1e18f;  // padding coordinate: fails every float test
inline constexpr std::uint32_t kNoParticle = std::numeric_limits<std::uint32_t>::max();
inline constexpr double kWideTile = 0x1p+40;  // R / r above this: the tile's pairs run in double
inline constexpr double kRadiusInflation = 1.0 + 0x1p-40;
inline constexpr int kFields = 5;  // float arrays per tile block: x, y, z, gi, gj
inline constexpr int kGi = 3, kGj = 4;
inline constexpr int kDuoFields = 6;  // float arrays per tile of duo boxes (see TileLayout)
inline constexpr int kMaxK = 16;      // larger tiles never pay: every pair of two tiles is tested
inline constexpr int kMaxTileWidth = 2 * kMaxK + 1;

// An upper bound of a positive v in float: v is raised by 2^-20 before the conversion, which
// rounds by at most 2^-24 relative.
inline float round_up_float(double v) { return static_cast<float>(v * (1.0 + 0x1p-20)); }

// Set bits of a 4-lane mask (no popcnt instruction in the x86-64 baseline).
inline constexpr std::array<std::uint8_t, 16> kPopcount4 = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
// Lanes of a group of four admitted by the box bits of its two duos (lanes 0-1 and 2-3).
inline constexpr std::array<std::uint8_t, 4> kDuoLanes = {0x0, 0x3, 0xC, 0xF};

}  // namespace fixdec::broadphase_backends::fixdec_details
