// FixDeC's pair kernels alone (core/broadphase/details/fixdec_kernels.hpp): the SSE2 kernels and
// their scalar twins give identical survivors, hits (in order) and candidate counts on random
// lanes, and both find every pair closer than r among the lanes they are given.
#include "core/broadphase/details/fixdec_kernels.hpp"
#include "core/broadphase/details/fixdec_tile_layout.hpp"
#include "core/cloth/synthetic_configurations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fixdec {
namespace {

using namespace broadphase_backends::fixdec_details;

class Random {
public:
    explicit Random(std::uint64_t seed) : m_state(seed) {}
    double uniform()  // [0, 1)
    {
        m_state = m_state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(m_state >> 11) * 0x1p-53;
    }
    int below(int n) { return static_cast<int>(uniform() * n); }

private:
    std::uint64_t m_state;
};

// A tile's lanes in units of r: `count` members scattered in a ball of radius `spread` around
// `centre` (clustered along a random fold so that close pairs are common), padded like TileLayout.
struct RandomTile {
    std::vector<float> x, y, z, gi, gj;
    TileLanes lanes;

    RandomTile(Random& rnd, std::uint32_t count, std::array<float, 3> centre, float spread, std::uint32_t slot)
    {
        const std::uint32_t padded = (count + 3) / 4 * 4;
        x.assign(padded, kFar);
        y.assign(padded, kFar);
        z.assign(padded, kFar);
        gi.assign(padded, -kFar);
        gj.assign(padded, -kFar);
        for (std::uint32_t u = 0; u < count; ++u) {
            const bool layer = rnd.uniform() < 0.5;
            x[u] = centre[0] + static_cast<float>((2.0 * rnd.uniform() - 1.0) * spread);
            y[u] = centre[1] + static_cast<float>((2.0 * rnd.uniform() - 1.0) * spread);
            z[u] = centre[2] + static_cast<float>((layer ? 0.3 : -0.3) + (2.0 * rnd.uniform() - 1.0) * 0.4);
            gi[u] = static_cast<float>(rnd.below(12));
            gj[u] = static_cast<float>(rnd.below(12));
        }
        lanes = TileLanes{x.data(), y.data(), z.data(), gi.data(), gj.data(), slot, count};
    }
};

void expect_same(const Survivors& a, const Survivors& b, const std::string& what)
{
    ASSERT_EQ(a.n, b.n) << what;
    for (std::uint32_t k = 0; k < a.n; ++k) {
        EXPECT_EQ(a.x[k], b.x[k]) << what << " entry " << k;
        EXPECT_EQ(a.y[k], b.y[k]) << what << " entry " << k;
        EXPECT_EQ(a.z[k], b.z[k]) << what << " entry " << k;
        EXPECT_EQ(a.gi[k], b.gi[k]) << what << " entry " << k;
        EXPECT_EQ(a.gj[k], b.gj[k]) << what << " entry " << k;
        EXPECT_EQ(a.slot[k], b.slot[k]) << what << " entry " << k;
    }
    for (std::uint32_t g = 0; g < (a.n + 3) / 4; ++g) EXPECT_EQ(a.live[g], b.live[g]) << what << " group " << g;
}

using Hits = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

struct KernelRun {
    Survivors fa, fb;
    DuoBoxes duos;
    Hits hits;
    std::uint64_t candidates = 0;
    explicit KernelRun(std::size_t capacity = 256)
    {
        fa.reserve(capacity);
        fb.reserve(capacity);
        duos.reserve(capacity / 2);
    }
};

struct PairSetup {
    std::array<float, 3> lo, hi;  // a's box inflated by the reach, in the pair frame
    float radius_sq;
    float limit, reach;
    float rings;
};

// One float tile pair as FixdecTiles::float_pair runs it: b's members filtered against a's sphere
// and box, then survivor_tests with the shorter list outside.
template <class K>
void run_pair(KernelRun& run, const RandomTile& a, const RandomTile& b, const PairSetup& p, bool neighbours)
{
    K::filter(run.fb, b.lanes, 0.0f, 0.0f, 0.0f, p.lo, p.hi, 0.0f, 0.0f, 0.0f, p.radius_sq);
    K::filter(run.fa, a.lanes, 0.0f, 0.0f, 0.0f, {-kFar, -kFar, -kFar}, {kFar, kFar, kFar}, 0.0f, 0.0f, 0.0f, kFar);
    Survivors& outer = run.fa.n <= run.fb.n ? run.fa : run.fb;
    Survivors& inner = run.fa.n <= run.fb.n ? run.fb : run.fa;
    inner.pad();
    K::survivor_tests(outer, inner, run.duos, p.limit, p.reach, neighbours, p.rings, run.candidates,
                      [&](std::uint32_t s, std::uint32_t t) { run.hits.emplace_back(s, t); });
}

PairSetup random_setup(Random& rnd)
{
    PairSetup p{};
    const float half = static_cast<float>(1.0 + 3.0 * rnd.uniform());
    p.lo = {-half, -half, -half};
    p.hi = {half, half, half};
    p.radius_sq = static_cast<float>(half * half * (0.5 + rnd.uniform()));
    const float delta = static_cast<float>(8.0 * 0x1p-16);
    p.reach = 1.0f + delta;
    p.limit = round_up_float((1.0 + delta) * (1.0 + delta));
    p.rings = static_cast<float>(rnd.below(3));
    return p;
}

float float_d2(float ax, float ay, float az, float bx, float by, float bz)
{
    const float dx = ax - bx, dy = ay - by, dz = az - bz;
    return dx * dx + dy * dy + dz * dz;
}

#if defined(__SSE2__)
TEST(FixdecKernels, ScalarTwinsMatchSse2OnRandomLanes)
{
    Random rnd(2024);
    std::uint64_t hits = 0, survivors = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const std::string what = "trial " + std::to_string(trial);
        const auto count_a = static_cast<std::uint32_t>(1 + rnd.below(81)),
                   count_b = static_cast<std::uint32_t>(1 + rnd.below(81));
        const float spread = static_cast<float>(0.5 + 3.0 * rnd.uniform());
        const RandomTile a(rnd, count_a, {0.0f, 0.0f, 0.0f}, spread, 100);
        const std::array<float, 3> offset = {static_cast<float>(rnd.uniform() * 2.0 * spread),
                                             static_cast<float>(rnd.uniform()), 0.0f};
        const RandomTile b(rnd, count_b, offset, spread, 1000);
        const PairSetup setup = random_setup(rnd);
        const bool neighbours = rnd.uniform() < 0.5;
        KernelRun sse, scalar;
        run_pair<Sse2Kernels>(sse, a, b, setup, neighbours);
        run_pair<ScalarKernels>(scalar, a, b, setup, neighbours);
        expect_same(sse.fa, scalar.fa, what + " fa");
        expect_same(sse.fb, scalar.fb, what + " fb");
        EXPECT_EQ(sse.hits, scalar.hits) << what;
        EXPECT_EQ(sse.candidates, scalar.candidates) << what;
        hits += sse.hits.size();
        survivors += sse.fb.n;
    }
    // The random lanes exercise the kernels: many survivors and hits, not empty lists.
    EXPECT_GT(survivors, 4000u);
    EXPECT_GT(hits, 2000u);
}

// Inner lists of more than 64 duos (tiles of k >= 6): survivor_tests gathers the admitted duos
// of each point 64 at a time; the twins still agree.
TEST(FixdecKernels, ScalarTwinsMatchSse2OnListsLongerThanOneChunk)
{
    Random rnd(99);
    std::uint64_t long_lists = 0, hits = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const std::string what = "trial " + std::to_string(trial);
        const auto count_a = static_cast<std::uint32_t>(130 + rnd.below(400)),
                   count_b = static_cast<std::uint32_t>(130 + rnd.below(400));
        const RandomTile a(rnd, count_a, {0.0f, 0.0f, 0.0f}, 4.0f, 100);
        const RandomTile b(rnd, count_b, {static_cast<float>(rnd.uniform()), 0.5f, 0.0f}, 4.0f, 5000);
        PairSetup setup = random_setup(rnd);
        setup.lo = {-kFar, -kFar, -kFar};  // every member of b survives: long lists on both sides
        setup.hi = {kFar, kFar, kFar};
        setup.radius_sq = kFar;
        const bool neighbours = trial % 2 == 0;
        KernelRun sse(1088), scalar(1088);
        run_pair<Sse2Kernels>(sse, a, b, setup, neighbours);
        run_pair<ScalarKernels>(scalar, a, b, setup, neighbours);
        expect_same(sse.fa, scalar.fa, what + " fa");
        expect_same(sse.fb, scalar.fb, what + " fb");
        EXPECT_EQ(sse.hits, scalar.hits) << what;
        EXPECT_EQ(sse.candidates, scalar.candidates) << what;
        long_lists += std::max(sse.fa.n, sse.fb.n) > 2 * 64 ? 1 : 0;
        hits += sse.hits.size();
    }
    EXPECT_EQ(long_lists, 60u);
    EXPECT_GT(hits, 2000u);
}
#endif

// Every live non-neighbour pair closer than r (1 in local units) of the survivor lists is a hit,
// every hit is below the limit, and each is reported once.
template <class K>
void expect_pairs_found(const char* name)
{
    Random rnd(77);
    std::uint64_t close = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const std::string what = std::string(name) + " trial " + std::to_string(trial);
        const RandomTile a(rnd, static_cast<std::uint32_t>(1 + rnd.below(81)), {0.0f, 0.0f, 0.0f}, 2.0f, 0);
        const RandomTile b(rnd, static_cast<std::uint32_t>(1 + rnd.below(81)), {1.0f, 0.5f, 0.0f}, 2.0f, 500);
        const PairSetup setup = random_setup(rnd);
        const bool neighbours = trial % 2 == 0;
        KernelRun run;
        run_pair<K>(run, a, b, setup, neighbours);
        const std::set<std::pair<std::uint32_t, std::uint32_t>> found(run.hits.begin(), run.hits.end());
        EXPECT_EQ(found.size(), run.hits.size()) << what << ": a pair reported twice";
        const Survivors& outer = run.fa.n <= run.fb.n ? run.fa : run.fb;
        const Survivors& inner = run.fa.n <= run.fb.n ? run.fb : run.fa;
        std::uint64_t want_tested = 0;
        for (std::uint32_t u = 0; u < outer.n; ++u)
            for (std::uint32_t v = 0; v < inner.n; ++v) {
                if (!((outer.live[u / 4] >> (u % 4)) & 1u) || !((inner.live[v / 4] >> (v % 4)) & 1u)) continue;
                if (neighbours && std::fabs(outer.gi[u] - inner.gi[v]) <= setup.rings &&
                    std::fabs(outer.gj[u] - inner.gj[v]) <= setup.rings)
                    continue;
                ++want_tested;
                const float d2 = float_d2(outer.x[u], outer.y[u], outer.z[u], inner.x[v], inner.y[v], inner.z[v]);
                const bool hit = found.count({outer.slot[u], inner.slot[v]}) > 0;
                if (d2 < 1.0f) {
                    ++close;
                    EXPECT_TRUE(hit) << what << ": pair " << outer.slot[u] << ", " << inner.slot[v] << " at d^2 " << d2;
                }
                if (hit) {
                    EXPECT_LT(d2, setup.limit) << what;
                }
            }
        // The duo bounds cull: fewer lanes tested than live pairs, at least the hits.
        EXPECT_LE(run.candidates, want_tested) << what;
        EXPECT_GE(run.candidates, run.hits.size()) << what;
    }
    EXPECT_GT(close, 1000u) << name;
}

TEST(FixdecKernels, SurvivorTestsFindEveryPairCloserThanR)
{
    expect_pairs_found<ScalarKernels>("scalar");
#if defined(__SSE2__)
    expect_pairs_found<Sse2Kernels>("sse2");
    EXPECT_STREQ(Kernels::kName, "sse2") << "an SSE2 build runs the SSE2 kernels";
#else
    EXPECT_STREQ(Kernels::kName, "scalar");
#endif
}

// tile_tests on the folded tiles of real layouts: the twins agree, and every non-neighbour
// member pair of a tile closer than r is a hit.
TEST(FixdecKernels, TileTestsOfFoldedTilesAgreeAndFindEveryPair)
{
    std::uint64_t close = 0, tiles = 0;
    // k = 12: tiles of 625 members, 313 duos, several chunks of 64 in the SSE2 kernel.
    for (const int k : {4, 12})
        for (const SyntheticConfiguration& c : {crumpled_ball(45, 8), accordion_fold(45, 12, 0.4)}) {
            TileLayout layout(k);
            layout.build(c.grid, c.neighbour_rings);
            const TileScale scale{c.thickness, 1.0 / c.thickness, k * c.max_spring_length, true};
            for (std::size_t t = 0; t < layout.size(); ++t) layout.measure(t, c.x, scale);
            for (const Tile& t : layout.tiles()) {
                if (!t.self_test) continue;
                ++tiles;
                const float delta = static_cast<float>((2.0 * t.rn + 1.0) * 0x1p-16);
                const float limit = round_up_float((1.0 + delta) * (1.0 + delta));
                const std::uint8_t* lanes = layout.shape(t).lanes.data();
                Hits scalar_hits, sse_hits;
                std::uint64_t scalar_candidates = 0, sse_candidates = 0;
                ScalarKernels::tile_tests(layout.lanes(t), layout.duos(t), limit, 1.0f + delta, lanes,
                                          scalar_candidates,
                                          [&](std::uint32_t s, std::uint32_t q) { scalar_hits.emplace_back(s, q); });
#if defined(__SSE2__)
                Sse2Kernels::tile_tests(layout.lanes(t), layout.duos(t), limit, 1.0f + delta, lanes, sse_candidates,
                                        [&](std::uint32_t s, std::uint32_t q) { sse_hits.emplace_back(s, q); });
                EXPECT_EQ(sse_hits, scalar_hits) << c.name << " tile at slot " << t.slot;
                EXPECT_EQ(sse_candidates, scalar_candidates) << c.name << " tile at slot " << t.slot;
#endif
                const std::set<std::pair<std::uint32_t, std::uint32_t>> found(scalar_hits.begin(), scalar_hits.end());
                const TileLanes m = layout.lanes(t);
                for (std::uint32_t u = 0; u < t.count; ++u)
                    for (std::uint32_t v = u + 1; v < t.count; ++v) {
                        if (c.grid.chebyshev(layout.particle(t.slot + u), layout.particle(t.slot + v)) <=
                            c.neighbour_rings)
                            continue;
                        if (float_d2(m.x[u], m.y[u], m.z[u], m.x[v], m.y[v], m.z[v]) >= 1.0f) continue;
                        ++close;
                        EXPECT_TRUE(found.count({t.slot + u, t.slot + v}))
                            << c.name << ": slots " << t.slot + u << ", " << t.slot + v;
                    }
            }
        }
    EXPECT_GT(tiles, 20u);
    EXPECT_GT(close, 200u);
}

}  // namespace
}  // namespace fixdec
