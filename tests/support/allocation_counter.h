// Counts heap allocations made in this test binary (global operator new and malloc & co.), to prove
// that hot paths (an MPC iteration, a control tick, a dynamics call) allocate nothing after
// warm-up.
#pragma once

#include <cstddef>

namespace aimpc::testing {

// Number of heap allocations since program start (all threads): operator new and the C
// allocator (malloc, calloc, realloc, aligned_alloc, memalign, posix_memalign: Eigen's).
std::size_t allocationCount();

// Counts the allocations made while it is alive.
class AllocationScope {
 public:
  AllocationScope() : start_(allocationCount()) {}
  std::size_t count() const { return allocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace aimpc::testing
