// Counts heap allocations made through global operator new in this test binary, to prove that
// hot paths (an MPC iteration, a control tick, a dynamics call) allocate nothing after warm-up.
#pragma once

#include <cstddef>

namespace aimpc::testing {

// Number of operator new calls since program start (all threads).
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
