#pragma once
// A counting global operator new: proves (tests) and measures (`leggo bench
// tick`) that code which must run inside the control tick allocates nothing.
// Linking leggo_alloc_counter replaces the global allocation functions of the
// whole program with ones that count (one relaxed atomic increment each).

#include <cstddef>

namespace leggo::diagnostics {

/// Heap allocations made by this process so far (every operator new variant).
std::size_t allocationCount();

/// Heap allocations made by the calling thread so far.
std::size_t threadAllocationCount();

/// Counts the allocations `Count` sees between its construction and count().
template <std::size_t (*Count)()>
class CountSince {
 public:
  CountSince() : start_(Count()) {}
  std::size_t count() const { return Count() - start_; }

 private:
  std::size_t start_;
};

/// By the whole process.
using AllocationCounter = CountSince<allocationCount>;
/// By the constructing thread alone: for code that runs beside a library's
/// own threads (iceoryx's runtime keeps a keep-alive task that allocates on
/// its own schedule, whatever this thread does).
using ThreadAllocationCounter = CountSince<threadAllocationCount>;

}  // namespace leggo::diagnostics
