#pragma once
// Counting heap allocations in tests (the hot paths must not allocate). The counter replaces
// the global allocation functions of the test binary (allocation_counter.cpp), once for all
// tests.
#include <functional>

namespace aiauv::test {

struct AllocationCounts {
  long news = 0;     ///< operator new calls
  long mallocs = 0;  ///< malloc/calloc/realloc calls (0 where they are not counted)
  long total() const { return news + mallocs; }
};

/// Whether malloc/calloc/realloc are counted too (glibc without sanitizers).
bool countsMalloc();

/// True in an AddressSanitizer build: ASan's own allocator bookkeeping makes the counts
/// meaningless, so the counting tests skip themselves (AIAUV_SKIP_IF_ASAN).
constexpr bool underAddressSanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

/// Runs f and returns the allocations it made (only the calling code's; keep other threads
/// idle).
AllocationCounts countAllocations(const std::function<void()>& f);

}  // namespace aiauv::test

/// First statement of a test that counts allocations.
#define AIAUV_SKIP_IF_ASAN()                                                         \
  do {                                                                               \
    if (::aiauv::test::underAddressSanitizer())                                      \
      GTEST_SKIP() << "allocation counts are not meaningful under AddressSanitizer"; \
  } while (false)
