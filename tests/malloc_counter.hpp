// malloc_counter.hpp: counts every heap allocation of the test process while g_counting is set
// (glibc; not under ASan, which brings its own allocator). Included by one file of a test
// program, which then has PLAYFUL_COUNT_MALLOC defined.
#pragma once

#include <atomic>
#include <cstddef>
#include <vector>

// count every heap allocation of the process while g_counting is set (glibc; not under ASan)
#if !defined(__SANITIZE_ADDRESS__) && defined(__GLIBC__)
#define PLAYFUL_COUNT_MALLOC 1
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* malloc(std::size_t size) noexcept {
  if (g_counting) ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  if (g_counting) ++g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  if (g_counting) ++g_allocations;
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  if (g_counting) ++g_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  if (g_counting) ++g_allocations;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;
}
}
// the allocations the counter saw of one made on purpose (> 0: it counts, so a count of 0
// elsewhere means something)
inline long malloc_counter_probe() {
  g_allocations = 0;
  g_counting = true;
  auto* probe = new std::vector<double>(100);
  g_counting = false;
  delete probe;
  return g_allocations.load();
}
#endif
