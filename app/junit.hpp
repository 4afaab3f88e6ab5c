#pragma once
// JUnit XML for CI systems: one <testcase> per case (or fuzz seed); a failing case carries its
// first discrepancy in <failure>.
#include <filesystem>
#include <string>
#include <vector>

namespace fixdec::app {

struct JunitCase {
    std::string name;
    std::string classname;
    double seconds = 0.0;
    bool failed = false;
    std::string failure_message;  // one line
    std::string failure_text;     // e.g. the discrepancy JSON
};

std::string xml_escape(const std::string& s);
// Written atomically.
void write_junit(const std::filesystem::path& path, const std::string& suite, const std::vector<JunitCase>& cases);

}  // namespace fixdec::app
