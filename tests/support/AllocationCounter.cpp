#include "support/AllocationCounter.h"

#include <atomic>
#include <cstdlib>
#include <new>
#include <stdexcept>

namespace {
std::atomic<long> allocations{0};
std::atomic<bool> counting{false};
} // namespace

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define FLEXGRAPH_THREAD_SANITIZER 1
#endif
#endif

#ifdef FLEXGRAPH_THREAD_SANITIZER
// ThreadSanitizer's runtime defines the global operator new itself (a second
// definition does not link), and its allocator hook sees every malloc, the C
// libraries' included (it counted 20 per step of the bar where operator new
// counts none): no count of operator new alone. The release and asan builds
// count.
namespace {
constexpr bool counting_available = false;
} // namespace

#else
// The replacements pair malloc with free by design; GCC cannot see that.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
constexpr bool counting_available = true;

void countAllocation() {
    if (counting.load(std::memory_order_relaxed))
        allocations.fetch_add(1, std::memory_order_relaxed);
}
} // namespace

void* operator new(std::size_t n) {
    countAllocation();
    if (void* p = std::malloc(n == 0 ? 1 : n))
        return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
    return operator new(n);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
#endif

namespace flexgraph::test {

bool countsAllocations() {
    return counting_available;
}

long allocationsDuringSteps(Simulation& sim, int steps, int warmup) {
    if (!counting_available)
        throw std::logic_error("allocationsDuringSteps: no allocation count in this build (ThreadSanitizer)");
    for (int i = 0; i < warmup; ++i)
        sim.step();
    allocations = 0;
    counting = true;
    for (int i = 0; i < steps; ++i)
        sim.step();
    counting = false;
    return allocations.load();
}

} // namespace flexgraph::test
