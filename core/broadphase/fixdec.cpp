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
// radius, so both modes stay exact even when strain limiting fails. Tight mode's result does not
// depend on SL_max at all (only the statistics, and which tiles are treated as big, below).
// Positions are validated in the same pass (InputError for NaN, infinite or out-of-range ones).
//
// Tile pairs. Tile centres go into a sorted-key uniform grid of cell 2 R_max + r, so overlapping
// spheres (|ca - cb| < Ra + Rb + r) are found among neighbouring cells, not by an all-pairs test;
// a pair must also have overlapping member boxes (each inflated by r / 2), which rejects most
// sphere overlaps of flat stacked layers. Tiles with a radius above k * SL_max (violations) are
// tested against every tile instead, so one stretched tile cannot coarsen the grid for all others.
//
// Duos. A tile's member slots follow the Z order of their grid coordinates, so slots 2q and
// 2q + 1 (a duo) are neighbouring particles and a group of four slots is a 2 x 2 patch wherever
// the tile's shape allows (elsewhere a duo is merely close on the grid: only the tightness of its
// bound depends on this, never the result). Duos are the finest bounding volumes: a pair is distance-tested only when the
// point lies in its partner's duo bound, which keeps the float pair tests near the true
// contacts (with blocks of four members instead, 80% of the blocks tested on the accordion at
// 128 x 128 held one hit and the rest none: about five lanes tested per contact).
//
// Pair tests. For an overlapping pair, each side's members are first filtered against the other
// tile's sphere and bounding box, both inflated by r; the survivors are kept with their duo
// partners (marked dead). They are pair-tested in float SSE2 on tile-local coordinates (units of
// r) with a conservative margin: each point of the shorter list against the other list's duos,
// four at a time, first the duo's box of live members inflated by r, then the sphere around that
// box inflated by r; only the live lanes of admitted duos are distance-tested (in the aligned
// group of four that holds them), and the float hits are decided by the exact closer_than.
// candidates counts the float pair tests (distance-tested non-neighbour lanes); the box and
// sphere tests of duos and tiles are not pair tests.
//
// Pairs inside one tile (a tile can fold onto itself): a non-neighbour pair inside a tile joins
// its first and last columns (|di| > rings) or its first and last rows, so the tile's own pairs
// are skipped only when the boxes of those column groups and of those row groups are both
// farther apart than r; otherwise each member is tested against the tile's own duo boxes
// (computed for such tiles only), lanes restricted to the later slots farther apart than the
// rings (a per-shape mask table).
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
#include <string>

namespace fixdec::broadphase_backends {

namespace {

constexpr float kFar = 1e18f;             // padding coordinate: fails every float test
constexpr std::uint32_t kNoParticle = std::numeric_limits<std::uint32_t>::max();
constexpr double kWideTile = 0x1p+40;     // R / r above this: the tile's pairs run in double
constexpr double kRadiusInflation = 1.0 + 0x1p-40;
constexpr int kFields = 5;                // float arrays per tile block: x, y, z, gi, gj
constexpr int kGi = 3, kGj = 4;
constexpr int kDuoFields = 6;             // float arrays per tile of duo boxes (see layout_tiles)
constexpr int kMaxK = 16;                 // larger tiles never pay: every pair of two tiles is tested
constexpr int kMaxTileWidth = 2 * kMaxK + 1;

// An upper bound of a positive v in float: v is raised by 2^-20 before the conversion, which
// rounds by at most 2^-24 relative.
float round_up_float(double v)
{
    return static_cast<float>(v * (1.0 + 0x1p-20));
}

// Set bits of a 4-lane mask (no popcnt instruction in the x86-64 baseline).
constexpr std::array<std::uint8_t, 16> kPopcount4 = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
// Lanes of a group of four admitted by the box bits of its two duos (lanes 0-1 and 2-3).
constexpr std::array<std::uint8_t, 4> kDuoLanes = {0x0, 0x3, 0xC, 0xF};

struct Tile {
    Vec3 c = Vec3::Zero();       // centre particle's position
    double radius = 0.0;         // sphere radius (absolute), an upper bound of every member distance
    float rn = 0.0f;             // radius / r, rounded up
    std::array<float, 3> lo{}, hi{};  // bounding box of the members' local coordinates (units of r)
    std::array<double, 3> wlo{}, whi{};  // world box inflated by r / 2 (and the float error)
    std::uint32_t slot = 0;      // first member slot
    std::uint32_t count = 0;
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0;  // inclusive grid ranges
    bool wide = false;
    bool big = false;            // radius above k * SL_max: tested against every tile
    bool self_test = false;      // the tile may touch itself: its non-neighbour pairs are tested
    std::uint32_t shape = 0;     // index of its self-pair list
};

// Axis-aligned box of float local coordinates.
struct Box {
    std::array<float, 3> lo, hi;
    static Box empty() { return Box{{kFar, kFar, kFar}, {-kFar, -kFar, -kFar}}; }
    void merge(const Box& o)
    {
        lo = {std::min(lo[0], o.lo[0]), std::min(lo[1], o.lo[1]), std::min(lo[2], o.lo[2])};
        hi = {std::max(hi[0], o.hi[0]), std::max(hi[1], o.hi[1]), std::max(hi[2], o.hi[2])};
    }
    void add(float x, float y, float z)
    {
        lo = {std::min(lo[0], x), std::min(lo[1], y), std::min(lo[2], z)};
        hi = {std::max(hi[0], x), std::max(hi[1], y), std::max(hi[2], z)};
    }
    // Farther apart than `reach` on some axis (empty boxes are apart from everything).
    bool apart(const Box& o, float reach) const
    {
        for (int k = 0; k < 3; ++k)
            if (o.lo[k] > hi[k] + reach || o.hi[k] < lo[k] - reach) return true;
        return false;
    }
};

// Filtered members of one side of a tile pair, local coordinates relative to the first tile,
// kept in duos: both members of a tile duo (slots 2q, 2q + 1) when either survives, the other
// one marked dead in `live`.
struct Survivors {
    std::vector<float> x, y, z, gi, gj;
    std::vector<std::uint32_t> slot;
    std::vector<std::uint8_t> live;   // per group of four entries: the surviving ones (bit mask)
    std::uint32_t n = 0;

    void reserve(std::size_t cap)
    {
        for (auto* v : {&x, &y, &z, &gi, &gj})
            if (v->size() < cap) v->resize(cap);
        if (slot.size() < cap) slot.resize(cap);
        if (live.size() < cap / 4) live.resize(cap / 4);
    }
    // Both members of a duo (n is even between duo pushes); `alive`: bit 0 the first, bit 1 the
    // second.
    void push_duo(const float* px, const float* py, const float* pz, const float* pgi, const float* pgj,
                  std::uint32_t pslot, unsigned alive)
    {
        const auto bits = static_cast<std::uint8_t>(alive << (n % 4));
        live[n / 4] = n % 4 == 0 ? bits : static_cast<std::uint8_t>(live[n / 4] | bits);
        for (std::uint32_t l = 0; l < 2; ++l) {
            x[n + l] = px[l];
            y[n + l] = py[l];
            z[n + l] = pz[l];
            gi[n + l] = pgi[l];
            gj[n + l] = pgj[l];
            slot[n + l] = pslot + l;
        }
        n += 2;
    }
    // Pads to a multiple of 4 with lanes that fail every distance test.
    void pad()
    {
        for (std::uint32_t k = n; k % 4 != 0; ++k) {
            live[k / 4] &= static_cast<std::uint8_t>(~(1u << (k % 4)));
            x[k] = y[k] = z[k] = kFar;
            gi[k] = gj[k] = -kFar;
            slot[k] = 0;
        }
    }
};

// Boxes of the duos (consecutive pairs) of a survivor list, inflated by the reach, structure of
// arrays.
struct DuoBoxes {
    std::array<std::vector<float>, 3> lo, hi, c;  // box, and the centre of the bounding sphere
    std::vector<float> reach_sq;                   // (sphere radius + reach)^2, rounded up
    void reserve(std::size_t duos)
    {
        for (int k = 0; k < 3; ++k) {
            if (lo[k].size() < duos) lo[k].resize(duos);
            if (hi[k].size() < duos) hi[k].resize(duos);
            if (c[k].size() < duos) c[k].resize(duos);
        }
        if (reach_sq.size() < duos) reach_sq.resize(duos);
    }
};

struct ThreadState {
    Survivors fa, fb;
    DuoBoxes duos;
    std::vector<ParticlePair> contacts;
    std::uint64_t candidates = 0;
};

// One tile size: everything described at the top of this file except the choice of k.
class FixdecTiles final : public Broadphase {
public:
    explicit FixdecTiles(const BroadphaseConfig& config)
        : m_k(config.k), m_threads(config.threads), m_skin(config.skin)
    {
        if (!(m_skin >= 0.0 && m_skin <= 1.0)) throw InputError("fixdec: skin must be in [0, 1]");
        if (m_k < 1 || m_k > kMaxK) throw InputError("fixdec: k must be in [1, 16]");
        static_assert(kMaxK == 16, "update the message above");
        m_tight = config.radius_mode == RadiusMode::tight;
        if (m_threads < 1) throw InputError("fixdec: threads must be >= 1");
        if (m_threads > 1) m_arena = std::make_unique<tbb::task_arena>(m_threads);
    }

    std::string_view name() const override { return "fixdec"; }

    void find_contacts(const BroadphaseInput& in, std::vector<ParticlePair>& contacts,
                       BroadphaseStats& stats) override
    {
        contacts.clear();
        stats = BroadphaseStats{};
        // The positions are validated inside the tile pass (or the displacement scan), which
        // reads each of them anyway.
        check_input_header(in, name());
        if (!std::isfinite(in.max_spring_length) || in.max_spring_length < 0.0 ||
            in.max_spring_length > kBroadphaseMaxThickness)
            throw InputError("fixdec: max_spring_length must be in [0, 2^400]");
        if (in.grid.nx > (1 << 24) || in.grid.ny > (1 << 24))
            throw InputError("fixdec: grids wider than 2^24 particles are not supported");
        const auto count = static_cast<std::uint32_t>(in.x->cols());
        if (!(in.thickness > 0.0 && count >= 2)) {
            m_near_valid = false;
            scan_input(in, name());
            return;
        }
        m_in = &in;
        m_fixed_radius = m_k * in.max_spring_length;
        if (!(m_skin > 0.0) || in.thickness > 0x1p+398) {
            tile_pass(in.thickness, contacts, stats);
            return;
        }
        double step = 0.0;
        if (near_list_holds(in, step)) {
            ++m_reuses;
            reuse_near_list(in, contacts, stats);
            return;
        }
        // A list that served fewer than two calls did not pay for its wider pass: plain passes for
        // a while (1, 2, 4 ... 16 calls), then the skin is tried again.
        if (m_near_valid) {
            const bool paid = m_reuses >= 2;
            m_backoff = paid ? 0 : std::min(std::max(1, 2 * m_backoff), 16);
            m_plain_left = m_backoff;
        }
        m_near_valid = false;
        if (m_plain_left > 0) {
            --m_plain_left;
            tile_pass(in.thickness, contacts, stats);
            return;
        }
        // A new list lasts while particles move less than r skin in all: at the last call's
        // pace it would not outlive two more calls, so its wider pass would not pay (in a
        // crumpling frame particles move ~3 r a substep and every list was dropped at once).
        if (2.0 * step > m_skin * in.thickness) {
            tile_pass(in.thickness, contacts, stats);
            return;
        }
        build_near_list(in, contacts, stats);
    }

private:
    // A tile pass at contact distance r: every non-neighbour pair closer than r, sorted.
    void tile_pass(double r, std::vector<ParticlePair>& out, BroadphaseStats& stats)
    {
        const BroadphaseInput& in = *m_in;
        const auto count = static_cast<std::uint32_t>(in.x->cols());
        m_r = r;
        m_inv_r = 1.0 / m_r;

        layout_tiles(in.grid);
        run([&] { measure_tiles(); });
        std::uint32_t first_bad = kNoParticle;
        for (std::uint32_t b : m_tile_bad) first_bad = std::min(first_bad, b);
        if (first_bad != kNoParticle) reject_position(first_bad, name());
        stats.clusters = m_tiles.size();
        for (std::uint32_t v : m_tile_violations) stats.bound_violations += v;

        collect_tile_pairs();
        for (std::size_t t = 0; t < m_tiles.size(); ++t)
            if (!m_border[t]) stats.noise_points += m_tiles[t].count;
            else ++stats.border_clusters;

        run([&] { process_pairs(); });
        std::size_t total = 0;
        for (const ThreadState* s : m_view) total += s->contacts.size();
        out.clear();
        out.reserve(total);
        for (const ThreadState* s : m_view) {
            out.insert(out.end(), s->contacts.begin(), s->contacts.end());
            stats.candidates += s->candidates;
        }
        m_sorter.sort(out, count);
    }

    // The tile pass at r' = r (1 + 2 skin) keeps its pairs (m_near) and the positions (m_ref);
    // the contacts are the kept pairs closer than r.
    void build_near_list(const BroadphaseInput& in, std::vector<ParticlePair>& contacts, BroadphaseStats& stats)
    {
        const double r = in.thickness;
        const double r_near = r * (1.0 + 2.0 * m_skin);
        tile_pass(r_near, m_near, stats);
        m_ref = *in.x;
        m_near_r = r;
        m_near_nx = in.grid.nx;
        m_near_ny = in.grid.ny;
        m_near_rings = in.neighbour_rings;
        m_near_spring = in.max_spring_length;
        // No kept-out pair can come closer than r while every particle moves at most
        // (r' - r) / 2 (triangle inequality); the factor covers the rounding of r' - r.
        m_allowance = 0.5 * (r_near - r) * (1.0 - 0x1p-40);
        m_near_valid = true;
        m_reuses = 0;
        m_last_clusters = stats.clusters;
        m_last_border = stats.border_clusters;
        m_last_noise = stats.noise_points;
        filter_near_list(in, contacts, stats);
    }

    // One scan of the positions. `step`: the largest displacement since the previous call (0 on
    // the first call, or after the particle count changed: a list is then tried). Returns whether
    // the kept list holds: same grid, thickness and bound, and no particle farther than the
    // allowance from its position at the list's pass (every position is validated for that).
    // Keeps the positions for the next call's step.
    bool near_list_holds(const BroadphaseInput& in, double& step)
    {
        const Positions& x = *in.x;
        const bool comparable = m_near_valid && in.grid.nx == m_near_nx && in.grid.ny == m_near_ny &&
                                in.neighbour_rings == m_near_rings && in.thickness == m_near_r &&
                                in.max_spring_length == m_near_spring && x.cols() == m_ref.cols();
        const bool has_last = m_last.cols() == x.cols();
        double ref_sq = 0.0, last_sq = 0.0;
        const auto count = static_cast<std::uint32_t>(x.cols());
        for (std::uint32_t p = 0; p < count; ++p) {
            if (comparable) {
                if (!position_in_range(x.col(p))) reject_position(p, name());
                ref_sq = std::max(ref_sq, (x.col(p) - m_ref.col(p)).squaredNorm());
            }
            if (has_last) last_sq = std::max(last_sq, (x.col(p) - m_last.col(p)).squaredNorm());
        }
        m_last = x;
        step = std::sqrt(last_sq);
        if (!comparable) return false;
        // sqrt(fl(|d|^2)) underestimates |d| by a few ulps at most (2^-40 covers it); the
        // absolute term covers squares that underflowed.
        const double moved = std::sqrt(ref_sq) * kRadiusInflation + 0x1p-1000;
        return moved <= m_allowance;
    }

    void reuse_near_list(const BroadphaseInput& in, std::vector<ParticlePair>& contacts, BroadphaseStats& stats)
    {
        stats.clusters = m_last_clusters;
        stats.border_clusters = m_last_border;
        stats.noise_points = m_last_noise;
        stats.bound_violations = count_bound_violations();
        filter_near_list(in, contacts, stats);
    }

    // The kept pairs (sorted) still closer than r: the contacts, in sorted order.
    void filter_near_list(const BroadphaseInput& in, std::vector<ParticlePair>& contacts, BroadphaseStats& stats)
    {
        const Positions& x = *in.x;
        const double r = in.thickness;
        contacts.clear();
        stats.candidates += m_near.size();
        for (const ParticlePair& pq : m_near)
            if (closer_than_in_range(x.col(pq.i), x.col(pq.j), r)) contacts.push_back(pq);
    }

    // The bound check of the tile pass (members farther than k * SL_max from their tile's
    // centre particle), for the calls that reuse the near list and make no tile pass.
    std::uint64_t count_bound_violations() const
    {
        const Positions& x = *m_in->x;
        std::uint64_t violations = 0;
        for (const Tile& t : m_tiles) {
            const Vec3 c = x.col(centre_particle(t));
            const std::uint32_t* ids = m_id.data() + t.slot;
            for (std::uint32_t u = 0; u < t.count; ++u) {
                const Vec3 xp = x.col(ids[u]);
                if (violates_bound(xp, c, (xp - c).squaredNorm())) ++violations;
            }
        }
        return violations;
    }

    // The bound: a member farther than k * SL_max from its tile's centre particle. `sq` is the
    // computed |xp - c|^2; above `suspect` the exact comparison decides (the filter of
    // exact_distance.hpp is 2^-48 wide).
    bool violates_bound(const Vec3& xp, const Vec3& c, double sq) const
    {
        const double suspect = m_fixed_radius * m_fixed_radius * (1.0 - 0x1p-40);
        return sq >= suspect && compare_distance(xp, c, m_fixed_radius) > 0;
    }

    std::uint32_t centre_particle(const Tile& t) const
    {
        return m_in->grid.index(t.i0 + (t.i1 - t.i0) / 2, t.j0 + (t.j1 - t.j0) / 2);
    }

    template <class F>
    void run(F&& f)
    {
        if (m_arena)
            m_arena->execute(f);
        else
            f();
    }

    // Tile rectangles, member slots, the members' grid coordinates and ids: all fixed for a
    // grid, so rebuilt only when the grid or the rings change.
    void layout_tiles(const GridTopology& g)
    {
        if (g.nx == m_layout_nx && g.ny == m_layout_ny && m_in->neighbour_rings == m_layout_rings) return;
        m_layout_nx = g.nx;
        m_layout_ny = g.ny;
        m_layout_rings = m_in->neighbour_rings;
        const int w = 2 * m_k + 1;
        const int tx = (g.nx + w - 1) / w, ty = (g.ny + w - 1) / w;
        m_slot_stride = static_cast<std::uint32_t>((w * w + 3) / 4 * 4);
        m_tiles.assign(static_cast<std::size_t>(tx) * ty, Tile{});
        const std::size_t slots = m_tiles.size() * m_slot_stride;
        m_float.assign(slots * kFields, kFar);
        // Duo boxes: kDuoFields arrays (lo x, y, z, hi x, y, z) of m_duo_stride per tile; padding
        // duos are empty boxes, which admit nothing.
        m_duo_stride = (m_slot_stride / 2 + 3) / 4 * 4;
        m_duo.assign(m_tiles.size() * m_duo_stride * kDuoFields, kFar);
        for (std::size_t t = 0; t < m_tiles.size(); ++t)
            std::fill_n(m_duo.begin() + static_cast<std::ptrdiff_t>((kDuoFields * t + 3) * m_duo_stride), 3 * m_duo_stride, -kFar);
        m_id.assign(slots, 0u);
        m_tile_violations.assign(m_tiles.size(), 0u);
        // Room for every tile to overlap all 26 tiles around it and itself, so the pair list
        // does not grow (allocate) while a crumple tightens after warm-up.
        m_pairs.reserve(m_tiles.size() * 27);
        // Contacts at 8 per particle, or the near list's pairs at r (1 + 2 skin), up to 3x that.
        const std::size_t reserve_pairs = (m_skin > 0.0 ? 24 : 8) * static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
        m_serial.contacts.reserve(reserve_pairs);
        if (m_skin > 0.0) m_near.reserve(reserve_pairs);
        m_normal.reserve(m_tiles.size());
        m_big.reserve(m_tiles.size());
        m_tile_bad.assign(m_tiles.size(), kNoParticle);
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
                float* f = fields(t);
                const auto& order = m_shapes[t.shape].order;
                std::uint32_t u = 0;
                for (; u < t.count; ++u) {
                    const int i = t.i0 + order[u][0], j = t.j0 + order[u][1];
                    f[kGi * m_slot_stride + u] = static_cast<float>(i);
                    f[kGj * m_slot_stride + u] = static_cast<float>(j);
                    m_id[t.slot + u] = g.index(i, j);
                }
                // Padding slots (up to a multiple of 4) keep far coordinates: they fail every
                // float test, and their grid coordinates are far from every member's.
                for (; u < (t.count + 3) / 4 * 4; ++u) f[kGi * m_slot_stride + u] = f[kGj * m_slot_stride + u] = -kFar;
            }
    }

    // The slot order of a width x height tile's members (Z order of their local grid
    // coordinates, so that duos and groups of four consecutive members are compact patches of
    // cloth) and the lane masks of its member pairs farther apart than the rings; one per tile
    // shape.
    std::uint32_t shape_index(int width, int height)
    {
        const int rings = m_in->neighbour_rings;
        for (std::uint32_t s = 0; s < m_shapes.size(); ++s)
            if (m_shapes[s].width == width && m_shapes[s].height == height && m_shapes[s].rings == rings) return s;
        Shape shape{width, height, rings, false, {}, {}};
        const auto morton = [](unsigned i, unsigned j) {
            unsigned key = 0;
            for (unsigned bit = 0; bit < 8; ++bit) key |= ((i >> bit) & 1u) << (2 * bit) | ((j >> bit) & 1u) << (2 * bit + 1);
            return key;
        };
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i) shape.order.push_back({static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(j)});
        std::sort(shape.order.begin(), shape.order.end(),
                  [&](const auto& p, const auto& q) { return morton(p[0], p[1]) < morton(q[0], q[1]); });
        const int n = width * height;
        const int groups = (n + 3) / 4;
        shape.lanes.assign(static_cast<std::size_t>(n) * groups, 0);
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
                if (std::max(std::abs(shape.order[a][0] - shape.order[b][0]), std::abs(shape.order[a][1] - shape.order[b][1])) > rings) {
                    shape.lanes[static_cast<std::size_t>(a) * groups + b / 4] |= static_cast<std::uint8_t>(1u << (b % 4));
                    shape.has_pairs = true;
                }
        m_shapes.push_back(std::move(shape));
        return static_cast<std::uint32_t>(m_shapes.size() - 1);
    }

    float* fields(const Tile& t) { return m_float.data() + static_cast<std::size_t>(t.slot) * kFields; }
    float* duo_boxes(const Tile& t) { return m_duo.data() + static_cast<std::size_t>(t.slot / m_slot_stride) * m_duo_stride * kDuoFields; }
    const float* duo_boxes(const Tile& t) const
    {
        return m_duo.data() + static_cast<std::size_t>(t.slot / m_slot_stride) * m_duo_stride * kDuoFields;
    }
    const float* fields(const Tile& t) const { return m_float.data() + static_cast<std::size_t>(t.slot) * kFields; }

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
        const double inv_r = m_inv_r;
        const double fixed_radius = m_fixed_radius;
        const std::uint32_t* ids = m_id.data() + t.slot;
        t.c = x.col(centre_particle(t));
        m_tile_violations[index] = 0;
        m_tile_bad[index] = kNoParticle;

        // Pass 1: validity, squared distances to the centre and the bound check. An invalid
        // position is reported (find_contacts throws) before any arithmetic on it, so no NaN is
        // ever compared and no floating-point exception is raised.
        for (std::uint32_t u = 0; u < t.count; ++u)
            if (!position_in_range(x.col(ids[u]))) m_tile_bad[index] = std::min(m_tile_bad[index], ids[u]);
        if (m_tile_bad[index] != kNoParticle) return;
        double max_sq = 0.0;
        std::uint32_t violations = 0;
        for (std::uint32_t u = 0; u < t.count; ++u) {
            const Vec3 xp = x.col(ids[u]);
            const double sq = (xp - t.c).squaredNorm();
            max_sq = std::max(max_sq, sq);
            if (violates_bound(xp, t.c, sq)) ++violations;
        }
        // sqrt(fl(|d|^2)) underestimates |d| by at most a few ulps; 2^-40 covers it.
        const double measured = std::sqrt(max_sq) * kRadiusInflation;
        const double fixed = fixed_radius * kRadiusInflation;
        if (m_tight)
            t.radius = measured;
        else
            t.radius = violations > 0 ? std::max(fixed, measured) : fixed;
        t.big = violations > 0;
        m_tile_violations[index] = violations;
        const double rn = t.radius * inv_r * (1.0 + 0x1p-20);
        t.wide = !(rn <= kWideTile);
        if (t.wide) {
            // Runs in double (double_pair): no float data, a box that overlaps everything.
            t.rn = 0.0f;
            t.self_test = true;
            for (int k = 0; k < 3; ++k) {
                t.wlo[k] = -std::numeric_limits<double>::max();
                t.whi[k] = std::numeric_limits<double>::max();
            }
            return;
        }
        t.rn = round_up_float(rn);

        // Pass 2 (from cache): float local coordinates, |value| <= rn <= 2^40, and the boxes: the
        // tile box, and those of the members that a non-neighbour pair inside the tile must join:
        // one of them lies in the first width - 1 - rings columns and the other in the last ones
        // (|di| > rings), or likewise for rows.
        const int rings = m_in->neighbour_rings;
        const int width = t.i1 - t.i0 + 1, height = t.j1 - t.j0 + 1;
        float* fx = fields(t);
        float* fy = fx + m_slot_stride;
        float* fz = fy + m_slot_stride;
        // Trivially constructed: only the first width / height boxes are set and used.
        std::array<Box, kMaxTileWidth> column_box, row_box;
        for (int i = 0; i < width; ++i) column_box[i] = Box::empty();
        for (int j = 0; j < height; ++j) row_box[j] = Box::empty();
        const auto& order = m_shapes[t.shape].order;
        for (std::uint32_t u = 0; u < t.count; ++u) {
            const int i = order[u][0], j = order[u][1];
            const Vec3 d = (x.col(ids[u]) - t.c) * inv_r;
            const float lx = static_cast<float>(d.x()), ly = static_cast<float>(d.y()), lz = static_cast<float>(d.z());
            fx[u] = lx;
            fy[u] = ly;
            fz[u] = lz;
            column_box[i].add(lx, ly, lz);
            row_box[j].add(lx, ly, lz);
        }
        Box box = Box::empty(), left = Box::empty(), right = Box::empty(), top = Box::empty(), bottom = Box::empty();
        for (int i = 0; i < width; ++i) {
            box.merge(column_box[i]);
            if (i <= width - 2 - rings) left.merge(column_box[i]);
            if (i >= rings + 1) right.merge(column_box[i]);
        }
        for (int j = 0; j < height; ++j) {
            if (j <= height - 2 - rings) top.merge(row_box[j]);
            if (j >= rings + 1) bottom.merge(row_box[j]);
        }
        t.lo = box.lo;
        t.hi = box.hi;
        // Two members closer than r lie in boxes that overlap once each is inflated by r / 2; the
        // float coordinates err by < 2^-23 (rn + 1) units of r and the sums by an ulp of the
        // largest term.
        const double margin = m_r * (0.5 + (t.rn + 1.0) * 0x1p-20);
        for (int k = 0; k < 3; ++k) {
            const double slack = margin + (std::fabs(t.c[k]) + m_r * std::max(std::fabs(box.lo[k]), std::fabs(box.hi[k]))) * 0x1p-50;
            t.wlo[k] = t.c[k] + box.lo[k] * m_r - slack;
            t.whi[k] = t.c[k] + box.hi[k] * m_r + slack;
        }
        const float reach = 1.0f + static_cast<float>((2.0 * t.rn + 1.0) * 0x1p-16);
        t.self_test = !left.apart(right, reach) || !top.apart(bottom, reach);
        if (!t.self_test) return;
        // Boxes of the duos (members 2q and 2q + 1, neighbours in the Z order of the slots), for
        // the tile's pairs with itself (tile_tests).
        float* duo = duo_boxes(t);
        for (std::uint32_t q = 0; 2 * q < t.count; ++q) {
            const std::uint32_t v = 2 * q, w = std::min(v + 1, t.count - 1);
            duo[q] = std::min(fx[v], fx[w]);
            duo[m_duo_stride + q] = std::min(fy[v], fy[w]);
            duo[2 * m_duo_stride + q] = std::min(fz[v], fz[w]);
            duo[3 * m_duo_stride + q] = std::max(fx[v], fx[w]);
            duo[4 * m_duo_stride + q] = std::max(fy[v], fy[w]);
            duo[5 * m_duo_stride + q] = std::max(fz[v], fz[w]);
        }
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
            for (int k = 0; k < 3; ++k)
                if (ta.wlo[k] > tb.whi[k] || tb.wlo[k] > ta.whi[k]) return;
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
            if (m_tiles[t].self_test && m_shapes[m_tiles[t].shape].has_pairs) m_pairs.push_back({t, t});
    }

    void process_pairs()
    {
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
                                  reserve_buffers(s);
                                  for (std::size_t k = range.begin(); k < range.end(); ++k) {
                                      if (k + 2 < range.end()) prefetch_tile(m_tiles[m_pairs[k + 2].j]);
                                      process_pair(s, m_pairs[k]);
                                  }
                              });
            for (ThreadState& s : m_tls) m_view.push_back(&s);
        } else {
            ThreadState& s = m_serial;
            s.contacts.clear();
            s.candidates = 0;
            reserve_buffers(s);
            for (std::size_t k = 0; k < m_pairs.size(); ++k) {
                if (k + 2 < m_pairs.size()) prefetch_tile(m_tiles[m_pairs[k + 2].j]);
                process_pair(s, m_pairs[k]);
            }
            m_view.push_back(&s);
        }
    }

    // Survivor lists and duo boxes at their largest size (a whole tile survives): the pair
    // kernel never grows them, so a tightening crumple allocates nothing after the first call.
    void reserve_buffers(ThreadState& s) const
    {
        // The duo setup of survivor_tests reads whole groups of eight entries: 2 m_duo_stride
        // (>= the slot stride) of them.
        s.fa.reserve(2 * m_duo_stride);
        s.fb.reserve(2 * m_duo_stride);
        s.duos.reserve(m_duo_stride);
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

    // Exact narrow test of two member slots.
    void exact_test(ThreadState& s, std::uint32_t sp, std::uint32_t sq)
    {
        const std::uint32_t p = m_id[sp], q = m_id[sq];
        if (closer_than_in_range(m_in->x->col(p), m_in->x->col(q), m_r)) s.contacts.push_back(make_pair_canonical(p, q));
    }

    // Tiles whose float coordinates would be too coarse: every member pair in double.
    void double_pair(ThreadState& s, const Tile& a, const Tile& b, bool same)
    {
        const GridTopology& g = m_in->grid;
        for (std::uint32_t u = 0; u < a.count; ++u)
            for (std::uint32_t v = same ? u + 1 : 0; v < b.count; ++v) {
                const std::uint32_t sp = a.slot + u, sq = b.slot + v;
                if (g.are_neighbours(m_id[sp], m_id[sq], m_in->neighbour_rings)) continue;
                ++s.candidates;
                exact_test(s, sp, sq);
            }
    }

    // A tile against itself: every member (outer) against the tile's own duo boxes, only the
    // lanes of its shape's pair masks (slots after its own, farther apart than the rings), so each
    // non-neighbour pair is tested once and no neighbour lane at all.
    void self_pair(ThreadState& s, const Tile& t)
    {
        const float delta = static_cast<float>((2.0 * t.rn + 1.0) * 0x1p-16);
        const float limit = round_up_float((1.0 + delta) * (1.0 + delta));
        tile_tests(s, t, limit, 1.0f + delta, m_shapes[t.shape].lanes.data());
    }

    void float_pair(ThreadState& s, const Tile& a, const Tile& b)
    {
        const Vec3 od = (b.c - a.c) * m_inv_r;
        const float ox = static_cast<float>(od.x()), oy = static_cast<float>(od.y()), oz = static_cast<float>(od.z());
        const double big_s = static_cast<double>(a.rn) + b.rn + 1.0;
        const float delta = static_cast<float>(big_s * 0x1p-16);
        const float reach = 1.0f + delta;

        // b's members against a's sphere and box; a's members against b's.
        const float ra = round_up_float((a.rn + 1.0 + delta) * (a.rn + 1.0 + delta));
        const float rb = round_up_float((b.rn + 1.0 + delta) * (b.rn + 1.0 + delta));
        const std::array<float, 3> alo{a.lo[0] - reach, a.lo[1] - reach, a.lo[2] - reach};
        const std::array<float, 3> ahi{a.hi[0] + reach, a.hi[1] + reach, a.hi[2] + reach};
        const std::array<float, 3> blo{b.lo[0] + ox - reach, b.lo[1] + oy - reach, b.lo[2] + oz - reach};
        const std::array<float, 3> bhi{b.hi[0] + ox + reach, b.hi[1] + oy + reach, b.hi[2] + oz + reach};
        filter(s.fb, b, ox, oy, oz, alo, ahi, 0.0f, 0.0f, 0.0f, ra);
        if (s.fb.n == 0) return;
        filter(s.fa, a, 0.0f, 0.0f, 0.0f, blo, bhi, ox, oy, oz, rb);
        if (s.fa.n == 0) return;
        Survivors& fa = s.fa;
        Survivors& fb = s.fb;
        // The exact tests of the hits read positions and ids of these slots: fetch them while the
        // float tests run.
        prefetch_exact_data(fb);

        const float limit = round_up_float((1.0 + delta) * (1.0 + delta));
        const bool neighbours = may_hold_neighbours(a, b);
        // The longer list runs in the SIMD lanes.
        Survivors& outer = fa.n <= fb.n ? fa : fb;
        Survivors& inner = fa.n <= fb.n ? fb : fa;
        inner.pad();
        survivor_tests(s, outer, inner, limit, reach, neighbours);
    }

    // The float block of a tile about to be processed.
    void prefetch_tile(const Tile& t) const
    {
#if defined(__SSE2__)
        const char* p = reinterpret_cast<const char*>(fields(t));
        for (std::size_t off = 0; off < m_slot_stride * kFields * sizeof(float); off += 64) _mm_prefetch(p + off, _MM_HINT_T0);
#else
        (void)t;
#endif
    }

    void prefetch_exact_data(const Survivors& f) const
    {
#if defined(__SSE2__)
        const double* x = m_in->x->data();
        for (std::uint32_t k = 0; k < f.n; ++k)
            _mm_prefetch(reinterpret_cast<const char*>(x + 3 * static_cast<std::size_t>(m_id[f.slot[k]])), _MM_HINT_T0);
#else
        (void)f;
#endif
    }

    // Members of tile t, shifted by (sx, sy, sz) into the pair's frame, that lie inside the box
    // [lo, hi] and closer than sqrt(radius_sq) to (cx, cy, cz): the survivors, in that frame, with
    // their duo partners (marked dead when they do not survive).
    void filter(Survivors& out, const Tile& t, float sx, float sy, float sz, const std::array<float, 3>& lo,
                const std::array<float, 3>& hi, float cx, float cy, float cz, float radius_sq) const
    {
        out.n = 0;
        const std::uint32_t end = (t.count + 3) / 4 * 4;  // padding slots always fail
        const float* lx = fields(t);
        const float* ly = lx + m_slot_stride;
        const float* lz = ly + m_slot_stride;
        const float* gi = lx + kGi * m_slot_stride;
        const float* gj = lx + kGj * m_slot_stride;
#if defined(__SSE2__)
        const __m128 vsx = _mm_set1_ps(sx), vsy = _mm_set1_ps(sy), vsz = _mm_set1_ps(sz);
        const __m128 vcx = _mm_set1_ps(cx), vcy = _mm_set1_ps(cy), vcz = _mm_set1_ps(cz);
        const __m128 lox = _mm_set1_ps(lo[0]), loy = _mm_set1_ps(lo[1]), loz = _mm_set1_ps(lo[2]);
        const __m128 hix = _mm_set1_ps(hi[0]), hiy = _mm_set1_ps(hi[1]), hiz = _mm_set1_ps(hi[2]);
        const __m128 vr = _mm_set1_ps(radius_sq);
        for (std::uint32_t u = 0; u < end; u += 4) {
            const __m128 x = _mm_add_ps(_mm_loadu_ps(lx + u), vsx);
            const __m128 y = _mm_add_ps(_mm_loadu_ps(ly + u), vsy);
            const __m128 z = _mm_add_ps(_mm_loadu_ps(lz + u), vsz);
            __m128 in = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(x, lox), _mm_cmple_ps(x, hix)),
                                   _mm_and_ps(_mm_cmpge_ps(y, loy), _mm_cmple_ps(y, hiy)));
            in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(z, loz), _mm_cmple_ps(z, hiz)));
            const __m128 ex = _mm_sub_ps(x, vcx), ey = _mm_sub_ps(y, vcy), ez = _mm_sub_ps(z, vcz);
            const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ex, ex), _mm_mul_ps(ey, ey)), _mm_mul_ps(ez, ez));
            const auto mask = static_cast<unsigned>(_mm_movemask_ps(_mm_and_ps(in, _mm_cmplt_ps(d2, vr))));
            if (mask == 0) continue;
            alignas(16) float xs[4], ys[4], zs[4];
            _mm_store_ps(xs, x);
            _mm_store_ps(ys, y);
            _mm_store_ps(zs, z);
            for (unsigned lane = 0; lane < 4; lane += 2) {
                const unsigned alive = (mask >> lane) & 0x3u;
                if (alive != 0) out.push_duo(xs + lane, ys + lane, zs + lane, gi + u + lane, gj + u + lane, t.slot + u + lane, alive);
            }
        }
#else
        for (std::uint32_t u = 0; u < end; u += 2) {
            bool in[2];
            for (std::uint32_t l = 0; l < 2; ++l) {
                const float x = lx[u + l] + sx, y = ly[u + l] + sy, z = lz[u + l] + sz;
                const float ex = x - cx, ey = y - cy, ez = z - cz;
                in[l] = x >= lo[0] && x <= hi[0] && y >= lo[1] && y <= hi[1] && z >= lo[2] && z <= hi[2] &&
                        ex * ex + ey * ey + ez * ez < radius_sq;
            }
            if (!in[0] && !in[1]) continue;
            const float xs[2] = {lx[u] + sx, lx[u + 1] + sx}, ys[2] = {ly[u] + sy, ly[u + 1] + sy};
            const float zs[2] = {lz[u] + sz, lz[u + 1] + sz};
            out.push_duo(xs, ys, zs, gi + u, gj + u, t.slot + u, (in[0] ? 1u : 0u) | (in[1] ? 2u : 0u));
        }
#endif
    }

#if defined(__SSE2__)
    // All-ones lanes where the flag is set.
    static __m128 lane_mask(unsigned l0, unsigned l1, unsigned l2, unsigned l3)
    {
        return _mm_castsi128_ps(_mm_set_epi32(-static_cast<int>(l3), -static_cast<int>(l2), -static_cast<int>(l1), -static_cast<int>(l0)));
    }

    // One distance test of an outer point against a group of four inner lanes (coordinates from
    // x, y, z, grid coordinates from gi, gj), the lanes of `valid` only: counts the tested
    // non-neighbour lanes and sends the float hits to the exact test (slot_of(lane): the inner
    // member's slot).
    template <class SlotOf>
    void lane_tests(ThreadState& s, __m128 px, __m128 py, __m128 pz, __m128 pgi, __m128 pgj, const float* x, const float* y,
                    const float* z, const float* gi, const float* gj, unsigned valid, bool neighbours, __m128 vlimit,
                    __m128 vrings, std::uint32_t outer_slot, SlotOf slot_of)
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
            s.candidates += kPopcount4[static_cast<unsigned>(_mm_movemask_ps(apart)) & valid];
            hit = _mm_and_ps(hit, apart);
        } else {
            s.candidates += kPopcount4[valid];
        }
        unsigned mask = static_cast<unsigned>(_mm_movemask_ps(hit)) & valid;
        while (mask != 0) {
            const unsigned lane = static_cast<unsigned>(std::countr_zero(mask));
            mask &= mask - 1;
            exact_test(s, outer_slot, slot_of(lane));
        }
    }
#endif

    // Every (outer, inner) survivor pair whose float distance is below sqrt(limit) goes to the
    // exact test. The inner list (padded to a multiple of four) is cut into its duos (tile duos:
    // neighbours in the Z order of the slots), each bounded by the box of its live members and
    // the sphere around that box, both inflated by the reach; the outer point is tested against
    // four duos at once, and a duo's live lanes are distance-tested only when the point lies in
    // both. The distance test runs on the aligned group of four lanes holding the admitted duos.
    // candidates counts the distance-tested non-neighbour lanes (the admitted live ones); box and
    // sphere tests are not pair tests.
    void survivor_tests(ThreadState& s, const Survivors& outer, const Survivors& inner, float limit, float reach,
                        bool neighbours)
    {
        const auto rings = static_cast<float>(m_in->neighbour_rings);
#if defined(__SSE2__)
        const std::uint32_t duos = (inner.n + 1) / 2;
        const std::uint32_t padded_duos = (duos + 3) / 4 * 4;
        DuoBoxes& bb = s.duos;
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
            const unsigned live = e < inner.n ? (inner.live[e / 4] | (e + 4 < inner.n ? inner.live[e / 4 + 1] << 4 : 0u)) : 0u;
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
        for (std::uint32_t u = 0; u < outer.n; ++u) {
            if (!((outer.live[u / 4] >> (u % 4)) & 1u)) continue;
            const __m128 px = _mm_set1_ps(outer.x[u]), py = _mm_set1_ps(outer.y[u]), pz = _mm_set1_ps(outer.z[u]);
            const __m128 pgi = _mm_set1_ps(outer.gi[u]), pgj = _mm_set1_ps(outer.gj[u]);
            for (std::uint32_t b4 = 0; b4 < padded_duos; b4 += 4) {
                __m128 in = _mm_and_ps(_mm_cmpge_ps(px, _mm_loadu_ps(&bb.lo[0][b4])), _mm_cmple_ps(px, _mm_loadu_ps(&bb.hi[0][b4])));
                in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(py, _mm_loadu_ps(&bb.lo[1][b4])), _mm_cmple_ps(py, _mm_loadu_ps(&bb.hi[1][b4]))));
                in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(pz, _mm_loadu_ps(&bb.lo[2][b4])), _mm_cmple_ps(pz, _mm_loadu_ps(&bb.hi[2][b4]))));
                if (_mm_movemask_ps(in) == 0) continue;
                const __m128 ex = _mm_sub_ps(px, _mm_loadu_ps(&bb.c[0][b4]));
                const __m128 ey = _mm_sub_ps(py, _mm_loadu_ps(&bb.c[1][b4]));
                const __m128 ez = _mm_sub_ps(pz, _mm_loadu_ps(&bb.c[2][b4]));
                const __m128 e2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ex, ex), _mm_mul_ps(ey, ey)), _mm_mul_ps(ez, ez));
                in = _mm_and_ps(in, _mm_cmplt_ps(e2, _mm_loadu_ps(&bb.reach_sq[b4])));
                const auto near = static_cast<unsigned>(_mm_movemask_ps(in));
                if (near == 0) continue;
                // Duos b4 .. b4 + 3 are the groups of four lanes from 2 b4 and 2 b4 + 4.
                for (unsigned half = 0; half < 2; ++half) {
                    const unsigned admitted = kDuoLanes[(near >> (2 * half)) & 0x3u];
                    if (admitted == 0) continue;
                    const std::uint32_t v = 2 * b4 + 4 * half;
                    const unsigned valid = admitted & inner.live[v / 4] & (inner.n - v >= 4 ? 0xFu : (1u << (inner.n - v)) - 1u);
                    lane_tests(s, px, py, pz, pgi, pgj, &inner.x[v], &inner.y[v], &inner.z[v], &inner.gi[v], &inner.gj[v],
                               valid, neighbours, vlimit, vrings, outer.slot[u],
                               [&](unsigned lane) { return inner.slot[v + lane]; });
                }
            }
        }
#else
        (void)reach;
        for (std::uint32_t u = 0; u < outer.n; ++u)
            for (std::uint32_t v = 0; v < inner.n; ++v) {
                if (!((outer.live[u / 4] >> (u % 4)) & 1u) || !((inner.live[v / 4] >> (v % 4)) & 1u)) continue;
                if (neighbours && std::fabs(outer.gi[u] - inner.gi[v]) <= rings && std::fabs(outer.gj[u] - inner.gj[v]) <= rings)
                    continue;
                ++s.candidates;
                const float dx = outer.x[u] - inner.x[v], dy = outer.y[u] - inner.y[v], dz = outer.z[u] - inner.z[v];
                if (dx * dx + dy * dy + dz * dz < limit) exact_test(s, outer.slot[u], inner.slot[v]);
            }
#endif
    }

    // A tile's members against the same tile: each member u against the tile's own duo boxes (members 2q and 2q + 1, neighbours in the Z order; see
    // measure_tile), four at once, inflated by the reach; a duo's lanes are distance-tested only
    // when the point lies in its box, and only the lanes of u's row of `lanes` (Shape::lanes: the
    // later slots farther apart than the rings). candidates counts the distance-tested lanes, all
    // of them non-neighbours.
    void tile_tests(ThreadState& s, const Tile& tile, float limit, float reach, const std::uint8_t* lanes)
    {
        const float* ix = fields(tile);
        const float* iy = ix + m_slot_stride;
        const float* iz = iy + m_slot_stride;
        const std::uint32_t groups = (tile.count + 3) / 4;
#if defined(__SSE2__)
        const float* igi = ix + kGi * m_slot_stride;
        const float* igj = ix + kGj * m_slot_stride;
        const float* duo = duo_boxes(tile);
        const std::uint32_t stride = m_duo_stride;
        const __m128 vlimit = _mm_set1_ps(limit);
        const __m128 vrings = _mm_set1_ps(0.0f);  // unused: no neighbour lanes are tested
        const __m128 zero = _mm_setzero_ps();
        for (std::uint32_t u = 0; u < tile.count; ++u) {
            const std::uint8_t* row = lanes + static_cast<std::size_t>(u) * groups;
            const float qx = ix[u], qy = iy[u], qz = iz[u];
            const __m128 px = _mm_set1_ps(qx), py = _mm_set1_ps(qy), pz = _mm_set1_ps(qz);
            // p in [lo - reach, hi + reach] as p + reach >= lo and p - reach <= hi.
            const __m128 pxu = _mm_set1_ps(qx + reach), pyu = _mm_set1_ps(qy + reach), pzu = _mm_set1_ps(qz + reach);
            const __m128 pxd = _mm_set1_ps(qx - reach), pyd = _mm_set1_ps(qy - reach), pzd = _mm_set1_ps(qz - reach);
            for (std::uint32_t g = 0; g < groups; g += 2) {
                const unsigned live0 = row[g];
                const unsigned live1 = g + 1 < groups ? row[g + 1] : 0u;
                if ((live0 | live1) == 0) continue;
                const std::uint32_t q = 2 * g;  // the four duos of groups g and g + 1
                __m128 in = _mm_and_ps(_mm_cmpge_ps(pxu, _mm_loadu_ps(duo + q)), _mm_cmple_ps(pxd, _mm_loadu_ps(duo + 3 * stride + q)));
                in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(pyu, _mm_loadu_ps(duo + stride + q)),
                                               _mm_cmple_ps(pyd, _mm_loadu_ps(duo + 4 * stride + q))));
                in = _mm_and_ps(in, _mm_and_ps(_mm_cmpge_ps(pzu, _mm_loadu_ps(duo + 2 * stride + q)),
                                               _mm_cmple_ps(pzd, _mm_loadu_ps(duo + 5 * stride + q))));
                const auto near = static_cast<unsigned>(_mm_movemask_ps(in));
                if (near == 0) continue;
                for (unsigned half = 0; half < 2; ++half) {
                    const unsigned valid = kDuoLanes[(near >> (2 * half)) & 0x3u] & (half == 0 ? live0 : live1);
                    if (valid == 0) continue;
                    const std::uint32_t v = 4 * (g + half);
                    lane_tests(s, px, py, pz, zero, zero, ix + v, iy + v, iz + v, igi + v, igj + v, valid, false, vlimit,
                               vrings, tile.slot + u, [&](unsigned lane) { return tile.slot + v + lane; });
                }
            }
        }
#else
        (void)reach;
        for (std::uint32_t u = 0; u < tile.count; ++u) {
            const std::uint8_t* row = lanes + static_cast<std::size_t>(u) * groups;
            for (std::uint32_t v = 0; v < 4 * groups; ++v) {
                if (!(row[v / 4] >> (v % 4) & 1u)) continue;
                ++s.candidates;
                const float dx = ix[u] - ix[v], dy = iy[u] - iy[v], dz = iz[u] - iz[v];
                if (dx * dx + dy * dy + dz * dz < limit) exact_test(s, tile.slot + u, tile.slot + v);
            }
        }
#endif
    }

    struct Shape {
        int width, height, rings;
        bool has_pairs;                                   // any member pair farther apart than the rings
        std::vector<std::array<std::uint8_t, 2>> order;   // local (i, j) of each member slot
        // Row u (groups of four slots, (n + 3) / 4 per row): the slots v > u farther apart from u
        // than the rings, as 4-bit lane masks; what a tile tests against itself.
        std::vector<std::uint8_t> lanes;
    };

    int m_k;
    int m_threads;
    double m_skin = 0.0;

    // Near-list reuse (see BroadphaseConfig::skin).
    Positions m_ref;                     // positions at the last near-list pass
    Positions m_last;                    // positions at the last call (with the skin on)
    std::vector<ParticlePair> m_near;    // non-neighbour pairs closer than r (1 + 2 skin) then, sorted
    bool m_near_valid = false;
    double m_near_r = 0.0, m_near_spring = 0.0, m_allowance = 0.0;
    int m_near_nx = -1, m_near_ny = -1, m_near_rings = -1;
    int m_reuses = 0, m_backoff = 0, m_plain_left = 0;
    std::uint64_t m_last_clusters = 0, m_last_border = 0, m_last_noise = 0;
    int m_layout_nx = -1, m_layout_ny = -1, m_layout_rings = -1;
    bool m_tight = true;
    std::unique_ptr<tbb::task_arena> m_arena;

    // Per call.
    const BroadphaseInput* m_in = nullptr;
    double m_r = 0.0, m_inv_r = 0.0, m_fixed_radius = 0.0;

    std::vector<Tile> m_tiles;
    std::vector<Shape> m_shapes;
    std::uint32_t m_slot_stride = 0;
    // Per tile, one block of kFields float arrays of m_slot_stride entries each: the local
    // coordinates (units of r) and the grid coordinates of its members, contiguous so that a
    // tile pair touches few cache lines.
    std::vector<float> m_float;
    std::uint32_t m_duo_stride = 0;
    std::vector<float> m_duo;  // per tile, the boxes of its duos (see layout_tiles)
    std::vector<std::uint32_t> m_id;
    std::vector<std::uint32_t> m_tile_violations;
    std::vector<std::uint32_t> m_tile_bad;  // per tile, its first particle with an invalid position
    std::vector<char> m_border;
    std::vector<std::uint32_t> m_normal, m_big;
    SortedCellGrid m_centres;
    std::vector<ParticlePair> m_pairs;  // tile index pairs (i <= j)

    ThreadState m_serial;
    tbb::enumerable_thread_specific<ThreadState> m_tls;
    std::vector<const ThreadState*> m_view;  // the states that worked in this call
    ContactSorter m_sorter;
};

// The tile size, chosen per call: (2k+1)-tiles while the cloth is dilute, (2 dense_k + 1)-tiles
// while it is dense. Dense means the previous call found more than kDenseEnter contacts per
// particle, and it stays dense until a call finds fewer than kDenseLeave (the gap keeps a
// density near one threshold from switching every call: a switch costs the other size's
// near list). The contacts are exact whatever the tile size, so the choice depends only on the
// trajectory: the same in every run, and the backend still changes only the cost. Each size
// keeps its own buffers and near list; both are warmed on the first call, so a later switch
// allocates nothing either. Measured (BM_broadphase and BM_frame, 128 x 128): on the
// compressed crumpled ball (2.1 contacts per particle) k = 4 took 0.94x the time of k = 2, and
// in the crumpled-ball release frame (1.3-1.7) 0.84x; on the accordion fold (0.85) k = 3 and
// 4 took 1.25x and 1.4x, and in the crumple-squeeze frame (0.08) k = 3 took 1.4x.
class FixdecBroadphase final : public Broadphase {
public:
    static constexpr double kDenseEnter = 1.2;
    static constexpr double kDenseLeave = 0.95;

    explicit FixdecBroadphase(const BroadphaseConfig& config) : m_dilute(config)
    {
        if (config.dense_k < 0 || config.dense_k > kMaxK) throw InputError("fixdec: dense_k must be in [0, 16]");
        if (config.dense_k != 0 && config.dense_k != config.k) {
            BroadphaseConfig dense = config;
            dense.k = config.dense_k;
            m_dense = std::make_unique<FixdecTiles>(dense);
        }
    }

    std::string_view name() const override { return "fixdec"; }

    void find_contacts(const BroadphaseInput& in, std::vector<ParticlePair>& contacts,
                       BroadphaseStats& stats) override
    {
        if (!m_dense) {
            m_dilute.find_contacts(in, contacts, stats);
            return;
        }
        if (!m_warm) {
            m_dense->find_contacts(in, contacts, stats);  // its result is the same; only its buffers count
            m_warm = true;
        }
        (m_is_dense ? *m_dense : m_dilute).find_contacts(in, contacts, stats);
        const double per_particle =
            static_cast<double>(contacts.size()) / static_cast<double>(std::max<Eigen::Index>(1, in.x->cols()));
        m_is_dense = m_is_dense ? !(per_particle < kDenseLeave) : per_particle > kDenseEnter;
    }

private:
    FixdecTiles m_dilute;
    std::unique_ptr<FixdecTiles> m_dense;  // none when dense_k is 0 or k
    bool m_warm = false;
    bool m_is_dense = false;
};

} // namespace

std::unique_ptr<Broadphase> make_fixdec(const BroadphaseConfig& config)
{
    return std::make_unique<FixdecBroadphase>(config);
}

} // namespace fixdec::broadphase_backends
