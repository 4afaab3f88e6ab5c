// How a report was produced: machine, build, command, sweep settings and how long it took.
#pragma once

#include "app/report/machine_info.hpp"
#include "app/report/sweep_definition.hpp"

#include <string>

namespace fixdec::app::report {

struct ReportContext {
    MachineInfo machine;
    std::string command;      // the sweep's command line, as typed
    std::string rendered_by;  // `fixdec report --from ...` that re-rendered it (empty: the sweep itself)
    std::string started_utc;  // ISO 8601
    std::string load_before, load_after;
    SweepPlan plan;
    double wall_s = 0.0;  // the whole sweep
    int configurations = 0;
    int runs = 0;  // configurations x repeats
};

}  // namespace fixdec::app::report
