// The scalar twins of the SSE2 pair kernels (fixdec_kernels_sse2.hpp): one lane at a time, the
// same float operations in the same order (the build contracts no multiply-add), so the
// survivors, the hits (in the same order) and the candidate counts are identical.
// fixdec_kernels.hpp chooses one; tests/core/broadphase/fixdec_kernels_test.cpp compares them.
#pragma once

#include "core/broadphase/details/fixdec_constants.hpp"
#include "core/broadphase/details/fixdec_lanes.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace fixdec::broadphase_backends::fixdec_details {

struct ScalarKernels {
    static constexpr const char* kName = "scalar";

    static void prefetch(const void*) {}

    static void filter(Survivors& out, const TileLanes& t, float sx, float sy, float sz, const std::array<float, 3>& lo,
                       const std::array<float, 3>& hi, float cx, float cy, float cz, float radius_sq)
    {
        out.n = 0;
        const std::uint32_t end = (t.count + 3) / 4 * 4;  // padding slots always fail
        for (std::uint32_t u = 0; u < end; u += 4) {
            float xs[4], ys[4], zs[4];
            unsigned mask = 0;
            for (unsigned l = 0; l < 4; ++l) {
                const float x = t.x[u + l] + sx, y = t.y[u + l] + sy, z = t.z[u + l] + sz;
                xs[l] = x;
                ys[l] = y;
                zs[l] = z;
                const bool in = x >= lo[0] && x <= hi[0] && y >= lo[1] && y <= hi[1] && z >= lo[2] && z <= hi[2];
                const float ex = x - cx, ey = y - cy, ez = z - cz;
                const float d2 = ex * ex + ey * ey + ez * ez;
                if (in && d2 < radius_sq) mask |= 1u << l;
            }
            if (mask == 0) continue;
            for (unsigned lane = 0; lane < 4; lane += 2) {
                const unsigned alive = (mask >> lane) & 0x3u;
                if (alive != 0)
                    out.push_duo(xs + lane, ys + lane, zs + lane, t.gi + u + lane, t.gj + u + lane, t.slot + u + lane,
                                 alive);
            }
        }
    }

    template <class Hit>
    static void survivor_tests(const Survivors& outer, const Survivors& inner, DuoBoxes& bb, float limit, float reach,
                               bool neighbours, float rings, std::uint64_t& candidates, Hit&& hit)
    {
        const std::uint32_t duos = (inner.n + 1) / 2;
        const std::uint32_t padded_duos = (duos + 3) / 4 * 4;
        for (std::uint32_t b = 0; b < padded_duos; b += 4) {
            const std::uint32_t e = 2 * b;  // entries e .. e + 7, live bytes e / 4 and e / 4 + 1
            const unsigned live =
                e < inner.n ? (inner.live[e / 4] | (e + 4 < inner.n ? inner.live[e / 4 + 1] << 4 : 0u)) : 0u;
            const std::array<const float*, 3> src = {inner.x.data() + e, inner.y.data() + e, inner.z.data() + e};
            for (std::uint32_t d = 0; d < 4; ++d) {
                const bool even_live = (live >> (2 * d)) & 1u, odd_live = (live >> (2 * d + 1)) & 1u;
                const bool any_live = even_live || odd_live;
                float half_sq = 0.0f;
                for (int k = 0; k < 3; ++k) {
                    float ev = src[k][2 * d], od = src[k][2 * d + 1];
                    ev = even_live ? ev : od;
                    od = odd_live ? od : ev;
                    ev = any_live ? ev : kFar;
                    od = any_live ? od : kFar;
                    const float lo = min_ps(ev, od), hi = max_ps(ev, od);
                    bb.lo[k][b + d] = lo - reach;
                    bb.hi[k][b + d] = hi + reach;
                    bb.c[k][b + d] = 0.5f * (lo + hi);
                    const float ext = 0.5f * (hi - lo);
                    half_sq = half_sq + ext * ext;
                }
                const float up = 1.0f + 0x1p-20f;
                const float reach_sphere = std::sqrt(half_sq) * up + reach;
                bb.reach_sq[b + d] = any_live ? reach_sphere * reach_sphere * up : 0.0f;
            }
        }
        for (std::uint32_t u = 0; u < outer.n; ++u) {
            if (!((outer.live[u / 4] >> (u % 4)) & 1u)) continue;
            const float px = outer.x[u], py = outer.y[u], pz = outer.z[u];
            for (std::uint32_t b4 = 0; b4 < padded_duos; b4 += 4) {
                unsigned near = 0;
                for (std::uint32_t d = 0; d < 4; ++d) {
                    const std::uint32_t q = b4 + d;
                    if (!(px >= bb.lo[0][q] && px <= bb.hi[0][q] && py >= bb.lo[1][q] && py <= bb.hi[1][q] &&
                          pz >= bb.lo[2][q] && pz <= bb.hi[2][q]))
                        continue;
                    const float ex = px - bb.c[0][q], ey = py - bb.c[1][q], ez = pz - bb.c[2][q];
                    if (ex * ex + ey * ey + ez * ez < bb.reach_sq[q]) near |= 1u << d;
                }
                if (near == 0) continue;
                // Duos b4 .. b4 + 3 are the groups of four lanes from 2 b4 and 2 b4 + 4.
                for (unsigned h = 0; h < 2; ++h) {
                    const unsigned admitted = kDuoLanes[(near >> (2 * h)) & 0x3u];
                    if (admitted == 0) continue;
                    const std::uint32_t v = 2 * b4 + 4 * h;
                    const unsigned valid =
                        admitted & inner.live[v / 4] & (inner.n - v >= 4 ? 0xFu : (1u << (inner.n - v)) - 1u);
                    lane_tests(px, py, pz, outer.gi[u], outer.gj[u], &inner.x[v], &inner.y[v], &inner.z[v],
                               &inner.gi[v], &inner.gj[v], valid, neighbours, limit, rings, candidates,
                               [&](unsigned lane) { hit(outer.slot[u], inner.slot[v + lane]); });
                }
            }
        }
    }

    template <class Hit>
    static void tile_tests(const TileLanes& tile, const TileDuos& duos, float limit, float reach,
                           const std::uint8_t* lanes, std::uint64_t& candidates, Hit&& hit)
    {
        const std::uint32_t groups = (tile.count + 3) / 4;
        const float* duo = duos.boxes;
        const std::uint32_t stride = duos.stride;
        for (std::uint32_t u = 0; u < tile.count; ++u) {
            const std::uint8_t* row = lanes + static_cast<std::size_t>(u) * groups;
            const float qx = tile.x[u], qy = tile.y[u], qz = tile.z[u];
            // p in [lo - reach, hi + reach] as p + reach >= lo and p - reach <= hi.
            const float pxu = qx + reach, pyu = qy + reach, pzu = qz + reach;
            const float pxd = qx - reach, pyd = qy - reach, pzd = qz - reach;
            for (std::uint32_t g = 0; g < groups; g += 2) {
                const unsigned live0 = row[g];
                const unsigned live1 = g + 1 < groups ? row[g + 1] : 0u;
                if ((live0 | live1) == 0) continue;
                unsigned near = 0;
                for (std::uint32_t d = 0; d < 4; ++d) {
                    const std::uint32_t q = 2 * g + d;  // the four duos of groups g and g + 1
                    if (pxu >= duo[q] && pxd <= duo[3 * stride + q] && pyu >= duo[stride + q] &&
                        pyd <= duo[4 * stride + q] && pzu >= duo[2 * stride + q] && pzd <= duo[5 * stride + q])
                        near |= 1u << d;
                }
                if (near == 0) continue;
                for (unsigned h = 0; h < 2; ++h) {
                    const unsigned valid = kDuoLanes[(near >> (2 * h)) & 0x3u] & (h == 0 ? live0 : live1);
                    if (valid == 0) continue;
                    const std::uint32_t v = 4 * (g + h);
                    lane_tests(qx, qy, qz, 0.0f, 0.0f, tile.x + v, tile.y + v, tile.z + v, tile.gi + v, tile.gj + v,
                               valid, false, limit, 0.0f, candidates,
                               [&](unsigned lane) { hit(tile.slot + u, tile.slot + v + lane); });
                }
            }
        }
    }

private:
    // _mm_min_ps / _mm_max_ps: the second operand unless the first is strictly smaller (larger).
    static float min_ps(float a, float b) { return a < b ? a : b; }
    static float max_ps(float a, float b) { return a > b ? a : b; }

    // The lanes of `valid` of one group of four: counts the tested non-neighbour lanes and
    // reports the float hits (lane_hit(lane)) in lane order.
    template <class LaneHit>
    static void lane_tests(float px, float py, float pz, float pgi, float pgj, const float* x, const float* y,
                           const float* z, const float* gi, const float* gj, unsigned valid, bool neighbours,
                           float limit, float rings, std::uint64_t& candidates, LaneHit&& lane_hit)
    {
        for (unsigned lane = 0; lane < 4; ++lane) {
            if (!((valid >> lane) & 1u)) continue;
            if (neighbours && !(std::fabs(pgi - gi[lane]) > rings || std::fabs(pgj - gj[lane]) > rings)) continue;
            ++candidates;
            const float dx = px - x[lane], dy = py - y[lane], dz = pz - z[lane];
            if (dx * dx + dy * dy + dz * dz < limit) lane_hit(lane);
        }
    }
};

}  // namespace fixdec::broadphase_backends::fixdec_details
