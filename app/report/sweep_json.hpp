// sweep.json: every measurement of a report, each repeat's times included, with the context it
// was measured in, so any table or plot can be recomputed without running the sweep again
// (`fixdec report --from sweep.json` reads it back with read_sweep_json).
#pragma once

#include "app/report/measurement.hpp"
#include "app/report/report_context.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fixdec::app::report {

nlohmann::json spread_json(const Spread& s);

// One configuration: its settings, counts, per-frame times and every repeat.
nlohmann::json measurement_json(const Measurement& m);

nlohmann::json sweep_json(const ReportContext& ctx, const std::vector<Measurement>& all);

struct StoredSweep {
    ReportContext context;
    std::vector<Measurement> measurements;
};

// Reads a sweep.json written by sweep_json(). Throws InputError naming the file and the missing
// or mistyped key: the file may have been edited by hand.
StoredSweep read_sweep_json(const nlohmann::json& j, const std::string& name);

}  // namespace fixdec::app::report
