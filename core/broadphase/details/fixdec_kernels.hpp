// FixDeC's pair kernels behind one interface and one switch (as Tight-Inclusion keeps its SIMD
// kernels behind avx.hpp): `Kernels` is the SSE2 set where the target has SSE2 (every x86-64),
// else the scalar twins, which give identical survivors, hits and candidate counts. Defining
// FIXDEC_SCALAR_KERNELS selects the twins on any target (to compare whole runs).
//
// filter(out, tile, s, lo, hi, c, radius_sq): the members of `tile`, shifted by s into the pair's
//   frame, inside the box [lo, hi] and closer than sqrt(radius_sq) to c, kept in duos (a member's
//   duo partner joins it, marked dead).
// survivor_tests(outer, inner, duos, limit, reach, neighbours, rings, candidates, hit): every
//   live (outer, inner) pair whose float squared distance is below `limit` goes to
//   hit(outer_slot, inner_slot). The inner list (padded to a multiple of four) is cut into its
//   duos, each bounded by the box of its live members and the sphere around that box, both
//   inflated by the reach; the outer point is tested against four duos at once, and a duo's live
//   lanes are distance-tested only when the point lies in both. With `neighbours`, lanes whose
//   grid coordinates are within `rings` are skipped. candidates counts the distance-tested
//   non-neighbour lanes; the box and sphere tests are not pair tests.
//   (The SSE2 kernel tests a point against every group of four duos without a branch and gathers
//   the admitted ones in a 64-bit mask when the inner list has 16 duos or more, as tile_tests always
//   does; the lanes tested, the hits and their order do not depend on it.)
// tile_tests(tile, duos, limit, reach, lanes, candidates, hit): a tile against itself: member u
//   against the tile's own duo boxes inflated by the reach, only the lanes of u's row of `lanes`
//   (TileShape::lanes: the later slots farther apart than the rings).
#pragma once

#include "core/broadphase/details/fixdec_kernels_scalar.hpp"
#include "core/broadphase/details/fixdec_kernels_sse2.hpp"

namespace fixdec::broadphase_backends::fixdec_details {

#if defined(__SSE2__) && !defined(FIXDEC_SCALAR_KERNELS)
using Kernels = Sse2Kernels;
#else
using Kernels = ScalarKernels;
#endif

}  // namespace fixdec::broadphase_backends::fixdec_details
