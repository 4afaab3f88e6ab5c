// FixDeC's pair kernels in SSE2, four float lanes at a time. Every function has a scalar twin in
// fixdec_kernels_scalar.hpp that gives the same survivors, hits (in the same order) and
// candidate counts; fixdec_kernels.hpp chooses one. See fixdec_kernels.hpp for the contract.
#pragma once

#if defined(__SSE2__)

#include "core/broadphase/details/fixdec_constants.hpp"
#include "core/broadphase/details/fixdec_lanes.hpp"

#include <emmintrin.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

namespace fixdec::broadphase_backends::fixdec_details {

struct Sse2Kernels {
    static constexpr const char* kName = "sse2";

    static void prefetch(const void* p) { _mm_prefetch(static_cast<const char*>(p), _MM_HINT_T0); }

    static void filter(Survivors& out, const TileLanes& t, float sx, float sy, float sz, const std::array<float, 3>& lo,
                       const std::array<float, 3>& hi, float cx, float cy, float cz, float radius_sq)
    {
        out.n = 0;
        const std::uint32_t end = (t.count + 3) / 4 * 4;  // padding slots always fail
        const __m128 vsx = _mm_set1_ps(sx), vsy = _mm_set1_ps(sy), vsz = _mm_set1_ps(sz);
        const __m128 vcx = _mm_set1_ps(cx), vcy = _mm_set1_ps(cy), vcz = _mm_set1_ps(cz);
        const __m128 lox = _mm_set1_ps(lo[0]), loy = _mm_set1_ps(lo[1]), loz = _mm_set1_ps(lo[2]);
        const __m128 hix = _mm_set1_ps(hi[0]), hiy = _mm_set1_ps(hi[1]), hiz = _mm_set1_ps(hi[2]);
        const __m128 vr = _mm_set1_ps(radius_sq);
        for (std::uint32_t u = 0; u < end; u += 4) {
            const __m128 x = _mm_add_ps(_mm_loadu_ps(t.x + u), vsx);
            const __m128 y = _mm_add_ps(_mm_loadu_ps(t.y + u), vsy);
            const __m128 z = _mm_add_ps(_mm_loadu_ps(t.z + u), vsz);
            __m128 in = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(x, lox), _mm_cmple_ps(x, hix)),
                                   _mm_and_ps(_mm_cmpge_ps(y, loy), _mm_cmple_ps(y, hiy)));
            in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(z, loz), _mm_cmple_ps(z, hiz)));
            const __m128 ex = _mm_sub_ps(x, vcx), ey = _mm_sub_ps(y, vcy), ez = _mm_sub_ps(z, vcz);
            const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ex, ex), _mm_mul_ps(ey, ey)), _mm_mul_ps(ez, ez));
            const auto mask = static_cast<unsigned>(_mm_movemask_ps(_mm_and_ps(in, _mm_cmplt_ps(d2, vr))));
            if (mask == 0) continue;
            // Both duos of the group written at the end of the list without a branch; the end
            // advances past a duo only when one of its members survived.
            const __m128 gi = _mm_loadu_ps(t.gi + u), gj = _mm_loadu_ps(t.gj + u);
            const __m128i slots =
                _mm_add_epi32(_mm_set1_epi32(static_cast<int>(t.slot + u)), _mm_set_epi32(3, 2, 1, 0));
            for (unsigned lane = 0; lane < 4; lane += 2) {
                const unsigned alive = (mask >> lane) & 0x3u;
                const std::uint32_t n = out.n;
                const auto bits = static_cast<std::uint8_t>(alive << (n % 4));
                out.live[n / 4] = static_cast<std::uint8_t>((n % 4 == 0 ? 0u : out.live[n / 4]) | bits);
                if (lane == 0) {
                    _mm_storel_pi(reinterpret_cast<__m64*>(&out.x[n]), x);
                    _mm_storel_pi(reinterpret_cast<__m64*>(&out.y[n]), y);
                    _mm_storel_pi(reinterpret_cast<__m64*>(&out.z[n]), z);
                    _mm_storel_pi(reinterpret_cast<__m64*>(&out.gi[n]), gi);
                    _mm_storel_pi(reinterpret_cast<__m64*>(&out.gj[n]), gj);
                    _mm_storel_epi64(reinterpret_cast<__m128i*>(&out.slot[n]), slots);
                } else {
                    _mm_storeh_pi(reinterpret_cast<__m64*>(&out.x[n]), x);
                    _mm_storeh_pi(reinterpret_cast<__m64*>(&out.y[n]), y);
                    _mm_storeh_pi(reinterpret_cast<__m64*>(&out.z[n]), z);
                    _mm_storeh_pi(reinterpret_cast<__m64*>(&out.gi[n]), gi);
                    _mm_storeh_pi(reinterpret_cast<__m64*>(&out.gj[n]), gj);
                    _mm_storel_epi64(reinterpret_cast<__m128i*>(&out.slot[n]), _mm_unpackhi_epi64(slots, slots));
                }
                out.n = n + (alive != 0 ? 2u : 0u);
            }
        }
    }

    template <class Hit>
    static void survivor_tests(const Survivors& outer, const Survivors& inner, DuoBoxes& bb, float limit, float reach,
                               bool neighbours, float rings, std::uint64_t& candidates, Hit&& hit)
    {
        const std::uint32_t duos = (inner.n + 1) / 2;
        const std::uint32_t padded_duos = (duos + 3) / 4 * 4;
        // Four duos at a time: the even and odd entries of eight, a dead entry replaced by its
        // partner (so a duo with one live member is that point), both dead (or padding) far away.
        // The sphere radius is the half diagonal, in float; the factor 1 + 2^-20 covers its
        // rounding, and the reach (1 + delta) the float error of the centre and of the test.
        const __m128 vreach = _mm_set1_ps(reach);
        const __m128 half = _mm_set1_ps(0.5f);
        const __m128 up = _mm_set1_ps(1.0f + 0x1p-20f);
        const __m128 far = _mm_set1_ps(kFar);
        for (std::uint32_t b = 0; b < padded_duos; b += 4) {
            const std::uint32_t e = 2 * b;  // entries e .. e + 7, live bytes e / 4 and e / 4 + 1
            const unsigned live =
                e < inner.n ? (inner.live[e / 4] | (e + 4 < inner.n ? inner.live[e / 4 + 1] << 4 : 0u)) : 0u;
            const __m128 even_live = lane_mask(live & 1u, (live >> 2) & 1u, (live >> 4) & 1u, (live >> 6) & 1u);
            const __m128 odd_live = lane_mask((live >> 1) & 1u, (live >> 3) & 1u, (live >> 5) & 1u, (live >> 7) & 1u);
            const __m128 any_live = _mm_or_ps(even_live, odd_live);
            const std::array<const float*, 3> src = {inner.x.data() + e, inner.y.data() + e, inner.z.data() + e};
            __m128 lo[3], hi[3];
            __m128 half_sq = _mm_setzero_ps();
            for (int k = 0; k < 3; ++k) {
                const __m128 first = _mm_loadu_ps(src[k]), second = _mm_loadu_ps(src[k] + 4);
                __m128 ev = _mm_shuffle_ps(first, second, _MM_SHUFFLE(2, 0, 2, 0));
                __m128 od = _mm_shuffle_ps(first, second, _MM_SHUFFLE(3, 1, 3, 1));
                ev = _mm_or_ps(_mm_and_ps(even_live, ev), _mm_andnot_ps(even_live, od));
                od = _mm_or_ps(_mm_and_ps(odd_live, od), _mm_andnot_ps(odd_live, ev));
                ev = _mm_or_ps(_mm_and_ps(any_live, ev), _mm_andnot_ps(any_live, far));
                od = _mm_or_ps(_mm_and_ps(any_live, od), _mm_andnot_ps(any_live, far));
                lo[k] = _mm_min_ps(ev, od);
                hi[k] = _mm_max_ps(ev, od);
                _mm_storeu_ps(&bb.lo[k][b], _mm_sub_ps(lo[k], vreach));
                _mm_storeu_ps(&bb.hi[k][b], _mm_add_ps(hi[k], vreach));
                _mm_storeu_ps(&bb.c[k][b], _mm_mul_ps(half, _mm_add_ps(lo[k], hi[k])));
                const __m128 ext = _mm_mul_ps(half, _mm_sub_ps(hi[k], lo[k]));
                half_sq = _mm_add_ps(half_sq, _mm_mul_ps(ext, ext));
            }
            const __m128 reach_sphere = _mm_add_ps(_mm_mul_ps(_mm_sqrt_ps(half_sq), up), vreach);
            const __m128 reach_sq = _mm_mul_ps(_mm_mul_ps(reach_sphere, reach_sphere), up);
            _mm_storeu_ps(&bb.reach_sq[b], _mm_and_ps(any_live, reach_sq));
        }
        const __m128 vlimit = _mm_set1_ps(limit);
        const __m128 vrings = _mm_set1_ps(rings);
        // Long inner lists (dense cloth) have the box and sphere tests of all their duo groups
        // done without a branch and the admitted duos' bits gathered, since there the box test
        // passes too often to be predicted; short ones (layered cloth) branch on each group,
        // which skips most sphere tests (measured: 0.84-0.87x the time on the crumpled ball,
        // 1.07x on the accordion if it were used there). The hits and their order are the same.
        const bool gather = padded_duos >= 16;
        for (std::uint32_t u = 0; u < outer.n; ++u) {
            if (!((outer.live[u / 4] >> (u % 4)) & 1u)) continue;
            const __m128 px = _mm_set1_ps(outer.x[u]), py = _mm_set1_ps(outer.y[u]), pz = _mm_set1_ps(outer.z[u]);
            const __m128 pgi = _mm_set1_ps(outer.gi[u]), pgj = _mm_set1_ps(outer.gj[u]);
            // The lanes of group v (duos v / 2 and v / 2 + 1) admitted by the two bits `two`.
            const auto group = [&](std::uint32_t v, unsigned two) {
                const unsigned admitted = kDuoLanes[two];
                const unsigned valid =
                    admitted & inner.live[v / 4] & (inner.n - v >= 4 ? 0xFu : (1u << (inner.n - v)) - 1u);
                lane_tests(px, py, pz, pgi, pgj, &inner.x[v], &inner.y[v], &inner.z[v], &inner.gi[v], &inner.gj[v],
                           valid, neighbours, vlimit, vrings, candidates,
                           [&](unsigned lane) { hit(outer.slot[u], inner.slot[v + lane]); });
            };
            if (!gather) {
                for (std::uint32_t b4 = 0; b4 < padded_duos; b4 += 4) {
                    __m128 in = box_test(px, py, pz, bb, b4);
                    if (_mm_movemask_ps(in) == 0) continue;
                    in = _mm_and_ps(in, sphere_test(px, py, pz, bb, b4));
                    const auto near = static_cast<unsigned>(_mm_movemask_ps(in));
                    // Duos b4 .. b4 + 3 are the groups of four lanes from 2 b4 and 2 b4 + 4.
                    for (unsigned h = 0; h < 2; ++h)
                        if (((near >> (2 * h)) & 0x3u) != 0) group(2 * b4 + 4 * h, (near >> (2 * h)) & 0x3u);
                }
                continue;
            }
            for (std::uint32_t chunk = 0; chunk < padded_duos; chunk += 64) {  // 64 duos a chunk
                const std::uint32_t chunk_end = std::min(padded_duos, chunk + 64);
                std::uint64_t near = 0;
                for (std::uint32_t b4 = chunk; b4 < chunk_end; b4 += 4) {
                    const __m128 in = _mm_and_ps(box_test(px, py, pz, bb, b4), sphere_test(px, py, pz, bb, b4));
                    near |= static_cast<std::uint64_t>(_mm_movemask_ps(in)) << (b4 - chunk);
                }
                // Duos 2h and 2h + 1 of the chunk are the group of four lanes from 2 (chunk + 2h).
                while (near != 0) {
                    const unsigned first = static_cast<unsigned>(std::countr_zero(near)) & ~1u;
                    const auto two = static_cast<unsigned>((near >> first) & 0x3u);
                    near &= ~(std::uint64_t{3} << first);
                    group(2 * (chunk + first), two);
                }
            }
        }
    }

    template <class Hit>
    static void tile_tests(const TileLanes& tile, const TileDuos& duos, float limit, float reach,
                           const std::uint8_t* lanes, std::uint64_t& candidates, Hit&& hit)
    {
        const float* ix = tile.x;
        const float* iy = tile.y;
        const float* iz = tile.z;
        const std::uint32_t groups = (tile.count + 3) / 4;
        const float* duo = duos.boxes;
        const std::uint32_t stride = duos.stride;
        const __m128 vlimit = _mm_set1_ps(limit);
        const __m128 vrings = _mm_set1_ps(0.0f);  // unused: no neighbour lanes are tested
        const __m128 zero = _mm_setzero_ps();
        const std::uint32_t duo_end = (groups + 1) / 2 * 4;  // whole groups of four duos
        for (std::uint32_t u = 0; u < tile.count; ++u) {
            const std::uint8_t* row = lanes + static_cast<std::size_t>(u) * groups;
            const float qx = ix[u], qy = iy[u], qz = iz[u];
            const __m128 px = _mm_set1_ps(qx), py = _mm_set1_ps(qy), pz = _mm_set1_ps(qz);
            // p in [lo - reach, hi + reach] as p + reach >= lo and p - reach <= hi.
            const __m128 pxu = _mm_set1_ps(qx + reach), pyu = _mm_set1_ps(qy + reach), pzu = _mm_set1_ps(qz + reach);
            const __m128 pxd = _mm_set1_ps(qx - reach), pyd = _mm_set1_ps(qy - reach), pzd = _mm_set1_ps(qz - reach);
            // u's row admits only slots after u: the groups before u's own hold no lane. Up to 64
            // duos at a time, the box tests without a branch, then only the admitted duos' lanes.
            for (std::uint32_t chunk = (u / 8) * 4; chunk < duo_end; chunk += 64) {
                const std::uint32_t chunk_end = std::min(duo_end, chunk + 64);
                std::uint64_t near = 0;
                for (std::uint32_t q = chunk; q < chunk_end; q += 4) {  // the four duos of groups q / 2, q / 2 + 1
                    __m128 in = _mm_and_ps(_mm_cmpge_ps(pxu, _mm_loadu_ps(duo + q)),
                                           _mm_cmple_ps(pxd, _mm_loadu_ps(duo + 3 * stride + q)));
                    in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(pyu, _mm_loadu_ps(duo + stride + q)),
                                                   _mm_cmple_ps(pyd, _mm_loadu_ps(duo + 4 * stride + q))));
                    in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(pzu, _mm_loadu_ps(duo + 2 * stride + q)),
                                                   _mm_cmple_ps(pzd, _mm_loadu_ps(duo + 5 * stride + q))));
                    near |= static_cast<std::uint64_t>(_mm_movemask_ps(in)) << (q - chunk);
                }
                while (near != 0) {
                    const unsigned first = static_cast<unsigned>(std::countr_zero(near)) & ~1u;
                    const std::uint32_t g = (chunk + first) / 2;
                    const unsigned valid = kDuoLanes[(near >> first) & 0x3u] & row[g];
                    near &= ~(std::uint64_t{3} << first);
                    if (valid == 0) continue;
                    const std::uint32_t v = 4 * g;
                    lane_tests(px, py, pz, zero, zero, ix + v, iy + v, iz + v, tile.gi + v, tile.gj + v, valid, false,
                               vlimit, vrings, candidates,
                               [&](unsigned lane) { hit(tile.slot + u, tile.slot + v + lane); });
                }
            }
        }
    }

private:
    // Point p inside the boxes of duos b4 .. b4 + 3 (inflated by the reach), and inside their
    // spheres (the same), as lane masks.
    static __m128 box_test(__m128 px, __m128 py, __m128 pz, const DuoBoxes& bb, std::uint32_t b4)
    {
        __m128 in =
            _mm_and_ps(_mm_cmpge_ps(px, _mm_loadu_ps(&bb.lo[0][b4])), _mm_cmple_ps(px, _mm_loadu_ps(&bb.hi[0][b4])));
        in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(py, _mm_loadu_ps(&bb.lo[1][b4])),
                                       _mm_cmple_ps(py, _mm_loadu_ps(&bb.hi[1][b4]))));
        return _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(pz, _mm_loadu_ps(&bb.lo[2][b4])),
                                         _mm_cmple_ps(pz, _mm_loadu_ps(&bb.hi[2][b4]))));
    }
    static __m128 sphere_test(__m128 px, __m128 py, __m128 pz, const DuoBoxes& bb, std::uint32_t b4)
    {
        const __m128 ex = _mm_sub_ps(px, _mm_loadu_ps(&bb.c[0][b4]));
        const __m128 ey = _mm_sub_ps(py, _mm_loadu_ps(&bb.c[1][b4]));
        const __m128 ez = _mm_sub_ps(pz, _mm_loadu_ps(&bb.c[2][b4]));
        const __m128 e2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ex, ex), _mm_mul_ps(ey, ey)), _mm_mul_ps(ez, ez));
        return _mm_cmplt_ps(e2, _mm_loadu_ps(&bb.reach_sq[b4]));
    }

    // All-ones lanes where the flag is set.
    static __m128 lane_mask(unsigned l0, unsigned l1, unsigned l2, unsigned l3)
    {
        return _mm_castsi128_ps(
            _mm_set_epi32(-static_cast<int>(l3), -static_cast<int>(l2), -static_cast<int>(l1), -static_cast<int>(l0)));
    }

    // One distance test of an outer point against a group of four inner lanes (coordinates from
    // x, y, z, grid coordinates from gi, gj), the lanes of `valid` only: counts the tested
    // non-neighbour lanes and reports the float hits (lane_hit(lane)) in lane order.
    template <class LaneHit>
    static void lane_tests(__m128 px, __m128 py, __m128 pz, __m128 pgi, __m128 pgj, const float* x, const float* y,
                           const float* z, const float* gi, const float* gj, unsigned valid, bool neighbours,
                           __m128 vlimit, __m128 vrings, std::uint64_t& candidates, LaneHit&& lane_hit)
    {
        const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
        const __m128 dx = _mm_sub_ps(px, _mm_loadu_ps(x));
        const __m128 dy = _mm_sub_ps(py, _mm_loadu_ps(y));
        const __m128 dz = _mm_sub_ps(pz, _mm_loadu_ps(z));
        const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
        __m128 hit = _mm_cmplt_ps(d2, vlimit);
        if (neighbours) {
            const __m128 adi = _mm_and_ps(_mm_sub_ps(pgi, _mm_loadu_ps(gi)), abs_mask);
            const __m128 adj = _mm_and_ps(_mm_sub_ps(pgj, _mm_loadu_ps(gj)), abs_mask);
            const __m128 apart = _mm_or_ps(_mm_cmpgt_ps(adi, vrings), _mm_cmpgt_ps(adj, vrings));
            candidates += kPopcount4[static_cast<unsigned>(_mm_movemask_ps(apart)) & valid];
            hit = _mm_and_ps(hit, apart);
        } else {
            candidates += kPopcount4[valid];
        }
        unsigned mask = static_cast<unsigned>(_mm_movemask_ps(hit)) & valid;
        while (mask != 0) {
            const unsigned lane = static_cast<unsigned>(std::countr_zero(mask));
            mask &= mask - 1;
            lane_hit(lane);
        }
    }
};

}  // namespace fixdec::broadphase_backends::fixdec_details

#endif
