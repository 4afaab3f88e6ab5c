// discrepancies.jsonl, bounded: at most `max_records` records per kind, then one summary record
// per kind for the rest ({"kind", "omitted", "first_frame", "last_frame"}), and per-kind figures
// for the console and summary.json (count, first frame, frames affected, worst frame).
#pragma once

#include "oracle/discrepancy.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace fixdec::app {

inline constexpr std::uint64_t kDefaultMaxRecords = 10'000;

// A double with 17 significant digits: parsing it back gives the exact value.
std::string format17(double v);

// One record as written: frame, substep, kind, oracle, ids, coordinates (strings of 17 digits),
// distance, time_of_impact (crossings), detail, replay.
nlohmann::json discrepancy_json(const oracle::Discrepancy& d, const std::string& replay);

struct KindStats {
    std::uint64_t count = 0;
    int first_frame = 0;  // 0: none
    int frames = 0;       // frames with at least one record of this kind
    int worst_frame = 0;  // the frame with the most records (the first such)
    std::uint64_t worst_records = 0;
    std::uint64_t omitted = 0;  // records beyond max_records, not written
    int omitted_first_frame = 0;
    int omitted_last_frame = 0;
};

// Indexed by the kind's value.
using KindTable = std::array<KindStats, oracle::kDiscrepancyKindCount>;

class DiscrepancyLog {
public:
    // out: nullptr counts without writing. max_records >= 1.
    DiscrepancyLog(std::FILE* out, std::uint64_t max_records);
    // One frame's discrepancies (all of the same frame); `replay` reproduces the frame.
    void add_frame(int frame, const std::vector<oracle::Discrepancy>& ds, const std::string& replay);
    // Writes the summary records of the kinds that had records omitted.
    void finish();
    const KindTable& kinds() const { return m_kinds; }

private:
    std::FILE* m_out;
    std::uint64_t m_max;
    KindTable m_kinds{};
    std::array<std::uint64_t, oracle::kDiscrepancyKindCount> m_frame_counts{};
};

}  // namespace fixdec::app
