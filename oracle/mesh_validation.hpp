// The check every exact oracle runs on its input mesh before any predicate: indices in range and
// coordinates finite, so that no predicate ever reads past the positions or sees a NaN.
#pragma once

#include "core/types.hpp"

#include <vector>

namespace fixdec::oracle {

// Checks that every index of F is < V.cols() and every coordinate is finite (InputError).
void validate_mesh(const Positions& V, const std::vector<Triangle>& F);

}  // namespace fixdec::oracle
