// The seed's Tables I and II beside our measurements of the same rows. The time compared is the
// self-collision time per frame (broad phase in every substep, the response, and the
// end-of-frame detection), the seed's "particles collision test" / "construction" time; the
// whole engine frame is given beside it.
#pragma once

#include "app/report/markdown_table.hpp"
#include "app/report/measurement_lookup.hpp"
#include "app/report/number_format.hpp"
#include "app/report/seed_figures.hpp"

#include <string>
#include <vector>

namespace fixdec::app::report {

// "min / median / max" of a spread in ms, or "not measured".
std::string min_median_max(const Spread& s);

// "case (NxN, F frames)".
std::string case_with_grid(const Measurement& m);

// The FixDeC-family backends measured in the seed group, the project's "fixdec" first.
std::vector<std::string> seed_fixdec_backends(const std::vector<Measurement>& all);

// The seed's Table I rows beside our brute-force runs of the same scenes.
MarkdownTable seed_table_1_reproduced(const std::vector<Measurement>& all);

// The seed's Table II (its averages, then its rows) beside our FixDeC and brute-force runs.
MarkdownTable seed_table_2_reproduced(const std::vector<Measurement>& all);

}  // namespace fixdec::app::report
