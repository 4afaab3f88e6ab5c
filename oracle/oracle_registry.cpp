// PLACEHOLDER until the oracle backends land: every name is rejected.
#include "oracle/oracle.hpp"

namespace fixdec::oracle {

const std::vector<std::string>& oracle_names()
{
    static const std::vector<std::string> names{};
    return names;
}

std::unique_ptr<Oracle> make_oracle(const std::string& name)
{
    throw InputError("unknown oracle '" + name + "'");
}

} // namespace fixdec::oracle
