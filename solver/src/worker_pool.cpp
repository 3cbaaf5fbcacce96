#include "aimpc/solver/worker_pool.h"

#include <algorithm>

namespace aimpc::solver {

WorkerPool::WorkerPool(int threads) : threads_(std::max(1, threads)) {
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

void WorkerPool::run(int n, Task task, void* context) {
  if (threads_ == 1 || n < 2) {
    task(context, 0, 0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    context_ = context;
    n_ = n;
    pending_ = threads_ - 1;
    ++generation_;
  }
  start_cv_.notify_all();
  const int chunk = (n + threads_ - 1) / threads_;
  task(context, 0, 0, std::min(n, chunk));
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return pending_ == 0; });
}

void WorkerPool::workerLoop(int worker) {
  long seen = 0;
  for (;;) {
    Task task;
    void* context;
    int n;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      task = task_;
      context = context_;
      n = n_;
    }
    const int chunk = (n + threads_ - 1) / threads_;
    const int begin = std::min(n, worker * chunk), end = std::min(n, begin + chunk);
    if (begin < end) task(context, worker, begin, end);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_cv_.notify_one();
  }
}

}  // namespace aimpc::solver
