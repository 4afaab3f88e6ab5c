// The seed paper's published figures (../seed/000_c1ee474c7923d3c4.txt, Section V), exactly as
// printed, with the case that reproduces each scene. These are the claims the report tests; the
// verdicts are computed from measurements (claim_verdicts.hpp), never written here.
#pragma once

#include <string>
#include <vector>

namespace fixdec::app::report {

struct SeedRow {
    std::string label;       // the seed's row name
    std::string case_name;   // our case for the seed's scene
    std::string backend;     // "brute" for the seed's "Spherical Cluster: No", "fixdec" for "Yes"
    std::string response;    // pcm | im
    double seed_ms = 0.0;    // "Average Time"
};

// Table I: PCM vs IM without spherical clusters, one / two / three hanging nodes.
inline const std::vector<SeedRow>& seed_table_1()
{
    static const std::vector<SeedRow> rows = {
        {"PCM (one hanging cloth)", "hanging-1", "brute", "pcm", 6},
        {"IM (one hanging cloth)", "hanging-1", "brute", "im", 11},
        {"PCM (two hanging cloth)", "hanging-2", "brute", "pcm", 9},
        {"IM (two hanging cloth)", "hanging-2", "brute", "im", 13},
        {"PCM (three hanging cloth)", "hanging-3", "brute", "pcm", 16},
        {"IM (three hanging cloth)", "hanging-3", "brute", "im", 18},
    };
    return rows;
}

// Table II, lower part: FixDeC with PCM and with IM, one / two / three hanging nodes.
inline const std::vector<SeedRow>& seed_table_2_rows()
{
    static const std::vector<SeedRow> rows = {
        {"FixDeC with PCM (one hanging cloth)", "hanging-1", "fixdec", "pcm", 31},
        {"FixDeC with IM (one hanging cloth)", "hanging-1", "fixdec", "im", 23},
        {"FixDeC with PCM (two hanging cloth)", "hanging-2", "fixdec", "pcm", 33},
        {"FixDeC with IM (two hanging cloth)", "hanging-2", "fixdec", "im", 30},
        {"FixDeC with PCM (three hanging cloth)", "hanging-3", "fixdec", "pcm", 49},
        {"FixDeC with IM (three hanging cloth)", "hanging-3", "fixdec", "im", 37},
    };
    return rows;
}

// Table II, upper part: average construction time with FixDeC, and without it for PCM and IM.
struct SeedAverages {
    double fixdec_ms = 160;      // "FixDeC: 160 ms (32%)"
    double pcm_brute_ms = 245;   // "Particles collision method (PCM): 245 ms (45%)"
    double im_brute_ms = 260;    // "Improvement method (IM): 260 ms (52%)"
};

inline const std::vector<std::string>& seed_cases()
{
    static const std::vector<std::string> c = {"hanging-1", "hanging-2", "hanging-3"};
    return c;
}

} // namespace fixdec::app::report
