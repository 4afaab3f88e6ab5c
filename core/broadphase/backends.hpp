// Constructors of the broad-phase backends, one per file, registered in broadphase_factory.cpp.
// Internal to core/broadphase: everything else goes through make_broadphase().
#pragma once

#include "core/broadphase/broadphase.hpp"

#include <memory>

namespace fixdec::broadphase_backends {

std::unique_ptr<Broadphase> make_brute(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_uniform_grid(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_spatial_hash(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_kdtree(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_fcl_tree(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_dbscan(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_fixdec_seed(const BroadphaseConfig& config);
std::unique_ptr<Broadphase> make_fixdec(const BroadphaseConfig& config);

} // namespace fixdec::broadphase_backends
