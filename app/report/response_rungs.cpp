#include "app/report/response_rungs.hpp"

namespace fixdec::app::report {

const std::vector<ResponseRung>& response_rungs()
{
    static const std::vector<ResponseRung> rungs = [] {
        std::vector<ResponseRung> r;
        for (const Response v : enum_values<Response>())
            r.push_back({std::string(name_of(v)), std::string(rung_label(v))});
        return r;
    }();
    return rungs;
}

std::vector<std::string> response_rung_names()
{
    std::vector<std::string> names;
    for (const auto& r : response_rungs()) names.push_back(r.name);
    return names;
}

std::string response_label(const std::string& name)
{
    for (const auto& r : response_rungs())
        if (r.name == name) return r.label;
    return name;
}

}  // namespace fixdec::app::report
