// A fixed pool of worker threads for the data-parallel loops of an MPC iteration (interval
// models and cost quadratization; the SQP's trial node evaluations). run(n, task, context,
// weights) calls task(context, worker, begin, end) on contiguous chunks of [0, n), one per
// worker (worker 0 is the calling thread), and returns when all are done. With weights (n
// values >= 0, the work of each item) the chunks carry equal shares of the summed weight;
// without, equal counts. Between runs a worker spins for up to `spin` (the phases of one MPC
// update follow each other within microseconds; a wake-up through the kernel costs tens of
// them), then sleeps on a condition variable until the next run; the caller spins the same
// way for the workers to finish. No allocation per run; `task` must not throw. threads <= 64.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace aimpc::solver {

class WorkerPool {
 public:
  using Task = void (*)(void* context, int worker, int begin, int end);
  static constexpr int kMaxThreads = 64;

  // threads in [1, 64] (1 = no extra thread; outside: throws std::invalid_argument).
  explicit WorkerPool(int threads, std::chrono::microseconds spin = std::chrono::microseconds(200));
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }
  // The pause of a spin-wait loop (x86 `pause`; nothing elsewhere).
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  void run(int n, Task task, void* context, const double* weights = nullptr);

  template <class F>
  void parallelFor(int n, F& fn, const double* weights = nullptr) {
    run(
        n, [](void* c, int w, int b, int e) { (*static_cast<F*>(c))(w, b, e); }, &fn, weights);
  }

  // The chunk boundaries of the last run (threads + 1 values), for tests.
  const int* bounds() const {
    return bounds_;
  }

 private:
  void workerLoop(int worker);
  void split(int n, const double* weights);
  int threads_;
  std::chrono::microseconds spin_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  std::atomic<long> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
  Task task_ = nullptr;
  void* context_ = nullptr;
  int bounds_[kMaxThreads + 1] = {};
};

}  // namespace aimpc::solver
