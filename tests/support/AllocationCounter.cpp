#include "support/AllocationCounter.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> allocations{0};
std::atomic<bool> counting{false};

void countAllocation() {
    if (counting.load(std::memory_order_relaxed))
        allocations.fetch_add(1, std::memory_order_relaxed);
}
} // namespace

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define FLEXGRAPH_THREAD_SANITIZER 1
#endif
#endif

#ifdef FLEXGRAPH_THREAD_SANITIZER
// ThreadSanitizer's runtime defines the global operator new itself (a second
// definition does not link), so under it every allocation is counted through
// the sanitizer allocator's hook. That counts malloc as well as operator new:
// a stricter check than the replacement below.
#include <sanitizer/allocator_interface.h>

namespace {
void onMalloc(const volatile void*, std::size_t) {
    countAllocation();
}
void onFree(const volatile void*) {
}

// Installed before main: the hooks must be in place before any thread starts.
const bool hooksInstalled = __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree) > 0;

void installHooks() {
    if (!hooksInstalled)
        std::abort();
}
} // namespace

#else
// The replacements pair malloc with free by design; GCC cannot see that.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
void installHooks() {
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

long allocationsDuringSteps(Simulation& sim, int steps, int warmup) {
    installHooks();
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
