// Brute force: every non-neighbour pair is tested (the reference of every other backend).
#include "core/broadphase/backends.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/geometry/exact_distance.hpp"

#include <algorithm>

namespace fixdec::broadphase_backends {

namespace {

class BruteBroadphase final : public ScanningBroadphase {
public:
    std::string_view name() const override { return "brute"; }

protected:
    void find(const BroadphaseInput& in, const InputScan& /*scan*/, std::vector<ParticlePair>& contacts,
              BroadphaseStats& stats) override
    {
        const Positions& x = *in.x;
        const int nx = in.grid.nx;
        const int ny = in.grid.ny;
        const int rings = in.neighbour_rings;
        const double r = in.thickness;
        // Pairs (a, b) with a < b in index order; b runs over the rows from a's row on, skipping
        // the column window of a's neighbours in rows within the rings. Emitted in sorted order.
        for (int ja = 0; ja < ny; ++ja)
            for (int ia = 0; ia < nx; ++ia) {
                const std::uint32_t a = in.grid.index(ia, ja);
                const Vec3 pa = x.col(a);
                for (int jb = ja; jb < ny; ++jb) {
                    const bool near_row = jb - ja <= rings;
                    const int skip_lo = near_row ? std::max(0, ia - rings) : nx;
                    const int skip_hi = near_row ? std::min(nx - 1, ia + rings) : nx;
                    const int first = jb == ja ? ia + 1 : 0;
                    for (int ib = first; ib < nx; ++ib) {
                        if (ib >= skip_lo && ib <= skip_hi) {
                            ib = skip_hi;
                            continue;
                        }
                        const std::uint32_t b = in.grid.index(ib, jb);
                        ++stats.candidates;
                        if (closer_than_in_range(pa, x.col(b), r)) contacts.push_back({a, b});
                    }
                }
            }
    }
};

}  // namespace

std::unique_ptr<Broadphase> make_brute(const BroadphaseConfig&) { return std::make_unique<BruteBroadphase>(); }

}  // namespace fixdec::broadphase_backends
