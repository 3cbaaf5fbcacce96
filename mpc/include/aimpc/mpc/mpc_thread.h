// Real-time runner: the MPC in its own thread. The control loop posts observations (t, x) and
// reference changes without blocking on the solver, and reads the newest policy lock-free
// (policy_exchange.h). The thread solves for the newest observation as soon as it is free;
// observations that arrive while it solves replace each other (only the newest is used): each
// replaced one is an update that never started (skipped()). An update that takes longer than
// `period` counts as an overrun. Every finished update leaves a record (UpdateRecord: time,
// solve time, status) in a lock-free ring that the control side drains for its log
// (popRecord), so that a real-time run logs each update as a synchronous one does.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "aimpc/mpc/mpc.h"
#include "aimpc/mpc/policy_exchange.h"

namespace aimpc::mpc {

class MpcThread {
 public:
  // Applies model parameters (posted with an observation) in the MPC thread, between updates.
  using ParameterSetter = std::function<void(const Eigen::VectorXd&)>;
  // The problem must outlive the runner. period [s]: the intended MPC period (overrun check).
  // parameter_size: length of the parameter vector posted with observations (0 = none).
  MpcThread(const ocp::OptimalControlProblem& problem, MpcSettings settings,
            const ocp::Reference& initial_reference, double period,
            ParameterSetter setter = nullptr, int parameter_size = 0);
  ~MpcThread();
  MpcThread(const MpcThread&) = delete;
  MpcThread& operator=(const MpcThread&) = delete;

  // Control side (never waits for a solve).
  void postObservation(double t, ocp::ConstVectorRef x);
  // The same with model parameters, handed to the setter before the update that uses x.
  void postObservation(double t, ocp::ConstVectorRef x, ocp::ConstVectorRef parameters);
  void setReference(const ocp::Reference& ref);
  const Policy& latestPolicy() { return exchange_.latest(); }

  long updates() const { return updates_.load(); }
  long failures() const { return failures_.load(); }
  long overruns() const { return overruns_.load(); }
  // Observations replaced before the thread took them: updates that never started.
  long skipped() const { return skipped_.load(); }
  // Solve-time percentile [ms] (p in [0, 1]) from a histogram of logarithmic bins 1 % wide
  // (1 us to over 400 s; beyond: the largest time), so within 1 % of the sample's; call after
  // the runner is idle (e.g. after the run).
  double solveTimePercentile(double p) const;
  double maxSolveTime() const { return max_solve_ms_; }
  // Blocks until at least n updates finished (for start-up and tests).
  void waitForUpdates(long n);
  // Control side (one caller): the oldest finished update not taken yet, in update order; false
  // when there is none. Lock-free and allocation-free. The ring holds kRecords updates (16 s at
  // 500 Hz); an update that finds it full is not recorded and counts in droppedRecords().
  bool popRecord(UpdateRecord& out);
  long droppedRecords() const { return dropped_.load(); }
  static constexpr long kRecords = 8192;

 private:
  void loop();
  Mpc mpc_;
  double period_;
  PolicyExchange exchange_;
  std::mutex mutex_;
  std::condition_variable cv_, done_cv_;
  bool stop_ = false, fresh_ = false, reference_changed_ = false;
  double obs_t_ = 0.0;
  Eigen::VectorXd obs_x_, work_x_, obs_params_, work_params_;
  ParameterSetter setter_;
  bool params_fresh_ = false;
  ocp::Reference pending_ref_, ref_;
  std::atomic<long> updates_{0}, failures_{0}, overruns_{0}, skipped_{0};
  static constexpr int kBins = 2000;  // 1.01^k us, last = overflow
  std::vector<long> histogram_ = std::vector<long>(kBins, 0);
  double max_solve_ms_ = 0.0;
  // single producer (the MPC thread), single consumer (popRecord): head_ and tail_ count the
  // records written and taken
  std::vector<UpdateRecord> records_ = std::vector<UpdateRecord>(kRecords);
  std::atomic<long> head_{0}, tail_{0}, dropped_{0};
  std::thread thread_;
};

}  // namespace aimpc::mpc
