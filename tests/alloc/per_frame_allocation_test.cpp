// The engine's per-frame path allocates nothing after warm-up: this binary interposes malloc
// and friends (glibc lets the executable define them) and counts calls while frames run.
// Built only without sanitizers, which interpose malloc themselves.
#include "core/broadphase/broadphase.hpp"
#include "core/broadphase/sorted_cell_grid.hpp"
#include "core/engine/engine.hpp"
#include "core/scene/scene.hpp"
#include "support/data_dir.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <execinfo.h>
#include <ostream>
#include <unistd.h>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
thread_local bool t_in_trace = false;
// With FIXDEC_ALLOC_TRACE=1 every counted allocation prints its call stack (to find the culprit).
inline void count()
{
    if (!g_counting.load(std::memory_order_relaxed)) return;
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    static const bool trace = std::getenv("FIXDEC_ALLOC_TRACE") != nullptr;
    if (trace && !t_in_trace) {
        t_in_trace = true;
        void* frames[16];
        const int n = backtrace(frames, 16);
        backtrace_symbols_fd(frames, n, 2);
        write(2, "----\n", 5);
        t_in_trace = false;
    }
}
}  // namespace

extern "C" {
void* malloc(std::size_t n)
{
    count();
    return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b)
{
    count();
    return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n)
{
    count();
    return __libc_realloc(p, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n)
{
    count();
    *out = __libc_memalign(align, n);
    return *out ? 0 : 12;
}
void* aligned_alloc(std::size_t align, std::size_t n)
{
    count();
    return __libc_memalign(align, n);
}
}

namespace fixdec {
namespace {

struct Case {
    const char* scene;
    BroadphaseBackend backend;
    const char* response = "";  // "": the scene's
    friend void PrintTo(const Case& c, std::ostream* os)
    {
        *os << c.scene << "/" << name_of(c.backend) << "/" << c.response;
    }
};

class PerFrameAllocation : public ::testing::TestWithParam<Case> {};

TEST_P(PerFrameAllocation, NoAllocationAfterWarmUp)
{
    Scene s = load_scene((test::source_dir() / "cases" / (std::string(GetParam().scene) + ".toml")).string());
    s.oracles.clear();
    for (auto& e : s.effects)
        if (e.type == EffectType::self_collision) {
            e.broadphase.backend = GetParam().backend;
            if (*GetParam().response) e.response = *enum_from_name<Response>(GetParam().response);
        }
    Engine e(s);
    // Warm-up: buffers grow to the working size of this trajectory.
    for (int f = 0; f < 40; ++f) e.step_frame();
    g_allocations = 0;
    g_counting = true;
    for (int f = 0; f < 10; ++f) e.step_frame();
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << GetParam().scene << " / " << name_of(GetParam().backend);
}

INSTANTIATE_TEST_SUITE_P(Engine, PerFrameAllocation,
                         // crumple-squeeze with fixdec: the squeeze tightens after warm-up, so the pair kernel's
                         // buffers must already be at their largest size (they once grew there).
                         ::testing::Values(Case{"hanging-1", BroadphaseBackend::fixdec},
                                           Case{"accordion-fold", BroadphaseBackend::fixdec},
                                           Case{"crumple-squeeze", BroadphaseBackend::fixdec},
                                           Case{"drop-on-sphere", BroadphaseBackend::fixdec},
                                           Case{"accordion-fold", BroadphaseBackend::grid},
                                           Case{"accordion-fold", BroadphaseBackend::spatial_hash},
                                           Case{"accordion-fold", BroadphaseBackend::brute},
                                           Case{"accordion-fold", BroadphaseBackend::fixdec_seed},
                                           Case{"accordion-fold", BroadphaseBackend::fixdec, "ccd"},
                                           Case{"crumple-squeeze", BroadphaseBackend::fixdec, "ccd"},
                                           Case{"accordion-fold", BroadphaseBackend::fixdec, "proximity"},
                                           Case{"crumple-squeeze", BroadphaseBackend::fixdec, "proximity"}),
                         [](const auto& info) {
                             std::string n =
                                 std::string(info.param.scene) + "_" + std::string(name_of(info.param.backend));
                             if (*info.param.response) n += std::string("_") + info.param.response;
                             for (auto& ch : n)
                                 if (ch == '-') ch = '_';
                             return n;
                         });

// The sorted-cell grid under every cell-based backend: once built for a point count, a later
// build with the same count allocates nothing, whether the points gather into one cell or spread
// over the widest range the counting sort takes (it once grew its buckets there, inside a frame
// of the accordion case).
TEST(PerFrameAllocation, SortedCellGridReusesItsBuffersAtAnySpread)
{
    constexpr std::uint32_t kCount = 1000;
    std::vector<Vec3> points(kCount);
    SortedCellGrid grid;
    auto build = [&](double spread) {
        // A line of points `spread` cells long: the keys run up to about the spread.
        for (std::uint32_t k = 0; k < kCount; ++k) points[k] = Vec3(0.5, 0.5, spread * k / kCount);
        grid.build(kCount, Vec3::Zero(), 1.0, [&](std::uint32_t k) { return points[k]; });
    };
    build(1.0);
    const std::uint32_t gathered = grid.cell_count();
    g_allocations = 0;
    g_counting = true;
    build(2.0 * kCount + 4000.0);  // the dense (counting-sort) branch at its widest
    const std::uint32_t spread = grid.cell_count();
    build(1.0e6);  // the radix branch
    build(0.0);    // one cell
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0);
    EXPECT_LT(gathered, spread);  // the builds did spread the points over more cells
    EXPECT_EQ(spread, kCount);
}

TEST(PerFrameAllocation, CounterSeesAllocations)
{
    g_allocations = 0;
    g_counting = true;
    void* volatile p = std::malloc(64);
    std::free(p);
    auto* v = new std::vector<int>(100);
    delete v;
    g_counting = false;
    EXPECT_GE(g_allocations.load(), 2);
}

}  // namespace
}  // namespace fixdec
