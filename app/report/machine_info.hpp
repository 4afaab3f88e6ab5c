// The machine and build a report was measured on: times mean nothing without them. The load
// average is recorded before and after because the machine may be shared.
#pragma once

#include <string>

namespace fixdec::app::report {

struct MachineInfo {
    std::string uname;      // sysname release version machine
    long nproc = 0;         // online processors
    std::string cpu_model;  // /proc/cpuinfo "model name" (first processor)
    std::string fixdec_version = FIXDEC_VERSION;
    std::string compiler = __VERSION__;
    bool assertions = false;  // NDEBUG not defined
};

// s without leading and trailing blanks.
std::string trimmed(std::string s);

std::string read_cpu_model();

// The three load averages as written in /proc/loadavg ("1.02 0.87 0.80"), or "unknown".
std::string read_load_average();

// This machine, and whether this build (fixdec_app) has assertions.
MachineInfo read_machine_info();

}  // namespace fixdec::app::report
