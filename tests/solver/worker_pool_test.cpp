// WorkerPool: every item runs exactly once per run, on both the spinning and the sleeping path;
// weighted chunks carry equal shares of the work; the pipeline consumes every item once, in
// descending order and only after it is produced, and stops consuming when told; bad thread
// counts are refused.
#include "aimpc/solver/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <vector>

namespace aimpc::solver {
namespace {

struct Counts {
  std::vector<std::atomic<int>> hits;
  std::atomic<int> wrong_worker{0};
  explicit Counts(int n) : hits(n) {}
};

void countItems(WorkerPool& pool, Counts& c, int n, const double* weights) {
  auto body = [&](int worker, int begin, int end) {
    if (begin != pool.bounds()[worker] || end != pool.bounds()[worker + 1]) ++c.wrong_worker;
    for (int i = begin; i < end; ++i)
      ++c.hits[i];
  };
  pool.parallelFor(n, body, weights);
}

TEST(WorkerPool, RunsEveryItemOnceWhetherTheWorkersSpinOrSleep) {
  for (const auto spin : {std::chrono::microseconds(0), std::chrono::microseconds(100000)}) {
    for (int threads : {1, 2, 3}) {
      WorkerPool pool(threads, spin);
      const int n = 41, runs = 300;
      Counts c(n);
      for (int r = 0; r < runs; ++r)
        countItems(pool, c, n, nullptr);
      for (int i = 0; i < n; ++i)
        EXPECT_EQ(c.hits[i].load(), runs) << "item " << i << ", " << threads << " threads";
      EXPECT_EQ(c.wrong_worker.load(), 0);
    }
  }
}

// The geometric grid's tail intervals take 4 RK4 substeps and the front ones 1: equal counts
// would give one worker most of the work.
TEST(WorkerPool, WeightedChunksCarryEqualShares) {
  std::vector<double> weights(40, 1.0);
  for (int i = 24; i < 40; ++i)
    weights[i] = 4.0;
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);  // 88
  WorkerPool pool(2);
  Counts c(40);
  countItems(pool, c, 40, weights.data());
  for (int i = 0; i < 40; ++i)
    EXPECT_EQ(c.hits[i].load(), 1);
  const int split = pool.bounds()[1];
  const double first = std::accumulate(weights.begin(), weights.begin() + split, 0.0);
  EXPECT_EQ(split, 29);  // 24 + 5 * 4 = 44 = total / 2
  EXPECT_DOUBLE_EQ(first, total / 2);

  WorkerPool three(3);
  Counts c3(40);
  countItems(three, c3, 40, weights.data());
  for (int w = 0; w < 3; ++w) {
    const double share = std::accumulate(weights.begin() + three.bounds()[w],
                                         weights.begin() + three.bounds()[w + 1], 0.0);
    EXPECT_NEAR(share, total / 3, 4.0) << "worker " << w;  // within the largest item
  }
  // An all-zero tail: the boundaries stay ordered and cover [0, n).
  std::vector<double> front(10, 0.0);
  front[0] = 1.0;
  Counts cz(10);
  countItems(pool, cz, 10, front.data());
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(cz.hits[i].load(), 1);
}

// The consumer reads what the producers wrote (a value per item, not just a flag): a consume
// before its produce, or a lost release/acquire pairing, shows as a wrong value. Items cost
// different amounts of work so that the workers interleave differently from run to run.
TEST(WorkerPool, PipelineConsumesEachItemInDescendingOrderAfterItsProduction) {
  for (const auto spin : {std::chrono::microseconds(0), std::chrono::microseconds(100000)}) {
    for (int threads : {1, 2, 3}) {
      WorkerPool pool(threads, spin);
      const int n = 37;
      std::vector<long> produced(n, -1);
      std::vector<std::atomic<int>> times(n);
      std::atomic<int> off_worker{0};
      for (long run = 0; run < 200; ++run) {
        std::vector<int> order;
        order.reserve(n);
        int wrong = 0;
        auto produce = [&](int worker, int k) {
          if (worker < 0 || worker >= threads) ++off_worker;
          volatile double sink = 0.0;
          for (int i = 0; i < 50 * ((k * 7 + run) % 5); ++i)
            sink = sink + i;
          produced[k] = run * 1000 + k;
          ++times[k];
        };
        auto consume = [&](int k) {
          if (produced[k] != run * 1000 + k) ++wrong;
          order.push_back(k);
          return true;
        };
        ASSERT_EQ(pool.pipeline(n, produce, consume), n);
        ASSERT_EQ(static_cast<int>(order.size()), n);
        for (int i = 0; i < n; ++i)
          ASSERT_EQ(order[i], n - 1 - i) << threads << " threads, run " << run;
        ASSERT_EQ(wrong, 0) << threads << " threads, run " << run;
      }
      for (int k = 0; k < n; ++k)
        EXPECT_EQ(times[k].load(), 200) << "item " << k << ", " << threads << " threads";
      EXPECT_EQ(off_worker.load(), 0);
    }
  }
}

TEST(WorkerPool, PipelineStopsConsumingWhenToldAndStillProducesEverything) {
  for (int threads : {1, 2}) {
    WorkerPool pool(threads);
    const int n = 20;
    std::vector<std::atomic<int>> times(n);
    std::vector<int> order;
    auto produce = [&](int, int k) { ++times[k]; };
    auto consume = [&](int k) {
      order.push_back(k);
      return k != 12;  // stop after item 12
    };
    EXPECT_EQ(pool.pipeline(n, produce, consume), 8);  // 19 down to 12
    EXPECT_EQ(order, (std::vector<int>{19, 18, 17, 16, 15, 14, 13, 12}));
    for (int k = 0; k < n; ++k)
      EXPECT_EQ(times[k].load(), 1) << "item " << k << ", " << threads << " threads";
    // larger than the reserve: the flags grow
    std::vector<std::atomic<int>> more(100);
    auto produce_more = [&](int, int k) { ++more[k]; };
    auto consume_all = [](int) { return true; };
    EXPECT_EQ(pool.pipeline(100, produce_more, consume_all), 100);
    for (int k = 0; k < 100; ++k)
      EXPECT_EQ(more[k].load(), 1);
    // a smaller reserve keeps the flags and their rounds: no item of an earlier round looks
    // ready (each is consumed after this round's produce)
    pool.reservePipeline(50);
    int early = 0;
    auto slow_produce = [&](int, int k) {
      volatile double sink = 0.0;
      for (int i = 0; i < 2000; ++i)
        sink = sink + i;
      ++more[k];
    };
    auto check = [&](int k) {
      if (more[k].load() != 2) ++early;
      return true;
    };
    EXPECT_EQ(pool.pipeline(100, slow_produce, check), 100);
    EXPECT_EQ(early, 0) << threads << " threads";
  }
}

TEST(WorkerPool, RefusesThreadCountsOutsideOneTo64) {
  for (int bad : {0, -1, 65}) {
    try {
      WorkerPool pool(bad);
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "WorkerPool: threads must be in [1, 64], got " + std::to_string(bad));
    }
  }
}

}  // namespace
}  // namespace aimpc::solver
