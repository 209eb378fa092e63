#pragma once
// A counting global operator new for tests: proves that code which must run
// inside the control tick allocates nothing. Linking leggo_test_support
// replaces the global allocation functions for the whole test binary.

#include <cstddef>

namespace leggo::test {

/// Heap allocations made by this process so far (every operator new variant).
std::size_t allocationCount();

/// Counts the allocations made between its construction and count().
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocationCount()) {}
  std::size_t count() const { return allocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace leggo::test
