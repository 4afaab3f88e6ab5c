// The seed paper's published figures (../seed/000_c1ee474c7923d3c4.txt, Section V), exactly as
// printed, with the case that reproduces each scene. These are the claims the report tests; the
// verdicts are computed from measurements (claim_verdicts.hpp), never written here.
#pragma once

#include <string>
#include <vector>

namespace fixdec::app::report {

struct SeedRow {
    std::string label;      // the seed's row name
    std::string case_name;  // our case for the seed's scene
    std::string backend;    // "brute" for the seed's "Spherical Cluster: No", "fixdec" for "Yes"
    std::string response;   // pcm | im
    double seed_ms = 0.0;   // "Average Time"
};

// Table I: PCM vs IM without spherical clusters, one / two / three hanging nodes.
const std::vector<SeedRow>& seed_table_1();

// Table II, lower part: FixDeC with PCM and with IM, one / two / three hanging nodes.
const std::vector<SeedRow>& seed_table_2_rows();

// Table II, upper part: average construction time with FixDeC, and without it for PCM and IM.
struct SeedAverages {
    double fixdec_ms = 160;     // "FixDeC: 160 ms (32%)"
    double pcm_brute_ms = 245;  // "Particles collision method (PCM): 245 ms (45%)"
    double im_brute_ms = 260;   // "Improvement method (IM): 260 ms (52%)"
};

// The seed's three scenes, as our case names.
const std::vector<std::string>& seed_cases();

}  // namespace fixdec::app::report
