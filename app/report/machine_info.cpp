#include "app/report/machine_info.hpp"

#include <fstream>
#include <sys/utsname.h>
#include <unistd.h>

namespace fixdec::app::report {

std::string trimmed(std::string s)
{
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

std::string read_cpu_model()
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

std::string read_load_average()
{
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    if (!(in >> a >> b >> c)) return "unknown";
    return a + " " + b + " " + c;
}

MachineInfo read_machine_info()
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

}  // namespace fixdec::app::report
