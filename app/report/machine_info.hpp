// The machine and build a report was measured on: times mean nothing without them. The load
// average is recorded before and after because the machine may be shared.
#pragma once

#include <sys/utsname.h>
#include <unistd.h>

#include <fstream>
#include <string>

namespace fixdec::app::report {

struct MachineInfo {
    std::string uname;        // sysname release version machine
    long nproc = 0;           // online processors
    std::string cpu_model;    // /proc/cpuinfo "model name" (first processor)
    std::string fixdec_version = FIXDEC_VERSION;
    std::string compiler = __VERSION__;
    bool assertions = false;  // NDEBUG not defined
};

inline std::string trimmed(std::string s)
{
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

inline std::string read_cpu_model()
{
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) return trimmed(line.substr(colon + 1));
        }
    return "unknown";
}

// The three load averages as written in /proc/loadavg ("1.02 0.87 0.80"), or "unknown".
inline std::string read_load_average()
{
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    if (!(in >> a >> b >> c)) return "unknown";
    return a + " " + b + " " + c;
}

inline MachineInfo read_machine_info()
{
    MachineInfo m;
    struct utsname u {};
    if (::uname(&u) == 0)
        m.uname = std::string(u.sysname) + " " + u.release + " " + u.version + " " + u.machine;
    else
        m.uname = "unknown";
    m.nproc = ::sysconf(_SC_NPROCESSORS_ONLN);
    m.cpu_model = read_cpu_model();
#ifdef NDEBUG
    m.assertions = false;
#else
    m.assertions = true;
#endif
    return m;
}

} // namespace fixdec::app::report
