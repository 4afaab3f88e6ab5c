// Basic data types shared by every stage: scene -> engine -> candidate pairs -> oracle.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace fixdec {

using Vec3 = Eigen::Vector3d;
// 3 x N matrix, one column per particle (structure of arrays in Eigen's column-major layout).
using Positions = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Triangle = std::array<std::uint32_t, 3>;

// An unordered particle pair stored canonically with i < j; sorting by (i, j) is the canonical
// order in which every response processes contacts.
struct ParticlePair {
    std::uint32_t i = 0;
    std::uint32_t j = 0;
    friend bool operator==(const ParticlePair&, const ParticlePair&) = default;
    friend auto operator<=>(const ParticlePair&, const ParticlePair&) = default;
};

inline ParticlePair make_pair_canonical(std::uint32_t a, std::uint32_t b)
{
    return a < b ? ParticlePair{a, b} : ParticlePair{b, a};
}

// Bad input from a user (scene file, mesh file, command line): exit code 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace fixdec
