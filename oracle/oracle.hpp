// The oracle interface: judges one frame of cloth (positions + triangles + the engine's contact
// pairs). Exact backends (cgal, contacts, proximity) decide with exact predicates; inexact ones
// (fcl, ccd) are cross-checks whose disagreements with the exact answer are logged as
// `oracle_disagreement`, never as engine errors. oracle/ reads core/ data; core/ never includes
// oracle/.
#pragma once

#include "core/cloth/grid_topology.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::oracle {

struct FrameInput {
    int frame = 0;
    const Positions* x = nullptr;                        // 3 x N particle positions
    const std::vector<Triangle>* triangles = nullptr;    // #F triangles indexing into x
    double thickness = 0.0;                              // contact / proximity distance r
    // Particle-pair neighbour rule of the engine (grid cloth only; grid.nx == 0 for a mesh).
    GridTopology grid;
    int neighbour_rings = 2;
    // The engine's broad-phase contacts of this frame, sorted (nullptr: not compared).
    const std::vector<ParticlePair>* engine_contacts = nullptr;
};

// One reproducible record, written as a JSON line to discrepancies.jsonl.
struct Discrepancy {
    int frame = 0;
    std::string kind;      // penetration | missed_contact | proximity | oracle_disagreement | bound_violation
    std::string oracle;    // which oracle found it
    std::vector<std::int64_t> ids;   // triangle ids, particle ids, ... (documented per kind)
    std::vector<Vec3> coordinates;   // the vertices involved, written to 17 significant digits
    double distance = 0.0;           // the distance involved (or the margin of a disagreement)
    std::string detail;
};

struct FrameVerdict {
    std::uint64_t penetrations = 0;          // intersecting non-adjacent triangle pairs (cgal)
    std::uint64_t contacts = 0;              // ground-truth contact particle pairs (contacts)
    std::uint64_t missed_contacts = 0;       // ground-truth contacts absent from engine_contacts
    std::uint64_t proximity_pairs = 0;       // vertex-triangle + edge-edge pairs closer than r
    std::uint64_t oracle_disagreements = 0;  // inexact oracle vs exact answer
    std::vector<Discrepancy> discrepancies;
    void clear() { *this = FrameVerdict{}; }
};

class Oracle {
public:
    virtual ~Oracle() = default;
    virtual std::string_view name() const = 0;
    // Adds this oracle's counts and discrepancies to `verdict` (does not clear it).
    virtual void check(const FrameInput& in, FrameVerdict& verdict) = 0;
};

// names: cgal | contacts | proximity | fcl | ccd. Throws InputError for an unknown name.
std::unique_ptr<Oracle> make_oracle(const std::string& name);
const std::vector<std::string>& oracle_names();

} // namespace fixdec::oracle
