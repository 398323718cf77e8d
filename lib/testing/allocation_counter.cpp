// Counting replacements for the global operator new and delete (every sized / aligned / nothrow
// form) and, on glibc, the malloc family (Eigen's dynamic storage calls std::malloc directly and
// would slip past operator new). Linked into a test program, they see every allocation it makes.
#include "allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>


namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_new_calls{0};     // operator new / new[] (any form)
std::atomic<long> g_delete_calls{0};  // operator delete / delete[] (any form, non-null)
std::atomic<long> g_malloc_calls{0};  // malloc, calloc, realloc, aligned allocators
std::atomic<long> g_free_calls{0};    // free (non-null)

inline void countIf(std::atomic<long>& counter) {
  if (g_armed.load(std::memory_order_relaxed)) counter.fetch_add(1, std::memory_order_relaxed);
}

void* allocate(std::size_t size) {
  countIf(g_new_calls);
  return std::malloc(size ? size : 1);
}
void* allocateAligned(std::size_t size, std::align_val_t alignment) {
  countIf(g_new_calls);
  const std::size_t a = static_cast<std::size_t>(alignment) < sizeof(void*) ? sizeof(void*)
                                                                            : static_cast<std::size_t>(alignment);
  void* p = nullptr;
  if (posix_memalign(&p, a, size ? size : 1) != 0) return nullptr;
  return p;
}
void release(void* p) noexcept {
  if (!p) return;
  countIf(g_delete_calls);
  std::free(p);
}
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = allocate(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  if (void* p = allocateAligned(size, alignment)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  if (void* p = allocateAligned(size, alignment)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocateAligned(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocateAligned(size, alignment);
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }

#if GRAVCOMP_TEST_COUNTS_MALLOC
// glibc lets a program supply its own malloc family; these forward to glibc's allocator.
extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void __libc_free(void* p) noexcept;

void* malloc(std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_realloc(p, size);
}
void free(void* p) noexcept {
  if (p) countIf(g_free_calls);
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  countIf(g_malloc_calls);
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace gravcomp::testing {

AllocationWatch::AllocationWatch() {
  g_new_calls = g_delete_calls = g_malloc_calls = g_free_calls = 0;
  g_armed.store(true);
}

AllocationCounts AllocationWatch::stop() {
  g_armed.store(false);
  return AllocationCounts{g_new_calls.load(), g_delete_calls.load(), g_malloc_calls.load(), g_free_calls.load()};
}

AllocationWatch::~AllocationWatch() { g_armed.store(false); }

namespace {
// Kept where the compiler cannot prove them unused, so the allocations are not optimised away.
void* volatile g_sink = nullptr;
}  // namespace

bool countsAllocations() {
  AllocationCounts counts;
  {
    AllocationWatch watch;
    int* object = new int(7);
    g_sink = object;
    void* block = std::malloc(64);
    g_sink = block;
    std::free(block);
    delete object;
    counts = watch.stop();
  }
  return counts.news >= 1 && counts.deletes >= 1 && (!GRAVCOMP_TEST_COUNTS_MALLOC || (counts.mallocs >= 1 && counts.frees >= 1));
}

}  // namespace gravcomp::testing
