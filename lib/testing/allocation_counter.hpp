#pragma once
// Counts the heap allocations of a stretch of code, for tests that prove a path allocation-free.
// Link gravcomp_allocation_counter into the test program: it replaces the global allocators.
// Counting is global (every thread) and only while a watch is armed; nothing inside an armed
// stretch should call GoogleTest, whose assertions allocate.
#include <cstdlib>  // defines __GLIBC__ where it applies

// Under AddressSanitizer the malloc family is the sanitizer's own: only operator new is counted.
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define GRAVCOMP_TEST_COUNTS_MALLOC 1
#else
#define GRAVCOMP_TEST_COUNTS_MALLOC 0
#endif

namespace gravcomp::testing {

struct AllocationCounts {
  long news = 0, deletes = 0, mallocs = 0, frees = 0;
  long total() const { return news + deletes + mallocs + frees; }
};

/// Armed from construction until stop() or destruction.
class AllocationWatch {
 public:
  AllocationWatch();
  AllocationWatch(const AllocationWatch&) = delete;
  AllocationWatch& operator=(const AllocationWatch&) = delete;
  AllocationCounts stop();
  ~AllocationWatch();
};

/// True when this program's allocations are being counted: operator new and (on glibc) malloc,
/// each seen once. A test of "no allocation" asserts it first, so it cannot pass vacuously.
bool countsAllocations();

}  // namespace gravcomp::testing

/// The first line of every test that proves a path allocation-free: the test fails, not passes,
/// when the counter counts nothing, also when it runs alone (--gtest_filter) without the
/// counter's own test. A GoogleTest assertion, expanded where it is used (no gtest here).
#define GRAVCOMP_ASSERT_COUNTS_ALLOCATIONS() \
  ASSERT_TRUE(::gravcomp::testing::countsAllocations()) << "the allocation counter counts nothing: this test would pass vacuously"

namespace gravcomp::testing {

}  // namespace gravcomp::testing
