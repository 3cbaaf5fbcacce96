// A fixed pool of worker threads for the data-parallel loops of an MPC iteration (interval
// models and cost quadratization; the SQP's trial node evaluations). run(n, task, context,
// weights) calls task(context, worker, begin, end) on contiguous chunks of [0, n), one per
// worker (worker 0 is the calling thread), and returns when all are done. With weights (n
// values >= 0, the work of each item) the chunks carry equal shares of the summed weight;
// without, equal counts. Between runs a worker spins for up to `spin` (the phases of one MPC
// update follow each other within microseconds; a wake-up through the kernel costs tens of
// them), then sleeps on a condition variable until the next run; the caller spins the same
// way for the workers to finish. No allocation per run; `task` must not throw. threads <= 64.
//
// pipeline(n, produce, consume): a data-parallel loop with a sequential consumer behind it (the
// SQP's interval models with the Riccati recursion, which needs interval N-1 first, then N-2,
// ...). Every worker takes the next untaken item, n-1 down to 0, one at a time, and calls
// produce(worker, k); worker 0 (the caller) also calls consume(k) in that descending order, each
// as soon as item k is produced, and produces while the next item to consume is not ready. A
// consume() that returns false stops the consuming (the rest is still produced). Returns the
// number of consume() calls. On one thread all are produced, then consumed (interleaved, the
// two working sets evicted each other from L1: the one-thread SQP was 2 % slower).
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

  template <class Produce, class Consume>
  int pipeline(int n, Produce& produce, Consume& consume);
  // Items ready flags for pipeline() up to n items (allocates; pipeline() grows them itself when
  // n exceeds the reserve).
  void reservePipeline(int n);

  // The chunk boundaries of the last run (threads + 1 values), for tests.
  const int* bounds() const {
    return bounds_;
  }

 private:
  // A pipeline item's flag: the pipeline round that produced it, on a cache line of its own
  // (written by the producer, polled by worker 0).
  struct alignas(64) ReadyFlag {
    std::atomic<long> round{0};
  };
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
  std::vector<ReadyFlag> ready_;
  long pipeline_round_ = 0;
  alignas(64) std::atomic<int> next_item_{0};
};

template <class Produce, class Consume>
int WorkerPool::pipeline(int n, Produce& produce, Consume& consume) {
  if (n <= 0) return 0;
  if (threads_ == 1) {
    for (int k = n - 1; k >= 0; --k)
      produce(0, k);
    int consumed = 0;
    for (int k = n - 1; k >= 0; --k) {
      ++consumed;
      if (!consume(k)) break;
    }
    return consumed;
  }
  if (static_cast<int>(ready_.size()) < n) reservePipeline(n);  // the flags: threads only
  const long round = ++pipeline_round_;
  next_item_.store(n - 1, std::memory_order_relaxed);
  int consumed = 0;
  auto take = [&](int worker) {
    const int k = next_item_.fetch_sub(1, std::memory_order_relaxed);
    if (k < 0) return false;
    produce(worker, k);
    ready_[k].round.store(round, std::memory_order_release);
    return true;
  };
  auto body = [&](int worker, int, int) {
    if (worker > 0) {
      while (take(worker)) {
      }
      return;
    }
    int next = n - 1;
    bool consuming = true, left = true;
    while (consuming && next >= 0) {
      if (ready_[next].round.load(std::memory_order_acquire) == round) {
        consuming = consume(next);
        ++consumed;
        --next;
      } else if (left) {
        left = take(0);
      } else {
        relax();
      }
    }
    while (left)
      left = take(0);
  };
  // one chunk per worker: each takes its items itself
  run(
      threads_, [](void* c, int w, int b, int e) { (*static_cast<decltype(body)*>(c))(w, b, e); },
      &body);
  return consumed;
}

}  // namespace aimpc::solver
