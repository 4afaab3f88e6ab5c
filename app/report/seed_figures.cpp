#include "app/report/seed_figures.hpp"

namespace fixdec::app::report {

const std::vector<SeedRow>& seed_table_1()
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

const std::vector<SeedRow>& seed_table_2_rows()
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

const std::vector<std::string>& seed_cases()
{
    static const std::vector<std::string> c = {"hanging-1", "hanging-2", "hanging-3"};
    return c;
}

}  // namespace fixdec::app::report
