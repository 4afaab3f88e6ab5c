// The kinds of discrepancy the harness logs: one registration each (name, what it means, whether
// it is a violation of the cloth's invariants). Parsed once at the boundary (--fail-on, a stored
// record); everywhere else a kind is this enum, so a misspelt kind is a compile error or exit 2.
#pragma once

#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::oracle {

enum class DiscrepancyKind : std::uint8_t {
    penetration,          // cgal: two non-adjacent triangles intersect
    degenerate_triangle,  // cgal: a zero-area triangle (still judged as the segment or point it is)
    missed_contact,       // contacts: a ground-truth contact the engine's detection lacks
    extra_contact,        // contacts: an engine pair that is no ground-truth contact
    duplicate_contact,    // contacts: the engine's detection returned a pair more than once
    proximity,            // proximity: a vertex-triangle or edge-edge pair closer than the thickness
    crossing,             // continuous: a vertex or edge passes through the cloth within a substep
    oracle_disagreement,  // an inexact cross-check (fcl, libccd) disagrees with the exact answer
    bound_violation,      // engine: a particle outside its FixDeC cluster's fixed sphere
    non_finite,           // engine: NaN or Inf in the state
};

struct DiscrepancyKindInfo {
    DiscrepancyKind kind;
    std::string_view name;
    std::string_view meaning;
};

inline constexpr std::array<DiscrepancyKindInfo, 10> kDiscrepancyKinds{{
    {DiscrepancyKind::penetration, "penetration", "two non-adjacent triangles intersect"},
    {DiscrepancyKind::degenerate_triangle, "degenerate_triangle", "a zero-area triangle"},
    {DiscrepancyKind::missed_contact, "missed_contact", "a ground-truth contact absent from the engine's pairs"},
    {DiscrepancyKind::extra_contact, "extra_contact", "an engine pair that is not a ground-truth contact"},
    {DiscrepancyKind::duplicate_contact, "duplicate_contact", "a pair the engine returned more than once"},
    {DiscrepancyKind::proximity, "proximity", "a vertex-triangle or edge-edge pair closer than the thickness"},
    {DiscrepancyKind::crossing, "crossing", "a vertex or edge passes through the cloth within a substep"},
    {DiscrepancyKind::oracle_disagreement, "oracle_disagreement", "an inexact oracle disagrees with the exact answer"},
    {DiscrepancyKind::bound_violation, "bound_violation", "a particle outside its cluster's fixed sphere"},
    {DiscrepancyKind::non_finite, "non_finite", "NaN or Inf in the simulation state"},
}};

constexpr std::string_view to_string(DiscrepancyKind k)
{
    for (const auto& info : kDiscrepancyKinds)
        if (info.kind == k) return info.name;
    return "unknown";
}

inline std::optional<DiscrepancyKind> parse_discrepancy_kind(std::string_view name)
{
    for (const auto& info : kDiscrepancyKinds)
        if (info.name == name) return info.kind;
    return std::nullopt;
}

// One reproducible record, written as a JSON line to discrepancies.jsonl.
struct Discrepancy {
    int frame = 0;
    int substep = -1;  // the substep it was found in; -1: at the end of the frame
    DiscrepancyKind kind = DiscrepancyKind::penetration;
    std::string oracle;             // which oracle found it
    std::vector<std::int64_t> ids;  // triangle ids, particle ids, ... (documented per kind)
    std::vector<Vec3> coordinates;  // the vertices involved, written to 17 significant digits
    double distance = 0.0;          // the distance involved (or the margin of a disagreement)
    double time_of_impact = -1.0;   // crossings: first contact time in [0, 1] of the substep; else -1
    std::string detail;
};

}  // namespace fixdec::oracle
