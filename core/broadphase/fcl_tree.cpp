// FCL's DynamicAABBTreeCollisionManager (fcl 0.7) over one sphere of radius r/2 per particle:
// two such spheres' boxes overlap whenever the centres are closer than r on every axis, so every
// contact pair is reported; FCL is only the broad phase, the narrow test is closer_than. The
// radius is inflated by r 2^-30 plus two ulps of the largest coordinate, which covers FCL's
// rounding when it adds the radius to a translation.
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/geometry/exact_distance.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

#include <cstdlib>
#include <memory>

namespace fixdec::broadphase_backends {

namespace {

class FclTreeBroadphase final : public ScanningBroadphase {
public:
    std::string_view name() const override { return "fcl"; }

protected:
    void find(const BroadphaseInput& in, const InputScan& scan, std::vector<ParticlePair>& contacts,
              BroadphaseStats& stats) override
    {
        const Positions& x = *in.x;
        const double max_coordinate = scan.lo.cwiseAbs().cwiseMax(scan.hi.cwiseAbs()).maxCoeff();
        const double needed = 0.5 * in.thickness + in.thickness * 0x1p-30 + max_coordinate * 0x1p-50;

        // A larger sphere is still sound (only more overlaps): objects are rebuilt only for a new
        // particle count, a radius that no longer suffices, or one more than 1% too large. The
        // rebuilt radius allows the cloth to double its extent before the next rebuild.
        if (m_objects.size() != scan.count || needed > m_radius || m_radius > 1.01 * needed) {
            m_manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
            m_objects.clear();
            m_ids.resize(scan.count);
            m_radius = 0.5 * in.thickness + in.thickness * 0x1p-30 + 2.0 * max_coordinate * 0x1p-50;
            auto sphere = std::make_shared<fcl::Sphered>(m_radius);
            std::vector<fcl::CollisionObjectd*> raw;
            for (std::uint32_t p = 0; p < scan.count; ++p) {
                m_ids[p] = p;
                fcl::Transform3d tf = fcl::Transform3d::Identity();
                tf.translation() = x.col(p);
                m_objects.push_back(std::make_unique<fcl::CollisionObjectd>(sphere, tf));
                m_objects.back()->setUserData(&m_ids[p]);
                raw.push_back(m_objects.back().get());
            }
            m_manager->registerObjects(raw);
            m_manager->setup();
        } else {
            for (std::uint32_t p = 0; p < scan.count; ++p) {
                m_objects[p]->setTranslation(x.col(p));
                m_objects[p]->computeAABB();
            }
            m_manager->update();
        }

        CallbackData data{&in, &contacts, 0};
        m_manager->collide(&data, &FclTreeBroadphase::on_overlap);
        stats.candidates = data.candidates;
        m_sorter.sort(contacts, scan.count);
    }

private:
    struct CallbackData {
        const BroadphaseInput* in;
        std::vector<ParticlePair>* contacts;
        std::uint64_t candidates;
    };

    // Called by FCL once per overlapping box pair; returning false keeps the traversal going.
    static bool on_overlap(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* user)
    {
        auto& d = *static_cast<CallbackData*>(user);
        const std::uint32_t a = *static_cast<const std::uint32_t*>(o1->getUserData());
        const std::uint32_t b = *static_cast<const std::uint32_t*>(o2->getUserData());
        if (d.in->grid.are_neighbours(a, b, d.in->neighbour_rings)) return false;
        ++d.candidates;
        if (closer_than_in_range(d.in->x->col(a), d.in->x->col(b), d.in->thickness))
            d.contacts->push_back(make_pair_canonical(a, b));
        return false;
    }

    std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> m_manager;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> m_objects;
    std::vector<std::uint32_t> m_ids;
    double m_radius = -1.0;
    ContactSorter m_sorter;
};

}  // namespace

std::unique_ptr<Broadphase> make_fcl_tree(const BroadphaseConfig&) { return std::make_unique<FclTreeBroadphase>(); }

}  // namespace fixdec::broadphase_backends
