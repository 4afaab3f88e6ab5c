#include "core/broadphase/input_scan.hpp"

#include <cmath>
#include <string>

namespace fixdec {

namespace {

[[noreturn]] void fail(std::string_view backend, const std::string& what)
{
    throw InputError("broadphase '" + std::string(backend) + "': " + what);
}

}  // namespace

void check_input_header(const BroadphaseInput& in, std::string_view backend)
{
    if (in.x == nullptr) fail(backend, "no positions given");
    if (in.grid.nx < 0 || in.grid.ny < 0) fail(backend, "negative grid size");
    const Positions& x = *in.x;
    if (static_cast<std::uint64_t>(x.cols()) != static_cast<std::uint64_t>(in.grid.nx) * in.grid.ny)
        fail(backend, "grid " + std::to_string(in.grid.nx) + " x " + std::to_string(in.grid.ny) + " does not match " +
                          std::to_string(x.cols()) + " positions");
    if (in.neighbour_rings < 0) fail(backend, "neighbour_rings must be >= 0");
    if (!std::isfinite(in.thickness)) fail(backend, "thickness must be finite");
    if (in.thickness > 0.0 && (in.thickness < kBroadphaseMinThickness || in.thickness > kBroadphaseMaxThickness))
        fail(backend, "thickness outside the supported range [2^-400, 2^400]");
}

void reject_position(std::uint32_t particle, std::string_view backend)
{
    fail(backend, "particle " + std::to_string(particle) + " has a non-finite or out-of-range position");
}

InputScan scan_input(const BroadphaseInput& in, std::string_view backend)
{
    check_input_header(in, backend);
    const Positions& x = *in.x;
    InputScan scan;
    scan.count = static_cast<std::uint32_t>(x.cols());
    if (scan.count > 0) {
        scan.lo = x.col(0);
        scan.hi = x.col(0);
    }
    for (std::uint32_t p = 0; p < scan.count; ++p) {
        const Vec3 v = x.col(p);
        if (!position_in_range(v)) reject_position(p, backend);
        scan.lo = scan.lo.cwiseMin(v);
        scan.hi = scan.hi.cwiseMax(v);
    }
    scan.any_contact_possible = in.thickness > 0.0 && scan.count >= 2;
    return scan;
}

}  // namespace fixdec
