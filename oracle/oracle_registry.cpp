// The oracles by name: exact ones (cgal, contacts, proximity, continuous) and inexact
// cross-checks (fcl, libccd).
#include "oracle/oracle.hpp"

#include "oracle/ccd_gjk.hpp"
#include "oracle/cgal_oracle.hpp"
#include "oracle/contact_ground_truth.hpp"
#include "oracle/continuous_oracle.hpp"
#include "oracle/fcl_distance.hpp"
#include "oracle/proximity.hpp"

#include <string>

namespace fixdec::oracle {

const std::vector<std::string>& oracle_names()
{
    static const std::vector<std::string> names{"cgal", "contacts", "proximity", "fcl", "libccd", "continuous"};
    return names;
}

std::unique_ptr<Oracle> make_oracle(const std::string& name, const OracleOptions& options)
{
    if (options.threads < 1) throw InputError("oracle threads must be >= 1, got " + std::to_string(options.threads));
    if (name == "cgal") return make_cgal_oracle(options);
    if (name == "contacts") return make_contacts_oracle(options);
    if (name == "proximity") return make_proximity_oracle();
    if (name == "fcl") return make_fcl_oracle();
    if (name == "libccd") return make_ccd_oracle();
    if (name == "continuous") return make_continuous_oracle();
    std::string valid;
    for (const std::string& n : oracle_names()) valid += (valid.empty() ? "" : ", ") + n;
    throw InputError("unknown oracle '" + name + "' (valid: " + valid + ")");
}

}  // namespace fixdec::oracle
