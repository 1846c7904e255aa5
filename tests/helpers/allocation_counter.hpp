#pragma once
// Counts heap allocations: replaces the global operator new and delete of the test executable
// that includes this (exactly one source file of it may). allocations() is the count so far.
#include <atomic>
#include <cstdlib>
#include <new>

namespace snake_dc::test {
inline std::atomic<long>& allocation_count() {
  static std::atomic<long> count{0};
  return count;
}
/// Heap allocations made by this process so far.
inline long allocations() { return allocation_count().load(); }
}  // namespace snake_dc::test

void* operator new(std::size_t size) {
  snake_dc::test::allocation_count().fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
