// Real-time runner: the MPC in its own thread. The control loop posts observations (t, x) and
// reference changes without blocking on the solver, and reads the newest policy lock-free
// (policy_exchange.h). The thread solves for the newest observation as soon as it is free;
// observations that arrive while it solves replace each other (only the newest is used).
// An update that takes longer than `period` counts as an overrun.
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "aimpc/mpc/mpc.h"
#include "aimpc/mpc/policy_exchange.h"

namespace aimpc::mpc {

class MpcThread {
 public:
  // The problem must outlive the runner. period [s]: the intended MPC period (overrun check).
  MpcThread(const ocp::OptimalControlProblem& problem, MpcSettings settings,
            const ocp::Reference& initial_reference, double period);
  ~MpcThread();
  MpcThread(const MpcThread&) = delete;
  MpcThread& operator=(const MpcThread&) = delete;

  // Control side (never waits for a solve).
  void postObservation(double t, ocp::ConstVectorRef x);
  void setReference(const ocp::Reference& ref);
  const Policy& latestPolicy() { return exchange_.latest(); }

  long updates() const { return updates_.load(); }
  long failures() const { return failures_.load(); }
  long overruns() const { return overruns_.load(); }
  // Blocks until at least n updates finished (for start-up and tests).
  void waitForUpdates(long n);

 private:
  void loop();
  Mpc mpc_;
  double period_;
  PolicyExchange exchange_;
  std::mutex mutex_;
  std::condition_variable cv_, done_cv_;
  bool stop_ = false, fresh_ = false, reference_changed_ = false;
  double obs_t_ = 0.0;
  Eigen::VectorXd obs_x_, work_x_;
  ocp::Reference pending_ref_, ref_;
  std::atomic<long> updates_{0}, failures_{0}, overruns_{0};
  std::thread thread_;
};

}  // namespace aimpc::mpc
