// Constructors of the broad-phase backends, one per file, registered in broadphase_factory.cpp.
// Internal to core/broadphase: everything else goes through make_broadphase().
#pragma once

#include "core/broadphase/broadphase.hpp"
#include "core/broadphase/input_scan.hpp"

#include <memory>

namespace fixdec::broadphase_backends {

// The common start of a backend that needs the validated input and its bounding box: clears the
// outputs, scans the input (InputError on malformed input) and calls find() only when a contact
// is possible (r > 0 and at least two particles).
class ScanningBroadphase : public Broadphase {
public:
    void find_contacts(const BroadphaseInput& in, std::vector<ParticlePair>& contacts, BroadphaseStats& stats) final
    {
        contacts.clear();
        stats = BroadphaseStats{};
        const InputScan scan = scan_input(in, name());
        if (!scan.any_contact_possible) return;
        find(in, scan, contacts, stats);
    }

protected:
    // `contacts` is empty and `stats` zero on entry.
    virtual void find(const BroadphaseInput& in, const InputScan& scan, std::vector<ParticlePair>& contacts,
                      BroadphaseStats& stats) = 0;
};

std::unique_ptr<Broadphase> make_brute(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_uniform_grid(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_spatial_hash(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_kdtree(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_fcl_tree(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_dbscan(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_fixdec_seed(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_fixdec(const BroadphaseConfig& config);

}  // namespace fixdec::broadphase_backends
