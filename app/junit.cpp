#include "app/junit.hpp"

#include "core/io/atomic_file.hpp"

#include <cstdio>

namespace fixdec::app {

std::string xml_escape(const std::string& s)
{
    std::string out;
    for (unsigned char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default:
            // XML 1.0 forbids most control characters even escaped.
            if (c < 0x20 && c != '\n' && c != '\t' && c != '\r')
                out += '?';
            else
                out += static_cast<char>(c);
        }
    }
    return out;
}

void write_junit(const std::filesystem::path& path, const std::string& suite, const std::vector<JunitCase>& cases)
{
    std::size_t failures = 0;
    double total = 0.0;
    for (const auto& c : cases) {
        failures += c.failed;
        total += c.seconds;
    }
    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    char buf[256];
    std::snprintf(buf, sizeof buf, "<testsuites tests=\"%zu\" failures=\"%zu\" time=\"%.3f\">\n", cases.size(),
                  failures, total);
    x += buf;
    std::snprintf(buf, sizeof buf,
                  "  <testsuite name=\"%s\" tests=\"%zu\" failures=\"%zu\" errors=\"0\" time=\"%.3f\">\n",
                  xml_escape(suite).c_str(), cases.size(), failures, total);
    x += buf;
    for (const auto& c : cases) {
        std::snprintf(buf, sizeof buf, "%.3f", c.seconds);
        x += "    <testcase name=\"" + xml_escape(c.name) + "\" classname=\"" + xml_escape(c.classname) + "\" time=\"" +
             buf + "\"";
        if (!c.failed) {
            x += "/>\n";
            continue;
        }
        x += ">\n      <failure message=\"" + xml_escape(c.failure_message) + "\">" + xml_escape(c.failure_text) +
             "</failure>\n    </testcase>\n";
    }
    x += "  </testsuite>\n</testsuites>\n";
    write_file_atomic(path, x);
}

}  // namespace fixdec::app
