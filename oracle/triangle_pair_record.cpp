#include "oracle/triangle_pair_record.hpp"

#include <string>

namespace fixdec::oracle {

void require_mesh(const FrameInput& in, std::string_view oracle)
{
    if (!in.x || !in.triangles)
        throw InputError("oracle " + std::string(oracle) + ": the frame has no positions or no triangles");
}

Discrepancy triangle_pair_record(const FrameInput& in, DiscrepancyKind kind, std::string_view oracle, std::uint32_t ta,
                                 std::uint32_t tb)
{
    const Positions& V = *in.x;
    const std::vector<Triangle>& F = *in.triangles;
    Discrepancy d;
    d.frame = in.frame;
    d.kind = kind;
    d.oracle = oracle;
    d.ids = {ta, tb};
    d.coordinates.reserve(6);
    for (std::uint32_t t : {ta, tb})
        for (int c = 0; c < 3; ++c) d.coordinates.push_back(V.col(F[t][c]));
    return d;
}

}  // namespace fixdec::oracle
