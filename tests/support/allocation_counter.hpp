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

/// Runs f and returns the allocations it made (only the calling code's; keep other threads
/// idle).
AllocationCounts countAllocations(const std::function<void()>& f);

}  // namespace aiauv::test
