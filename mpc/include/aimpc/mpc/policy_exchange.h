// Lock-free hand-over of policies from the MPC thread to the control loop (triple buffer):
// the writer fills a private buffer and publishes it with one atomic exchange; the reader takes
// the newest published buffer with one atomic exchange and never waits. Both sides keep their
// buffer until their next call, so a policy being evaluated is never overwritten. Buffers are
// reused: no allocation after the first few policies of the same size.
#pragma once

#include <atomic>

#include "aimpc/mpc/policy.h"

namespace aimpc::mpc {

class PolicyExchange {
 public:
  // Writer side: the buffer to fill, then publish().
  Policy& writeBuffer() { return buffers_[write_]; }
  void publish();
  // Reader side: the newest policy published so far (an empty policy before the first).
  const Policy& latest();
  long published() const { return published_.load(std::memory_order_relaxed); }

 private:
  static constexpr int kFresh = 4;
  Policy buffers_[3];
  int write_ = 0, read_ = 1;
  std::atomic<int> middle_{2};
  std::atomic<long> published_{0};
};

}  // namespace aimpc::mpc
