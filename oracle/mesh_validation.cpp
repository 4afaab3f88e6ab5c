#include "oracle/mesh_validation.hpp"

#include <cstdint>
#include <string>

namespace fixdec::oracle {

void validate_mesh(const Positions& V, const std::vector<Triangle>& F)
{
    const auto n = static_cast<std::uint64_t>(V.cols());
    for (std::size_t t = 0; t < F.size(); ++t)
        for (std::uint32_t i : F[t])
            if (i >= n)
                throw InputError("triangle " + std::to_string(t) + " uses vertex " + std::to_string(i) +
                                 " but there are only " + std::to_string(n) + " vertices");
    if (!V.allFinite()) throw InputError("the positions contain a NaN or infinite coordinate");
}

}  // namespace fixdec::oracle
