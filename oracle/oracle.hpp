// The oracle interface: judges one frame of cloth (positions + triangles + the engine's contact
// pairs). Exact backends (cgal, contacts, proximity) decide with exact predicates; inexact ones
// (fcl, libccd) are cross-checks whose disagreements with the exact answer are logged as
// `oracle_disagreement`, never as engine errors. oracle/ reads core/ data; core/ never includes
// oracle/.
#pragma once

#include "core/cloth/grid_topology.hpp"
#include "core/types.hpp"
#include "oracle/discrepancy.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fixdec::oracle {

struct FrameInput {
    int frame = 0;
    const Positions* x = nullptr;                      // 3 x N particle positions
    const std::vector<Triangle>* triangles = nullptr;  // #F triangles indexing into x
    double thickness = 0.0;                            // contact / proximity distance r
    // Particle-pair neighbour rule of the engine (grid cloth only; grid.nx == 0 for a mesh).
    GridTopology grid;
    int neighbour_rings = 2;
    // The engine's broad-phase contacts of this frame, in any order and orientation, copies
    // included (nullptr: not compared).
    const std::vector<ParticlePair>* engine_contacts = nullptr;
    // -1: the end-of-frame configuration; else the substep whose detection is judged
    // (check_detection), and engine_contacts are that detection's pairs as returned.
    int substep = -1;
};

// One substep's linear trajectory x(t) = (1 - t) x_start + t x_end, t in [0, 1].
struct SubstepInput {
    int frame = 0;    // 1-based frame being stepped
    int substep = 0;  // 0 .. substeps-1
    const Positions* x_start = nullptr;
    const Positions* x_end = nullptr;
    const std::vector<Triangle>* triangles = nullptr;
    double thickness = 0.0;
};

// What an oracle counts. A metric that no enabled oracle counts is "not measured": null in
// summary.json, empty in frames.csv, never 0; a gate on it is a usage error.
enum class Metric : std::uint8_t {
    penetrations,          // cgal
    contacts,              // contacts (ground-truth pairs at the end of the frame)
    missed_contacts,       // contacts
    extra_contacts,        // contacts
    duplicate_contacts,    // contacts
    proximity_pairs,       // proximity
    crossings,             // continuous
    oracle_disagreements,  // fcl, libccd
};

struct FrameVerdict {
    std::uint64_t penetrations = 0;          // intersecting non-adjacent triangle pairs (cgal)
    std::uint64_t contacts = 0;              // ground-truth contact particle pairs (contacts)
    std::uint64_t missed_contacts = 0;       // ground-truth contacts absent from engine_contacts
    std::uint64_t extra_contacts = 0;        // engine pairs that are no ground-truth contact
    std::uint64_t duplicate_contacts = 0;    // pairs an engine detection returned more than once
    std::uint64_t detections_judged = 0;     // engine detections compared with the ground truth
    std::uint64_t proximity_pairs = 0;       // vertex-triangle + edge-edge pairs closer than r
    std::uint64_t crossings = 0;             // vertex-face + edge-edge crossings within substeps
    std::uint64_t oracle_disagreements = 0;  // inexact oracle vs exact answer
    std::vector<Discrepancy> discrepancies;
    void clear() { *this = FrameVerdict{}; }
};

class Oracle {
public:
    virtual ~Oracle() = default;
    virtual std::string_view name() const = 0;
    // The metrics this oracle's checks count (the others stay "not measured" unless another
    // enabled oracle counts them).
    virtual std::vector<Metric> measures() const = 0;
    // Adds this oracle's counts and discrepancies to `verdict` (does not clear it). Called on
    // the end-of-frame configuration.
    virtual void check(const FrameInput& in, FrameVerdict& verdict) = 0;
    // true: check_substep is called after every substep of every frame.
    virtual bool judges_substeps() const { return false; }
    virtual void check_substep(const SubstepInput&, FrameVerdict&) {}
    // true: check_detection can judge a broad-phase call inside a substep (in.substep >= 0,
    // in.engine_contacts as the broad phase returned them); the run calls it for every call when
    // asked to judge every detection.
    virtual bool judges_detections() const { return false; }
    virtual void check_detection(const FrameInput&, FrameVerdict&) {}
};

// How an oracle may run, from the run's settings.
struct OracleOptions {
    // Threads of one check (the run's --threads, the self_collision effect's `threads`); the
    // exact oracles cgal and contacts spread their work over them and give the same verdict,
    // records in the same order, for every count. The other oracles do not read it.
    int threads = 1;
};

// names: cgal | contacts | proximity | fcl | libccd | continuous. Throws InputError for an
// unknown name or options.threads < 1.
std::unique_ptr<Oracle> make_oracle(const std::string& name, const OracleOptions& options = {});
const std::vector<std::string>& oracle_names();

}  // namespace fixdec::oracle
