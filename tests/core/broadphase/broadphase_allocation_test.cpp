// Backends must not allocate once their buffers have grown to the working size. The global
// operator new of this test binary is replaced by one that counts while counting is switched on
// (it forwards to malloc, so it changes nothing else).
#include "broadphase_test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

}  // namespace

void* operator new(std::size_t size)
{
    if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace fixdec {
namespace {

long allocations_of_one_call(Broadphase& backend, const BroadphaseInput& in, std::vector<ParticlePair>& contacts)
{
    BroadphaseStats stats;
    g_allocations = 0;
    g_counting = true;
    backend.find_contacts(in, contacts, stats);
    g_counting = false;
    return g_allocations.load();
}

TEST(BroadphaseAllocation, CounterSeesAllocations)
{
    g_allocations = 0;
    g_counting = true;
    auto* v = new std::vector<ParticlePair>(1000);
    g_counting = false;
    delete v;
    EXPECT_EQ(g_allocations.load(), 2);
}

TEST(BroadphaseAllocation, NoAllocationAfterWarmUp)
{
    // nanoflann rebuilds its node pool (with malloc, which this counter does not see) and FCL
    // rebalances its tree on every call: those two libraries allocate by design and are not held
    // to this.
    const SyntheticConfiguration c = crumpled_ball(48, 3);
    const BroadphaseInput in = test::input_of(c);
    for (const BroadphaseBackend name : enum_values<BroadphaseBackend>()) {
        BroadphaseConfig config;
        config.backend = name;
        auto backend = make_broadphase(config);
        std::vector<ParticlePair> contacts;
        BroadphaseStats stats;
        backend->find_contacts(in, contacts, stats);  // warm-up
        const long allocations = allocations_of_one_call(*backend, in, contacts);
        if (name != BroadphaseBackend::kdtree && name != BroadphaseBackend::fcl) {
            EXPECT_EQ(allocations, 0) << name;
        }
        EXPECT_FALSE(contacts.empty()) << name;
    }
}

// Single-threaded only: with threads, a worker that first joins in a later call creates its
// buffers then, so a zero count would depend on scheduling.
TEST(BroadphaseAllocation, FixdecEveryModeAndTileSizeAfterWarmUp)
{
    const SyntheticConfiguration c = accordion_fold(64);
    const BroadphaseInput in = test::input_of(c);
    for (const char* mode : {"tight", "fixed"})
        for (int k : {1, 2, 3}) {
            BroadphaseConfig config;
            config.backend = BroadphaseBackend::fixdec;
            config.radius_mode = *enum_from_name<RadiusMode>(mode);
            config.k = k;
            auto backend = make_broadphase(config);
            std::vector<ParticlePair> contacts;
            BroadphaseStats stats;
            backend->find_contacts(in, contacts, stats);
            EXPECT_EQ(allocations_of_one_call(*backend, in, contacts), 0) << mode << " k=" << k;
        }
}

// The default configuration on a dense configuration: the second call switches to the dense tile
// size (warmed by the first call), and neither it nor the third allocates.
TEST(BroadphaseAllocation, FixdecTileSizeSwitchAfterWarmUp)
{
    const SyntheticConfiguration c = crumpled_ball(48, 3);
    const BroadphaseInput in = test::input_of(c);
    for (double skin : {0.0, 0.25}) {
        BroadphaseConfig config;
        config.backend = BroadphaseBackend::fixdec;
        config.skin = skin;
        auto backend = make_broadphase(config);
        std::vector<ParticlePair> contacts;
        BroadphaseStats first, second;
        backend->find_contacts(in, contacts, first);
        ASSERT_GT(contacts.size(), 1.2 * c.x.cols());
        EXPECT_EQ(allocations_of_one_call(*backend, in, contacts), 0) << "skin " << skin << ", the switching call";
        backend->find_contacts(in, contacts, second);
        EXPECT_LT(second.clusters, first.clusters) << "skin " << skin << ": no switch to larger tiles";
        EXPECT_EQ(allocations_of_one_call(*backend, in, contacts), 0) << "skin " << skin;
    }
}

}  // namespace
}  // namespace fixdec
