// DIR/README.md of `fixdec report`: context, the seed's claims with computed verdicts, the seed's
// Tables I and II beside ours, the figures, scaling exponents, the substeps/k dials and one row
// per configuration. Every table is preceded by a `<!-- table:ID rows=N -->` marker.
#pragma once

#include "app/report/claim_verdicts.hpp"
#include "app/report/markdown_table.hpp"
#include "app/report/report_context.hpp"
#include "app/report/report_plots.hpp"

#include <string>
#include <vector>

namespace fixdec::app::report {

// "seed group N, size group N, knobs group N".
std::string plan_frames_text(const SweepPlan& p);

MarkdownTable machine_table(const ReportContext& ctx);
MarkdownTable verdict_table(const std::string& id, const std::vector<ClaimVerdict>& vs);
MarkdownTable exponent_table(const std::vector<Measurement>& all);
MarkdownTable knobs_table(const std::vector<Measurement>& all);
MarkdownTable sweep_table(const std::vector<Measurement>& all);

// Sentences comparing our absolute times with the seed's, and the seed's tables with each other:
// computed from the two sets of figures, so they change when either does.
std::vector<std::string> absolute_time_remarks(const std::vector<Measurement>& all);

// The markdown of a figure: the image and its caption.
std::string image(const PlotFile& p);

std::string render_report_markdown(const ReportContext& ctx, const std::vector<Measurement>& all,
                                   const std::vector<PlotFile>& plots);

}  // namespace fixdec::app::report
