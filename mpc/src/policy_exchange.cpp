#include "aimpc/mpc/policy_exchange.h"

namespace aimpc::mpc {

void PolicyExchange::publish() {
  write_ = middle_.exchange(write_ | kFresh, std::memory_order_acq_rel) & ~kFresh;
  published_.fetch_add(1, std::memory_order_relaxed);
}

const Policy& PolicyExchange::latest() {
  if (middle_.load(std::memory_order_acquire) & kFresh)
    read_ = middle_.exchange(read_, std::memory_order_acq_rel) & ~kFresh;
  return buffers_[read_];
}

}  // namespace aimpc::mpc
