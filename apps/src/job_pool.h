// Runs work(i) for i in [0, n) on `workers` threads (0 = one per hardware thread, never more than
// n), each taking the next index when it is done; `done(i)` is called under one lock after each
// (for progress lines). Stops handing out indices once `stop` (when set) is true.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace aimpc::apps {

inline int workerCount(int requested, std::size_t n) {
  const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, std::min<int>(requested > 0 ? requested : hw, static_cast<int>(n)));
}

inline void runParallel(std::size_t n, int requested, const std::function<void(std::size_t)>& work,
                        const std::function<void(std::size_t)>& done,
                        const std::atomic<bool>* stop = nullptr) {
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  const auto loop = [&]() {
    for (std::size_t i = next++; i < n; i = next++) {
      if (stop && stop->load()) return;
      work(i);
      const std::lock_guard<std::mutex> guard(lock);
      if (done) done(i);
    }
  };
  std::vector<std::thread> pool;
  const int workers = workerCount(requested, n);
  for (int w = 0; w < workers; ++w)
    pool.emplace_back(loop);
  for (std::thread& t : pool)
    t.join();
}

}  // namespace aimpc::apps
