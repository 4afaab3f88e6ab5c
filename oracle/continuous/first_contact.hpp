// Driver shared by the continuous checks: scan the roots in [0, 1] of candidate polynomials and
// test an exact predicate at each.
#pragma once

#include "oracle/continuous/polynomial.hpp"
#include "oracle/continuous/real_root.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace fixdec::oracle {

enum class ContactSearch {
    any,       // stop at the first root where the predicate holds (decision only)
    earliest,  // the smallest such root
};

// The (approximate) time of a root of some candidate at which `holds` is true, or nullopt when
// there is none. Exactness comes from `holds`; completeness from the caller's candidates.
std::optional<double> first_contact(const std::vector<Polynomial>& candidates,
                                    const std::function<bool(RealRoot&)>& holds, ContactSearch mode);

}  // namespace fixdec::oracle
