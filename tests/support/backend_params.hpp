// gtest parameters over the broad-phase backends: every enumerator of BroadphaseBackend in
// enumerator order, each test named after its backend ("fixdec-seed" becomes fixdec_seed), and
// printed by name in messages and in gtest's parameter listing.
#pragma once

#include "core/broadphase/broadphase.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

namespace fixdec {

inline std::ostream& operator<<(std::ostream& os, BroadphaseBackend b) { return os << name_of(b); }
inline void PrintTo(BroadphaseBackend b, std::ostream* os) { *os << name_of(b); }

namespace test {

inline std::vector<BroadphaseBackend> every_backend()
{
    const auto values = enum_values<BroadphaseBackend>();
    return {values.begin(), values.end()};
}

// A test-name fragment: the backend's name with '-' made '_' (gtest names are identifiers).
inline std::string identifier_of(std::string_view name)
{
    std::string n(name);
    for (char& ch : n)
        if (ch == '-') ch = '_';
    return n;
}

inline std::string backend_param_name(const ::testing::TestParamInfo<BroadphaseBackend>& info)
{
    return identifier_of(name_of(info.param));
}

}  // namespace test
}  // namespace fixdec
