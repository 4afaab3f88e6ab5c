// FixDeC, engineered (the engine's default backend). It keeps the seed's idea, fixed spheres over
// grid patches whose size the spring bound controls, and makes it exact and fast
// (design/measurements.md "What made a FixDeC-style cull fast"). Its parts, in details/:
//
// - fixdec_tile_layout: tiles of (2k+1) x (2k+1) particles, their spheres (fixed or tight
//   radius), boxes, duos (Z-ordered member slots) and bound check;
// - fixdec_near_list: the near list kept across calls (skin) and its back-off rule;
// - fixdec_tile_pairs: the tile pairs whose spheres and boxes overlap (searched in one part per
//   thread);
// - fixdec_scheduler: the TBB arena and the per-worker states;
// - fixdec_kernels: the float pair kernels (SSE2, with scalar twins behind one switch).
//
// Duos are the finest bounding volumes: a pair is distance-tested only when the point lies in its
// partner's duo bound, which keeps the float pair tests near the true contacts (with blocks of
// four members instead, 80% of the blocks tested on the accordion at 128 x 128 held one hit and
// the rest none: about five lanes tested per contact).
//
// Pair tests. For an overlapping pair, each side's members are first filtered against the other
// tile's sphere and bounding box, both inflated by r; the survivors are kept with their duo
// partners (marked dead). They are pair-tested in float on tile-local coordinates (units of r)
// with a conservative margin: each point of the shorter list against the other list's duos
// (Kernels::survivor_tests), and the float hits are decided by the exact closer_than.
// candidates counts the float pair tests (distance-tested non-neighbour lanes); the box and
// sphere tests of duos and tiles are not pair tests.
//
// Pairs inside one tile (a tile can fold onto itself): a non-neighbour pair inside a tile joins
// its first and last columns (|di| > rings) or its first and last rows, so the tile's own pairs
// are skipped only when the boxes of those column groups and of those row groups are both
// farther apart than r (Tile::self_test); otherwise each member is tested against the tile's own
// duo boxes, lanes restricted to the later slots farther apart than the rings
// (Kernels::tile_tests with TileShape::lanes).
//
// Float soundness. Local coordinates are (x - c) / r rounded to float, relative error <= 2^-23.9
// of the tile radius. Let S = Ra/r + Rb/r + 1 (<= 2^40, else the tile pair runs in double). Every
// float quantity of a pair kernel is at most 3S in magnitude and carries an absolute error below
// 2^-21 S; all thresholds are widened by delta = 2^-16 S (16x that), so a float test never
// rejects what the exact test would accept.
#include "core/broadphase/backends.hpp"
#include "core/broadphase/contact_sort.hpp"
#include "core/broadphase/details/fixdec_constants.hpp"
#include "core/broadphase/details/fixdec_kernels.hpp"
#include "core/broadphase/details/fixdec_lanes.hpp"
#include "core/broadphase/details/fixdec_near_list.hpp"
#include "core/broadphase/details/fixdec_scheduler.hpp"
#include "core/broadphase/details/fixdec_tile_layout.hpp"
#include "core/broadphase/details/fixdec_tile_pairs.hpp"
#include "core/broadphase/input_scan.hpp"
#include "core/geometry/exact_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

namespace fixdec::broadphase_backends {

namespace {

using namespace fixdec_details;

struct ThreadState {
    Survivors fa, fb;
    DuoBoxes duos;
    std::vector<ParticlePair> contacts;
    std::uint64_t candidates = 0;
    ContactSorter sorter;  // of `contacts`, when two workers sort their own in parallel
};

// One tile size: everything described at the top of this file except the choice of k.
class FixdecTiles final : public Broadphase {
public:
    explicit FixdecTiles(const BroadphaseConfig& config)
        : m_k(config.k), m_skin(config.skin), m_near(config.skin), m_layout(config.k), m_scheduler(config.threads)
    {
        if (!(m_skin >= 0.0 && m_skin <= 1.0)) throw InputError("fixdec: skin must be in [0, 1]");
        if (m_k < 1 || m_k > kMaxK) throw InputError("fixdec: k must be in [1, 16]");
        static_assert(kMaxK == 16, "update the message above");
        m_tight = config.radius_mode == RadiusMode::tight;
        if (config.threads < 1) throw InputError("fixdec: threads must be >= 1");
    }

    std::string_view name() const override { return "fixdec"; }

    void find_contacts(const BroadphaseInput& in, std::vector<ParticlePair>& contacts, BroadphaseStats& stats) override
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
            m_near.invalidate();
            scan_input(in, name());
            return;
        }
        m_in = &in;
        m_fixed_radius = m_k * in.max_spring_length;
        if (!(m_skin > 0.0) || in.thickness > 0x1p+398) {
            tile_pass(in.thickness, contacts, stats);
            return;
        }
        switch (m_near.decide(in, name())) {
        case NearListAction::reuse:
            m_near.restore_stats(stats);
            stats.bound_violations = m_layout.count_bound_violations(*in.x, m_fixed_radius);
            m_near.filter(in, contacts, stats);
            return;
        case NearListAction::plain_pass: tile_pass(in.thickness, contacts, stats); return;
        case NearListAction::build: {
            const double r_near = m_near.build_distance(in.thickness);
            tile_pass(r_near, m_near.pairs(), stats);
            m_near.keep(in, r_near, stats);
            m_near.filter(in, contacts, stats);
            return;
        }
        }
    }

private:
    // A tile pass at contact distance r: every non-neighbour pair closer than r, sorted.
    void tile_pass(double r, std::vector<ParticlePair>& out, BroadphaseStats& stats)
    {
        m_scheduler.execute([&] { tile_pass_in_arena(r, out, stats); });
    }

    void tile_pass_in_arena(double r, std::vector<ParticlePair>& out, BroadphaseStats& stats)
    {
        const BroadphaseInput& in = *m_in;
        const auto count = static_cast<std::uint32_t>(in.x->cols());
        m_r = r;
        m_inv_r = 1.0 / m_r;

        if (m_layout.build(in.grid, in.neighbour_rings)) reserve_for_layout(in.grid);
        const TileScale scale{m_r, m_inv_r, m_fixed_radius, m_tight};
        m_scheduler.for_ranges(m_layout.size(), 64, [&](std::size_t t0, std::size_t t1) {
            for (std::size_t t = t0; t < t1; ++t) m_layout.measure(t, *in.x, scale);
        });
        const std::uint32_t first_bad = m_layout.first_bad_particle();
        if (first_bad != kNoParticle) reject_position(first_bad, name());
        stats.clusters = m_layout.size();
        stats.bound_violations += m_layout.bound_violations();

        // The tile-pair search in one part per thread (the same pairs in the same order).
        const std::size_t parts = m_scheduler.threads();
        m_search.prepare(m_layout, m_r, parts);
        m_scheduler.for_ranges(parts, 1, [&](std::size_t p0, std::size_t p1) {
            for (std::size_t p = p0; p < p1; ++p) m_search.find_part(m_layout, m_r, p);
        });
        m_search.finish(m_layout, m_r);
        const std::vector<char>& border = m_search.border();
        for (std::size_t t = 0; t < m_layout.size(); ++t)
            if (!border[t])
                stats.noise_points += m_layout.tile(t).count;
            else
                ++stats.border_clusters;

        process_pairs();
        std::size_t total = 0;
        for (const ThreadState* s : m_scheduler.states()) {
            total += s->contacts.size();
            stats.candidates += s->candidates;
        }
        out.clear();
        out.reserve(total);
        if (m_scheduler.parallel()) {
            merge_workers(count, out);
            return;
        }
        out.insert(out.end(), m_scheduler.serial().contacts.begin(), m_scheduler.serial().contacts.end());
        m_sorter.sort(out, count);
    }

    // More than one worker: each state's contacts are sorted (process_pairs); two non-empty
    // sorted lists are merged in two halves at once (Scheduler::merge); more are concatenated and
    // sorted. Either way: the pairs of every list, ascending, which is what sorting their
    // concatenation gives.
    void merge_workers(std::uint32_t count, std::vector<ParticlePair>& out)
    {
        const std::vector<ThreadState*>& states = m_scheduler.states();
        const std::vector<ParticlePair>* lists[2] = {nullptr, nullptr};
        std::size_t filled = 0;
        for (const ThreadState* s : states)
            if (!s->contacts.empty()) {
                if (filled < 2) lists[filled] = &s->contacts;
                ++filled;
            }
        if (filled != 2) {
            for (const ThreadState* s : states) out.insert(out.end(), s->contacts.begin(), s->contacts.end());
            if (filled > 2) m_sorter.sort(out, count);
            return;
        }
        m_scheduler.merge(*lists[0], *lists[1], out);
    }

    // The buffers whose size follows from the layout, grown once per grid so that later calls
    // allocate nothing.
    void reserve_for_layout(const GridTopology& g)
    {
        m_search.reserve(m_layout.size());
        // Contacts at 8 per particle, or the near list's pairs at r (1 + 2 skin), up to 3x that.
        const std::size_t reserve_pairs =
            (m_skin > 0.0 ? 24 : 8) * static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny);
        m_scheduler.serial().contacts.reserve(reserve_pairs);
        if (m_skin > 0.0) m_near.reserve(reserve_pairs);
    }

    void process_pairs()
    {
        const std::vector<ParticlePair>& pairs = m_search.pairs();
        const auto reset = [](ThreadState& s) {
            s.contacts.clear();
            s.candidates = 0;
        };
        // With workers each sorts its own contacts when it has no pair left (merge_workers then
        // merges them); the single state's are sorted by tile_pass.
        const auto count = static_cast<std::uint32_t>(m_in->x->cols());
        const auto finish = [&](ThreadState& s) {
            if (m_scheduler.parallel()) s.sorter.sort(s.contacts, count);
        };
        m_scheduler.for_states(
            pairs.size(), 256, reset,
            [&](ThreadState& s, std::size_t begin, std::size_t end) {
                reserve_buffers(s);
                for (std::size_t k = begin; k < end; ++k) {
                    if (k + 2 < end) prefetch_tile(m_layout.tile(pairs[k + 2].j));
                    process_pair(s, pairs[k]);
                }
            },
            finish);
    }

    // Survivor lists and duo boxes at their largest size (a whole tile survives): the pair
    // kernel never grows them, so a tightening crumple allocates nothing after the first call.
    void reserve_buffers(ThreadState& s) const
    {
        // The duo setup of survivor_tests reads whole groups of eight entries: 2 duo_stride
        // (>= the slot stride) of them.
        const std::uint32_t duo_stride = m_layout.duo_stride();
        s.fa.reserve(2 * duo_stride);
        s.fb.reserve(2 * duo_stride);
        s.duos.reserve(duo_stride);
    }

    void process_pair(ThreadState& s, const ParticlePair& pair)
    {
        const Tile& a = m_layout.tile(pair.i);
        const Tile& b = m_layout.tile(pair.j);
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
        const std::uint32_t p = m_layout.particle(sp), q = m_layout.particle(sq);
        if (closer_than_in_range(m_in->x->col(p), m_in->x->col(q), m_r))
            s.contacts.push_back(make_pair_canonical(p, q));
    }

    // Tiles whose float coordinates would be too coarse: every member pair in double.
    void double_pair(ThreadState& s, const Tile& a, const Tile& b, bool same)
    {
        const GridTopology& g = m_in->grid;
        for (std::uint32_t u = 0; u < a.count; ++u)
            for (std::uint32_t v = same ? u + 1 : 0; v < b.count; ++v) {
                const std::uint32_t sp = a.slot + u, sq = b.slot + v;
                if (g.are_neighbours(m_layout.particle(sp), m_layout.particle(sq), m_in->neighbour_rings)) continue;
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
        Kernels::tile_tests(m_layout.lanes(t), m_layout.duos(t), limit, 1.0f + delta, m_layout.shape(t).lanes.data(),
                            s.candidates, [&](std::uint32_t sp, std::uint32_t sq) { exact_test(s, sp, sq); });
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
        Kernels::filter(s.fb, m_layout.lanes(b), ox, oy, oz, alo, ahi, 0.0f, 0.0f, 0.0f, ra);
        if (s.fb.n == 0) return;
        Kernels::filter(s.fa, m_layout.lanes(a), 0.0f, 0.0f, 0.0f, blo, bhi, ox, oy, oz, rb);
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
        Kernels::survivor_tests(outer, inner, s.duos, limit, reach, neighbours,
                                static_cast<float>(m_in->neighbour_rings), s.candidates,
                                [&](std::uint32_t sp, std::uint32_t sq) { exact_test(s, sp, sq); });
    }

    // The float block of a tile about to be processed.
    void prefetch_tile(const Tile& t) const
    {
        const char* p = reinterpret_cast<const char*>(m_layout.fields(t));
        for (std::size_t off = 0; off < m_layout.slot_stride() * kFields * sizeof(float); off += 64)
            Kernels::prefetch(p + off);
    }

    void prefetch_exact_data(const Survivors& f) const
    {
        const double* x = m_in->x->data();
        for (std::uint32_t k = 0; k < f.n; ++k)
            Kernels::prefetch(x + 3 * static_cast<std::size_t>(m_layout.particle(f.slot[k])));
    }

    int m_k;
    double m_skin = 0.0;
    bool m_tight = true;
    NearList m_near;
    TileLayout m_layout;
    TilePairSearch m_search;
    Scheduler<ThreadState> m_scheduler;
    ContactSorter m_sorter;

    // Per call.
    const BroadphaseInput* m_in = nullptr;
    double m_r = 0.0, m_inv_r = 0.0, m_fixed_radius = 0.0;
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

    void find_contacts(const BroadphaseInput& in, std::vector<ParticlePair>& contacts, BroadphaseStats& stats) override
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

}  // namespace

std::unique_ptr<Broadphase> make_fixdec(const BroadphaseConfig& config)
{
    return std::make_unique<FixdecBroadphase>(config);
}

}  // namespace fixdec::broadphase_backends
