// FixDeC, engineered (the engine's default backend). It keeps the seed's idea, fixed spheres over
// grid patches whose size the spring bound controls, and makes it exact and fast
// (design/measurements.md "What made a FixDeC-style cull fast"):
//
// Tiles. Odd (2k+1) x (2k+1) tiles partition the grid (the last row/column of tiles is clipped);
// each tile's sphere is centred on its middle particle. Every member lies within Chebyshev
// distance k of the centre, hence within k * SL_max while strain limiting holds.
//
// Radius. "fixed": R = k * SL_max (seed Fig. 6). "tight": R = the largest member-centre distance,
// measured in the same pass as the bound check. A member beyond k * SL_max is a bound violation
// (counted in both modes); in fixed mode the sphere of a violating tile grows to its measured
// radius, so both modes stay exact even when strain limiting fails; tight mode does not depend on
// SL_max at all.
//
// Tile pairs. Tile centres go into a sorted-key uniform grid of cell 2 R_max + r, so overlapping
// spheres (|ca - cb| < Ra + Rb + r) are found among neighbouring cells, not by an all-pairs test.
// Tiles with a radius above k * SL_max (violations) are tested against every tile instead, so one
// stretched tile cannot coarsen the grid for all others.
//
// Pair tests. For an overlapping pair, each side's members are first filtered against the other
// tile's sphere and bounding box, both inflated by r; only survivors are pair-tested, four at a
// time in float SSE2 on tile-local coordinates (units of r) with a conservative margin, and the
// float hits are decided by the exact closer_than. Inside one tile the non-neighbour pairs are
// always tested (a tile can fold onto itself). candidates counts the float pair tests.
//
// Float soundness. Local coordinates are (x - c) / r rounded to float, relative error <= 2^-23.9
// of the tile radius. Let S = Ra/r + Rb/r + 1 (<= 2^40, else the tile pair runs in double). Every
// float quantity of a pair kernel is at most 3S in magnitude and carries an absolute error below
// 2^-21 S; all thresholds are widened by delta = 2^-16 S (16x that), so a float test never
// rejects what the exact test would accept.
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/broadphase/sorted_cell_grid.hpp"
#include "core/geometry/exact_distance.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>

namespace fixdec::broadphase_backends {

namespace {

constexpr float kFar = 1e18f;             // padding coordinate: fails every float test
constexpr double kWideTile = 0x1p+40;     // R / r above this: the tile's pairs run in double
constexpr double kRadiusInflation = 1.0 + 0x1p-40;

float to_float(double v)
{
    // Clamped first: only tiles with |v| <= 2^40 use their float coordinates, and the clamp
    // keeps the conversion of the others defined.
    return static_cast<float>(std::clamp(v, -0x1p+100, 0x1p+100));
}

float round_up_float(double v)
{
    const float f = static_cast<float>(v);
    return static_cast<double>(f) >= v ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}

struct Tile {
    Vec3 c = Vec3::Zero();       // centre particle's position
    double radius = 0.0;         // sphere radius (absolute), an upper bound of every member distance
    float rn = 0.0f;             // radius / r, rounded up
    std::array<float, 3> lo{}, hi{};  // bounding box of the members' local coordinates (units of r)
    std::uint32_t slot = 0;      // first member slot
    std::uint32_t count = 0;
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0;  // inclusive grid ranges
    std::uint32_t shape = 0;     // index into the self-pair lists
    bool wide = false;
    bool big = false;            // radius above k * SL_max: tested against every tile
};

// Filtered members of one side of a tile pair, local coordinates relative to the first tile.
struct Survivors {
    std::vector<float> x, y, z, gi, gj;
    std::vector<std::uint32_t> id;
    std::uint32_t n = 0;

    void reserve(std::size_t cap)
    {
        for (auto* v : {&x, &y, &z, &gi, &gj})
            if (v->size() < cap) v->resize(cap);
        if (id.size() < cap) id.resize(cap);
    }
    void push(float px, float py, float pz, float pgi, float pgj, std::uint32_t pid)
    {
        x[n] = px;
        y[n] = py;
        z[n] = pz;
        gi[n] = pgi;
        gj[n] = pgj;
        id[n] = pid;
        ++n;
    }
    // Pads to a multiple of 4 with lanes that fail every distance test.
    void pad()
    {
        for (std::uint32_t k = n; k % 4 != 0; ++k) {
            x[k] = y[k] = z[k] = kFar;
            gi[k] = gj[k] = -kFar;
            id[k] = 0;
        }
    }
};

struct ThreadState {
    Survivors fa, fb;
    std::vector<ParticlePair> contacts;
    std::uint64_t candidates = 0;
};

class FixdecBroadphase final : public Broadphase {
public:
    explicit FixdecBroadphase(const BroadphaseConfig& config) : m_k(config.k), m_threads(config.threads)
    {
        if (m_k < 1 || m_k > 100) throw InputError("fixdec: k must be in [1, 100]");
        if (config.radius_mode == "tight")
            m_tight = true;
        else if (config.radius_mode == "fixed")
            m_tight = false;
        else
            throw InputError("fixdec: radius_mode must be 'fixed' or 'tight' (got '" + config.radius_mode + "')");
        if (m_threads < 1) throw InputError("fixdec: threads must be >= 1");
        if (m_threads > 1) m_arena = std::make_unique<tbb::task_arena>(m_threads);
    }

    std::string_view name() const override { return "fixdec"; }

    void find_contacts(const BroadphaseInput& in, std::vector<ParticlePair>& contacts,
                       BroadphaseStats& stats) override
    {
        contacts.clear();
        stats = BroadphaseStats{};
        const InputScan scan = scan_input(in, name());
        if (!std::isfinite(in.max_spring_length) || in.max_spring_length < 0.0)
            throw InputError("fixdec: max_spring_length must be finite and >= 0");
        if (in.grid.nx > (1 << 24) || in.grid.ny > (1 << 24))
            throw InputError("fixdec: grids wider than 2^24 particles are not supported");
        if (!scan.any_contact_possible) return;
        m_in = &in;
        m_r = in.thickness;
        m_inv_r = 1.0 / m_r;
        m_fixed_radius = m_k * in.max_spring_length;

        layout_tiles(in.grid);
        run([&] { measure_tiles(); });
        stats.clusters = m_tiles.size();
        for (std::uint32_t v : m_tile_violations) stats.bound_violations += v;

        collect_tile_pairs();
        for (std::size_t t = 0; t < m_tiles.size(); ++t)
            if (!m_border[t]) stats.noise_points += m_tiles[t].count;
            else ++stats.border_clusters;

        run([&] { process_pairs(); });
        std::size_t total = 0;
        for (const ThreadState* s : m_view) total += s->contacts.size();
        contacts.reserve(total);
        for (const ThreadState* s : m_view) {
            contacts.insert(contacts.end(), s->contacts.begin(), s->contacts.end());
            stats.candidates += s->candidates;
        }
        m_sorter.sort(contacts, scan.count);
    }

private:
    template <class F>
    void run(F&& f)
    {
        if (m_arena)
            m_arena->execute(f);
        else
            f();
    }

    // Tile rectangles, member slots and the self-pair list of every tile shape.
    void layout_tiles(const GridTopology& g)
    {
        const int w = 2 * m_k + 1;
        const int tx = (g.nx + w - 1) / w, ty = (g.ny + w - 1) / w;
        m_slot_stride = static_cast<std::uint32_t>((w * w + 3) / 4 * 4);
        m_tiles.resize(static_cast<std::size_t>(tx) * ty);
        for (int b = 0; b < ty; ++b)
            for (int a = 0; a < tx; ++a) {
                Tile& t = m_tiles[static_cast<std::size_t>(b) * tx + a];
                t.i0 = a * w;
                t.i1 = std::min(g.nx, t.i0 + w) - 1;
                t.j0 = b * w;
                t.j1 = std::min(g.ny, t.j0 + w) - 1;
                t.count = static_cast<std::uint32_t>((t.i1 - t.i0 + 1) * (t.j1 - t.j0 + 1));
                t.slot = static_cast<std::uint32_t>(static_cast<std::size_t>(b) * tx + a) * m_slot_stride;
                t.shape = shape_index(t.i1 - t.i0 + 1, t.j1 - t.j0 + 1);
            }
        const std::size_t slots = m_tiles.size() * m_slot_stride;
        for (auto* v : {&m_lx, &m_ly, &m_lz, &m_gi, &m_gj})
            if (v->size() < slots) v->resize(slots);
        if (m_id.size() < slots) m_id.resize(slots);
        m_tile_violations.resize(m_tiles.size());
    }

    // Member slot pairs (row-major slots) farther apart than the rings, for a width x height tile.
    std::uint32_t shape_index(int width, int height)
    {
        for (std::uint32_t s = 0; s < m_shapes.size(); ++s)
            if (m_shapes[s].width == width && m_shapes[s].height == height && m_shapes[s].rings == m_in->neighbour_rings)
                return s;
        Shape shape{width, height, m_in->neighbour_rings, {}};
        const int n = width * height;
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b) {
                const int di = std::abs(a % width - b % width), dj = std::abs(a / width - b / width);
                if (std::max(di, dj) > shape.rings)
                    shape.pairs.push_back({static_cast<std::uint16_t>(a), static_cast<std::uint16_t>(b)});
            }
        m_shapes.push_back(std::move(shape));
        return static_cast<std::uint32_t>(m_shapes.size() - 1);
    }

    // Centre, tight radius, bound check, local float coordinates and box of every tile.
    void measure_tiles()
    {
        const auto body = [&](std::size_t t0, std::size_t t1) {
            for (std::size_t t = t0; t < t1; ++t) measure_tile(t);
        };
        if (m_arena)
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m_tiles.size(), 64),
                              [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
        else
            body(0, m_tiles.size());
    }

    void measure_tile(std::size_t index)
    {
        Tile& t = m_tiles[index];
        const Positions& x = *m_in->x;
        const GridTopology& g = m_in->grid;
        const std::uint32_t centre = g.index(t.i0 + (t.i1 - t.i0) / 2, t.j0 + (t.j1 - t.j0) / 2);
        t.c = x.col(centre);
        // Members with a computed squared distance above this may violate the bound; the exact
        // comparison decides (the filter of exact_distance.hpp is 2^-48 wide).
        const double suspect = m_fixed_radius * m_fixed_radius * (1.0 - 0x1p-40);
        double max_sq = 0.0;
        std::uint32_t violations = 0;
        std::array<float, 3> lo{kFar, kFar, kFar}, hi{-kFar, -kFar, -kFar};
        std::uint32_t slot = t.slot;
        for (int j = t.j0; j <= t.j1; ++j)
            for (int i = t.i0; i <= t.i1; ++i, ++slot) {
                const std::uint32_t p = g.index(i, j);
                const Vec3 d = x.col(p) - t.c;
                const double sq = d.squaredNorm();
                max_sq = std::max(max_sq, sq);
                if (sq >= suspect && compare_distance(x.col(p), t.c, m_fixed_radius) > 0) ++violations;
                const float lx = to_float(d.x() * m_inv_r), ly = to_float(d.y() * m_inv_r), lz = to_float(d.z() * m_inv_r);
                m_lx[slot] = lx;
                m_ly[slot] = ly;
                m_lz[slot] = lz;
                m_gi[slot] = static_cast<float>(i);
                m_gj[slot] = static_cast<float>(j);
                m_id[slot] = p;
                lo = {std::min(lo[0], lx), std::min(lo[1], ly), std::min(lo[2], lz)};
                hi = {std::max(hi[0], lx), std::max(hi[1], ly), std::max(hi[2], lz)};
            }
        // sqrt(fl(|d|^2)) underestimates |d| by at most a few ulps; 2^-40 covers it.
        const double measured = std::sqrt(max_sq) * kRadiusInflation;
        const double fixed = m_fixed_radius * kRadiusInflation;
        if (m_tight)
            t.radius = measured;
        else
            t.radius = violations > 0 ? std::max(fixed, measured) : fixed;
        t.big = violations > 0;
        const double rn = t.radius * m_inv_r * (1.0 + 0x1p-20);
        t.wide = !(rn <= kWideTile);
        t.rn = t.wide ? 0.0f : round_up_float(rn);
        t.lo = lo;
        t.hi = hi;
        m_tile_violations[index] = violations;
    }

    // Overlapping tile pairs (a < b) and the self pairs; marks border tiles.
    void collect_tile_pairs()
    {
        const std::size_t count = m_tiles.size();
        m_pairs.clear();
        m_border.assign(count, 0);
        double max_radius = 0.0;
        m_normal.clear();
        m_big.clear();
        for (std::uint32_t t = 0; t < count; ++t) {
            if (m_tiles[t].big) {
                m_big.push_back(t);
            } else {
                m_normal.push_back(t);
                max_radius = std::max(max_radius, m_tiles[t].radius);
            }
        }
        auto overlap = [&](std::uint32_t a, std::uint32_t b) {
            const Tile& ta = m_tiles[a];
            const Tile& tb = m_tiles[b];
            const double reach = (ta.radius + tb.radius + m_r) * (1.0 + 0x1p-30);
            if ((ta.c - tb.c).squaredNorm() >= reach * reach) return;
            m_pairs.push_back({std::min(a, b), std::max(a, b)});
            m_border[a] = m_border[b] = 1;
        };
        if (!m_normal.empty()) {
            Vec3 origin = m_tiles[m_normal[0]].c;
            for (std::uint32_t t : m_normal) origin = origin.cwiseMin(m_tiles[t].c);
            const double cell = (2.0 * max_radius + m_r) * (1.0 + 0x1p-20);
            m_centres.build(static_cast<std::uint32_t>(m_normal.size()), origin, cell,
                            [&](std::uint32_t k) { return m_tiles[m_normal[k]].c; });
            const auto& order = m_centres.order();
            m_centres.for_each_forward_cell_pair([&](std::uint32_t ca, std::uint32_t cb) {
                for (std::uint32_t sa = m_centres.begin(ca); sa < m_centres.end(ca); ++sa)
                    for (std::uint32_t sb = (ca == cb ? sa + 1 : m_centres.begin(cb)); sb < m_centres.end(cb); ++sb)
                        overlap(m_normal[order[sa]], m_normal[order[sb]]);
            });
        }
        for (std::size_t g = 0; g < m_big.size(); ++g) {
            for (std::uint32_t t : m_normal) overlap(m_big[g], t);
            for (std::size_t h = g + 1; h < m_big.size(); ++h) overlap(m_big[g], m_big[h]);
        }
        for (std::uint32_t t = 0; t < count; ++t)
            if (!m_shapes[m_tiles[t].shape].pairs.empty()) m_pairs.push_back({t, t});
    }

    void process_pairs()
    {
        const std::size_t stride = m_slot_stride;
        m_view.clear();
        if (m_arena) {
            // One state per worker; states and their buffers persist across calls.
            for (ThreadState& s : m_tls) {
                s.contacts.clear();
                s.candidates = 0;
            }
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m_pairs.size(), 256),
                              [&](const tbb::blocked_range<std::size_t>& range) {
                                  ThreadState& s = m_tls.local();
                                  s.fa.reserve(stride);
                                  s.fb.reserve(stride);
                                  for (std::size_t k = range.begin(); k < range.end(); ++k) process_pair(s, m_pairs[k]);
                              });
            for (ThreadState& s : m_tls) m_view.push_back(&s);
        } else {
            ThreadState& s = m_serial;
            s.contacts.clear();
            s.candidates = 0;
            s.fa.reserve(stride);
            s.fb.reserve(stride);
            for (const ParticlePair& p : m_pairs) process_pair(s, p);
            m_view.push_back(&s);
        }
    }

    void process_pair(ThreadState& s, const ParticlePair& pair)
    {
        const Tile& a = m_tiles[pair.i];
        const Tile& b = m_tiles[pair.j];
        if (a.wide || b.wide) {
            double_pair(s, a, b, pair.i == pair.j);
            return;
        }
        if (pair.i == pair.j) {
            self_pair(s, a);
            return;
        }
        float_pair(s, a, b);
    }

    bool may_hold_neighbours(const Tile& a, const Tile& b) const
    {
        const int di = std::max({0, b.i0 - a.i1, a.i0 - b.i1});
        const int dj = std::max({0, b.j0 - a.j1, a.j0 - b.j1});
        return std::max(di, dj) <= m_in->neighbour_rings;
    }

    void exact_test(ThreadState& s, std::uint32_t p, std::uint32_t q)
    {
        const Positions& x = *m_in->x;
        if (closer_than(x.col(p), x.col(q), m_r)) s.contacts.push_back(make_pair_canonical(p, q));
    }

    // Tiles whose float coordinates would be too coarse: every member pair in double.
    void double_pair(ThreadState& s, const Tile& a, const Tile& b, bool same)
    {
        const GridTopology& g = m_in->grid;
        for (std::uint32_t u = 0; u < a.count; ++u)
            for (std::uint32_t v = same ? u + 1 : 0; v < b.count; ++v) {
                const std::uint32_t p = m_id[a.slot + u], q = m_id[b.slot + v];
                if (g.are_neighbours(p, q, m_in->neighbour_rings)) continue;
                ++s.candidates;
                exact_test(s, p, q);
            }
    }

    void self_pair(ThreadState& s, const Tile& t)
    {
        const float delta = static_cast<float>((2.0 * t.rn + 1.0) * 0x1p-16);
        const float limit = round_up_float((1.0 + delta) * (1.0 + delta));
        const auto& pairs = m_shapes[t.shape].pairs;
        s.candidates += pairs.size();
        for (const auto& [u, v] : pairs) {
            const std::uint32_t su = t.slot + u, sv = t.slot + v;
            const float dx = m_lx[su] - m_lx[sv], dy = m_ly[su] - m_ly[sv], dz = m_lz[su] - m_lz[sv];
            if (dx * dx + dy * dy + dz * dz < limit) exact_test(s, m_id[su], m_id[sv]);
        }
    }

    void float_pair(ThreadState& s, const Tile& a, const Tile& b)
    {
        const Vec3 od = (b.c - a.c) * m_inv_r;
        const float ox = static_cast<float>(od.x()), oy = static_cast<float>(od.y()), oz = static_cast<float>(od.z());
        const double big_s = static_cast<double>(a.rn) + b.rn + 1.0;
        const float delta = static_cast<float>(big_s * 0x1p-16);
        const float reach = 1.0f + delta;

        // Boxes (inflated by r) must overlap on every axis.
        const std::array<float, 3> o{ox, oy, oz};
        for (int k = 0; k < 3; ++k)
            if (b.lo[k] + o[k] > a.hi[k] + reach || b.hi[k] + o[k] < a.lo[k] - reach) return;

        // b's members against a's sphere and box; a's members against b's.
        const float ra = round_up_float((a.rn + 1.0 + delta) * (a.rn + 1.0 + delta));
        const float rb = round_up_float((b.rn + 1.0 + delta) * (b.rn + 1.0 + delta));
        const std::array<float, 3> alo{a.lo[0] - reach, a.lo[1] - reach, a.lo[2] - reach};
        const std::array<float, 3> ahi{a.hi[0] + reach, a.hi[1] + reach, a.hi[2] + reach};
        const std::array<float, 3> blo{b.lo[0] + ox - reach, b.lo[1] + oy - reach, b.lo[2] + oz - reach};
        const std::array<float, 3> bhi{b.hi[0] + ox + reach, b.hi[1] + oy + reach, b.hi[2] + oz + reach};
        Survivors& fb = s.fb;
        fb.n = 0;
        for (std::uint32_t k = b.slot; k < b.slot + b.count; ++k) {
            const float vx = m_lx[k] + ox, vy = m_ly[k] + oy, vz = m_lz[k] + oz;
            if (vx < alo[0] || vx > ahi[0] || vy < alo[1] || vy > ahi[1] || vz < alo[2] || vz > ahi[2]) continue;
            if (vx * vx + vy * vy + vz * vz >= ra) continue;
            fb.push(vx, vy, vz, m_gi[k], m_gj[k], m_id[k]);
        }
        if (fb.n == 0) return;
        Survivors& fa = s.fa;
        fa.n = 0;
        for (std::uint32_t k = a.slot; k < a.slot + a.count; ++k) {
            const float wx = m_lx[k], wy = m_ly[k], wz = m_lz[k];
            if (wx < blo[0] || wx > bhi[0] || wy < blo[1] || wy > bhi[1] || wz < blo[2] || wz > bhi[2]) continue;
            const float ex = wx - ox, ey = wy - oy, ez = wz - oz;
            if (ex * ex + ey * ey + ez * ez >= rb) continue;
            fa.push(wx, wy, wz, m_gi[k], m_gj[k], m_id[k]);
        }
        if (fa.n == 0) return;

        const float limit = round_up_float((1.0 + delta) * (1.0 + delta));
        const bool neighbours = may_hold_neighbours(a, b);
        // The longer list runs in the SIMD lanes.
        Survivors& outer = fa.n <= fb.n ? fa : fb;
        Survivors& inner = fa.n <= fb.n ? fb : fa;
        inner.pad();
        pair_tests(s, outer, inner, limit, neighbours);
    }

    void pair_tests(ThreadState& s, const Survivors& outer, const Survivors& inner, float limit, bool neighbours)
    {
        const auto rings = static_cast<float>(m_in->neighbour_rings);
        if (!neighbours) s.candidates += static_cast<std::uint64_t>(outer.n) * inner.n;
#if defined(__SSE2__)
        const __m128 vlimit = _mm_set1_ps(limit);
        const __m128 vrings = _mm_set1_ps(rings);
        const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
        for (std::uint32_t u = 0; u < outer.n; ++u) {
            const __m128 px = _mm_set1_ps(outer.x[u]), py = _mm_set1_ps(outer.y[u]), pz = _mm_set1_ps(outer.z[u]);
            const __m128 pgi = _mm_set1_ps(outer.gi[u]), pgj = _mm_set1_ps(outer.gj[u]);
            for (std::uint32_t v = 0; v < inner.n; v += 4) {
                const __m128 dx = _mm_sub_ps(px, _mm_loadu_ps(&inner.x[v]));
                const __m128 dy = _mm_sub_ps(py, _mm_loadu_ps(&inner.y[v]));
                const __m128 dz = _mm_sub_ps(pz, _mm_loadu_ps(&inner.z[v]));
                const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
                __m128 hit = _mm_cmplt_ps(d2, vlimit);
                if (neighbours) {
                    const __m128 adi = _mm_and_ps(_mm_sub_ps(pgi, _mm_loadu_ps(&inner.gi[v])), abs_mask);
                    const __m128 adj = _mm_and_ps(_mm_sub_ps(pgj, _mm_loadu_ps(&inner.gj[v])), abs_mask);
                    const __m128 apart = _mm_or_ps(_mm_cmpgt_ps(adi, vrings), _mm_cmpgt_ps(adj, vrings));
                    const unsigned valid = inner.n - v >= 4 ? 0xFu : (1u << (inner.n - v)) - 1u;
                    s.candidates += static_cast<unsigned>(std::popcount(static_cast<unsigned>(_mm_movemask_ps(apart)) & valid));
                    hit = _mm_and_ps(hit, apart);
                }
                unsigned mask = static_cast<unsigned>(_mm_movemask_ps(hit));
                while (mask != 0) {
                    const unsigned lane = static_cast<unsigned>(std::countr_zero(mask));
                    mask &= mask - 1;
                    exact_test(s, outer.id[u], inner.id[v + lane]);
                }
            }
        }
#else
        for (std::uint32_t u = 0; u < outer.n; ++u)
            for (std::uint32_t v = 0; v < inner.n; ++v) {
                if (neighbours) {
                    if (std::fabs(outer.gi[u] - inner.gi[v]) <= rings && std::fabs(outer.gj[u] - inner.gj[v]) <= rings)
                        continue;
                    ++s.candidates;
                }
                const float dx = outer.x[u] - inner.x[v], dy = outer.y[u] - inner.y[v], dz = outer.z[u] - inner.z[v];
                if (dx * dx + dy * dy + dz * dz < limit) exact_test(s, outer.id[u], inner.id[v]);
            }
#endif
    }

    struct Shape {
        int width, height, rings;
        std::vector<std::array<std::uint16_t, 2>> pairs;
    };

    int m_k;
    int m_threads;
    bool m_tight = true;
    std::unique_ptr<tbb::task_arena> m_arena;

    // Per call.
    const BroadphaseInput* m_in = nullptr;
    double m_r = 0.0, m_inv_r = 0.0, m_fixed_radius = 0.0;

    std::vector<Tile> m_tiles;
    std::vector<Shape> m_shapes;
    std::uint32_t m_slot_stride = 0;
    std::vector<float> m_lx, m_ly, m_lz, m_gi, m_gj;
    std::vector<std::uint32_t> m_id;
    std::vector<std::uint32_t> m_tile_violations;
    std::vector<char> m_border;
    std::vector<std::uint32_t> m_normal, m_big;
    SortedCellGrid m_centres;
    std::vector<ParticlePair> m_pairs;  // tile index pairs (i <= j)

    ThreadState m_serial;
    tbb::enumerable_thread_specific<ThreadState> m_tls;
    std::vector<const ThreadState*> m_view;  // the states that worked in this call
    ContactSorter m_sorter;
};

} // namespace

std::unique_ptr<Broadphase> make_fixdec(const BroadphaseConfig& config)
{
    return std::make_unique<FixdecBroadphase>(config);
}

} // namespace fixdec::broadphase_backends
