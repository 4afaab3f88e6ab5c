// The kinds of discrepancy the harness logs: one registration each, an enumerator and its row
// (name, what it means) in discrepancy_kind_info. Parsed once at the boundary (`fuzz --fail-on`,
// with enum_from_name); everywhere else a kind is this enum, so a misspelt kind is a compile
// error or exit 2.
#pragma once

#include "core/enum_names.hpp"
#include "core/types.hpp"

#include <cstddef>
#include <cstdint>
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
    std::string_view name;  // in discrepancies.jsonl, summary.json and `fuzz --fail-on`
    std::string_view meaning;
};

// The one table of kinds (a switch without default: core/enum_names.hpp). Values outside the
// enumerators give an empty name, which enum_values uses to count them.
constexpr DiscrepancyKindInfo discrepancy_kind_info(DiscrepancyKind k)
{
    switch (k) {
    case DiscrepancyKind::penetration: return {"penetration", "two non-adjacent triangles intersect"};
    case DiscrepancyKind::degenerate_triangle: return {"degenerate_triangle", "a zero-area triangle"};
    case DiscrepancyKind::missed_contact:
        return {"missed_contact", "a ground-truth contact absent from the engine's pairs"};
    case DiscrepancyKind::extra_contact: return {"extra_contact", "an engine pair that is not a ground-truth contact"};
    case DiscrepancyKind::duplicate_contact: return {"duplicate_contact", "a pair the engine returned more than once"};
    case DiscrepancyKind::proximity:
        return {"proximity", "a vertex-triangle or edge-edge pair closer than the thickness"};
    case DiscrepancyKind::crossing: return {"crossing", "a vertex or edge passes through the cloth within a substep"};
    case DiscrepancyKind::oracle_disagreement:
        return {"oracle_disagreement", "an inexact oracle disagrees with the exact answer"};
    case DiscrepancyKind::bound_violation: return {"bound_violation", "a particle outside its cluster's fixed sphere"};
    case DiscrepancyKind::non_finite: return {"non_finite", "NaN or Inf in the simulation state"};
    }
    return {};
}

constexpr std::string_view name_of(DiscrepancyKind k) { return discrepancy_kind_info(k).name; }

// How many kinds there are: the size of a per-kind table, indexed by the enumerator's value
// (enum_values checks at compile time that the enumerators are 0, 1, ..., n - 1).
inline constexpr std::size_t kDiscrepancyKindCount = enum_values<DiscrepancyKind>().size();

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
