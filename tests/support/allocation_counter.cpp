#include "tests/support/allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

// The replacements are kept out of line so that GCC does not pair an inlined
// free() with a new-expression (-Wmismatched-new-delete).
namespace {
std::atomic<long> g_allocations{0};

[[gnu::noinline]] void* CountedAllocate(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void Release(void* p) noexcept { std::free(p); }
}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) { return CountedAllocate(size); }
[[gnu::noinline]] void* operator new[](std::size_t size) { return CountedAllocate(size); }
[[gnu::noinline]] void operator delete(void* p) noexcept { Release(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { Release(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { Release(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { Release(p); }

namespace sssp::testing {
long AllocationCount() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace sssp::testing
