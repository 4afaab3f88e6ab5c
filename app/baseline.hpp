#pragma once
// Regression check of a run against a stored summary.json (`fixdec run --baseline FILE`).
// Tolerances (README "CI gating"): pair_reduction may drop by at most 0.005 (absolute);
// pairs_contact may change by at most 2 % (relative, and at least 1); penetrations,
// missed_contacts and crossings may grow by at most 2 %; wall time and the time of every effect
// that took over 1 ms may grow by at most the time tolerance (default 50 %). A metric the
// baseline has (a number) but the run lacks (missing, or null: not measured) is a regression; a
// metric the baseline did not measure (null or absent) is not compared.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fixdec::app {

struct BaselineTolerance {
    double pair_reduction = 0.005;
    double counts = 0.02;
    double time = 0.5;
};

// Returns one line per regression (empty: none). Throws InputError for a malformed baseline.
std::vector<std::string> compare_with_baseline(const nlohmann::json& current, const nlohmann::json& baseline,
                                               const BaselineTolerance& tol);

}  // namespace fixdec::app
