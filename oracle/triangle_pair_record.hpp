// What every mesh oracle's check() starts with, and the record of one triangle pair that the
// cgal oracle and the cross-checks (fcl, libccd) log, so that each writes the same fields.
#pragma once

#include "oracle/oracle.hpp"

#include <cstdint>
#include <string_view>

namespace fixdec::oracle {

// Throws InputError ("oracle NAME: the frame has no positions or no triangles") when the frame
// lacks either.
void require_mesh(const FrameInput& in, std::string_view oracle);

// A record of triangles ta and tb of the frame: frame, kind, oracle, ids {ta, tb} and the six
// vertices (ta's three, then tb's); the caller adds the distance and the detail.
Discrepancy triangle_pair_record(const FrameInput& in, DiscrepancyKind kind, std::string_view oracle, std::uint32_t ta,
                                 std::uint32_t tb);

}  // namespace fixdec::oracle
