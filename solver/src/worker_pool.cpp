#include "aimpc/solver/worker_pool.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace aimpc::solver {
WorkerPool::WorkerPool(int threads, std::chrono::microseconds spin)
    : threads_(threads), spin_(spin) {
  if (threads < 1 || threads > kMaxThreads)
    throw std::invalid_argument("WorkerPool: threads must be in [1, 64], got " +
                                std::to_string(threads));
  for (int w = 1; w < threads_; ++w)
    workers_.emplace_back([this, w] { workerLoop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& t : workers_)
    t.join();
}

void WorkerPool::reservePipeline(int n) {
  if (n <= static_cast<int>(ready_.size())) return;
  ready_ = std::vector<ReadyFlag>(n);  // every flag at round 0: none is ready
  pipeline_round_ = 0;
}

void WorkerPool::split(int n, const double* weights) {
  bounds_[0] = 0;
  bounds_[threads_] = n;
  if (!weights) {
    const int chunk = (n + threads_ - 1) / threads_;
    for (int w = 1; w < threads_; ++w)
      bounds_[w] = std::min(n, w * chunk);
    return;
  }
  double total = 0.0;
  for (int i = 0; i < n; ++i)
    total += weights[i];
  // Boundary w after the item where the running sum crosses w / threads of the total (the item
  // goes to the side it lies mostly on).
  double sum = 0.0;
  int w = 1;
  for (int i = 0; i < n && w < threads_; ++i) {
    const double before = sum;
    sum += weights[i];
    while (w < threads_ && sum >= total * w / threads_) {
      const double target = total * w / threads_;
      bounds_[w++] = target - before < sum - target ? i : i + 1;
    }
  }
  for (; w < threads_; ++w)
    bounds_[w] = n;
  for (int v = 1; v <= threads_; ++v)
    bounds_[v] = std::max(bounds_[v], bounds_[v - 1]);
}

void WorkerPool::run(int n, Task task, void* context, const double* weights) {
  if (threads_ == 1 || n < 2) {
    bounds_[0] = 0;
    bounds_[threads_] = n;
    task(context, 0, 0, n);
    return;
  }
  split(n, weights);
  task_ = task;
  context_ = context;
  pending_.store(threads_ - 1, std::memory_order_relaxed);
  {
    // Under the mutex so that a worker about to sleep sees the new generation or the notify.
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_cv_.notify_all();
  if (bounds_[0] < bounds_[1]) task(context, 0, bounds_[0], bounds_[1]);
  const auto until = std::chrono::steady_clock::now() + spin_;
  while (pending_.load(std::memory_order_acquire) != 0) {
    if (std::chrono::steady_clock::now() > until) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_cv_.wait(lock, [this] { return pending_.load(std::memory_order_acquire) == 0; });
      break;
    }
    relax();
  }
}

void WorkerPool::workerLoop(int worker) {
  long seen = 0;
  for (;;) {
    const auto until = std::chrono::steady_clock::now() + spin_;
    while (generation_.load(std::memory_order_acquire) == seen && !stop_.load()) {
      if (std::chrono::steady_clock::now() > until) {
        std::unique_lock<std::mutex> lock(mutex_);
        start_cv_.wait(lock, [&] {
          return stop_.load() || generation_.load(std::memory_order_acquire) != seen;
        });
        break;
      }
      relax();
    }
    if (stop_.load()) return;
    seen = generation_.load(std::memory_order_acquire);
    const int begin = bounds_[worker], end = bounds_[worker + 1];
    if (begin < end) task_(context_, worker, begin, end);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_cv_.notify_one();
    }
  }
}

}  // namespace aimpc::solver
