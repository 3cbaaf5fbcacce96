// A fixed pool of worker threads for data-parallel loops inside an MPC iteration (per-node
// linearization and cost quadratization). run(n, fn) calls fn(worker, begin, end) on
// contiguous chunks of [0, n), one per worker (worker 0 is the calling thread), and returns
// when all are done. No allocation per run; `fn` must not throw.
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace aimpc::solver {

class WorkerPool {
 public:
  using Task = void (*)(void* context, int worker, int begin, int end);

  explicit WorkerPool(int threads);  // threads >= 1 (1 = no extra thread)
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }
  void run(int n, Task task, void* context);

  template <class F>
  void parallelFor(int n, F& fn) {
    run(
        n, [](void* c, int w, int b, int e) { (*static_cast<F*>(c))(w, b, e); }, &fn);
  }

 private:
  void workerLoop(int worker);
  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  Task task_ = nullptr;
  void* context_ = nullptr;
  int n_ = 0;
};

}  // namespace aimpc::solver
