// Finding measurements by what they vary, for the tables and verdicts built from a sweep.
#pragma once

#include "app/report/measurement.hpp"

#include <string>
#include <vector>

namespace fixdec::app::report {

struct MeasurementQuery {
    std::string group;      // empty: any
    std::string case_name;  // empty: any
    std::string backend;    // empty: any
    std::string response;   // empty: any
};

bool matches(const Measurement& m, const MeasurementQuery& q);

std::vector<const Measurement*> select(const std::vector<Measurement>& all, const MeasurementQuery& q);

// The first match, or nullptr (the seed group holds one configuration per case, backend and rung).
const Measurement* find_one(const std::vector<Measurement>& all, const MeasurementQuery& q);

// The run that judged m's trajectory: m itself when its penetrations were measured, else a
// configuration with the same case, grid, rung, substeps and frames, the same motion digest and
// penetrations measured (the seed and backends runs judge only their detections: their
// trajectory is judged once); m when there is none.
const Measurement& judged_run(const std::vector<Measurement>& all, const Measurement& m);

// The cloth touched itself somewhere in these runs (an engine contact or a true contact).
bool any_contact(const std::vector<const Measurement*>& ms);

// The backends present in a selection, in first-seen order.
std::vector<std::string> backends_in(const std::vector<const Measurement*>& ms);

}  // namespace fixdec::app::report
