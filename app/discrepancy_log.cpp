#include "app/discrepancy_log.hpp"

#include "core/types.hpp"

#include <stdexcept>

namespace fixdec::app {

std::string format17(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

nlohmann::json discrepancy_json(const oracle::Discrepancy& d, const std::string& replay)
{
    nlohmann::json j;
    j["frame"] = d.frame;
    j["substep"] = d.substep;
    j["kind"] = std::string(name_of(d.kind));
    j["oracle"] = d.oracle;
    j["ids"] = d.ids;
    nlohmann::json coords = nlohmann::json::array();
    for (const auto& c : d.coordinates) coords.push_back({format17(c.x()), format17(c.y()), format17(c.z())});
    j["coordinates"] = coords;
    j["distance"] = format17(d.distance);
    if (d.kind == oracle::DiscrepancyKind::crossing) j["time_of_impact"] = format17(d.time_of_impact);
    if (!d.detail.empty()) j["detail"] = d.detail;
    j["replay"] = replay;
    return j;
}

DiscrepancyLog::DiscrepancyLog(std::FILE* out, std::uint64_t max_records) : m_out(out), m_max(max_records)
{
    if (max_records < 1) throw InputError("--max-records: expected a positive integer, got 0");
}

void DiscrepancyLog::add_frame(int frame, const std::vector<oracle::Discrepancy>& ds, const std::string& replay)
{
    m_frame_counts.fill(0);
    for (const auto& d : ds) {
        const auto k = static_cast<std::size_t>(d.kind);
        KindStats& s = m_kinds[k];
        ++m_frame_counts[k];
        if (s.count++ == 0) s.first_frame = frame;
        if (s.count <= m_max) {
            if (m_out) std::fprintf(m_out, "%s\n", discrepancy_json(d, replay).dump().c_str());
        } else {
            if (s.omitted++ == 0) s.omitted_first_frame = frame;
            s.omitted_last_frame = frame;
        }
    }
    for (std::size_t k = 0; k < m_kinds.size(); ++k) {
        if (m_frame_counts[k] == 0) continue;
        KindStats& s = m_kinds[k];
        ++s.frames;
        if (m_frame_counts[k] > s.worst_records) {
            s.worst_records = m_frame_counts[k];
            s.worst_frame = frame;
        }
    }
}

void DiscrepancyLog::finish()
{
    if (!m_out) return;
    for (std::size_t k = 0; k < m_kinds.size(); ++k) {
        const KindStats& s = m_kinds[k];
        if (s.omitted == 0) continue;
        nlohmann::json j;
        j["kind"] = std::string(name_of(static_cast<oracle::DiscrepancyKind>(k)));
        j["omitted"] = s.omitted;
        j["first_frame"] = s.omitted_first_frame;
        j["last_frame"] = s.omitted_last_frame;
        j["max_records"] = m_max;
        std::fprintf(m_out, "%s\n", j.dump().c_str());
    }
}

}  // namespace fixdec::app
