// The MPC behind one interface for both ways of running it (issue 10; DESIGN.md section 6):
//   synchronous: update() solves at once on the caller's clock; the new policy takes effect
//     `latency` [s] later (policy(t) swaps it in), also when the latency exceeds the period:
//     the policies in flight wait in a ring of ceil(latency / period) + 1; bit-reproducible;
//   real time:   update() posts the observation to the MPC thread (mpc/mpc_thread.h) and
//     returns; policy() is the newest the thread published (lock-free).
// Model parameters that change between updates travel with each observation as one vector and
// are handed to `setter` right before the update that uses them (in the caller's thread when
// synchronous, in the MPC thread in real time), so the problem is never touched by two threads.
// No allocation per update after the first ones (one per slot of the synchronous ring).
#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include "aimpc/mpc/mpc.h"
#include "aimpc/mpc/mpc_thread.h"

namespace aimpc::control {

// An update for logs (timing.csv) and statistics; valid once there was one.
struct MpcUpdateInfo : mpc::UpdateRecord {
  bool valid = false;
};

struct MpcStatistics {
  long updates = 0, failures = 0, restarts = 0, overruns = 0;
  long exact_model_retries = 0;  // synchronous only (Mpc::exactModelRetries)
  long not_started = 0;          // real time: observations replaced before an update took them
  long records_dropped = 0;      // real time: updates the record ring had no room for
  double solve_ms_p50 = 0.0, solve_ms_p99 = 0.0, solve_ms_max = 0.0;  // real time only
};

class MpcDriver {
 public:
  using ParameterSetter = mpc::MpcThread::ParameterSetter;
  // The problem must outlive the driver. period [s]: the intended MPC period (overruns);
  // latency [s]: synchronous solve-to-apply delay.
  MpcDriver(const ocp::OptimalControlProblem& problem, const mpc::MpcSettings& settings,
            const ocp::Reference& initial_reference, double period, double latency, bool realtime,
            ParameterSetter setter, int parameter_size);

  // One MPC update for the observation (t, x) with the references and model parameters.
  void update(double t, ocp::ConstVectorRef x, const ocp::Reference& ref,
              ocp::ConstVectorRef parameters);
  // Blocks until the first real-time update is done (no-op when synchronous).
  void waitForFirstUpdate();
  // The policy in force at time t.
  const mpc::Policy& policy(double t);

  bool realtime() const { return thread_ != nullptr; }
  const MpcUpdateInfo& lastUpdate() const { return last_; }
  // Real time: the oldest update of the MPC thread not taken yet (mpc::MpcThread::popRecord),
  // for the caller's log; false when there is none, and always when synchronous (lastUpdate()).
  bool popRealtimeUpdate(MpcUpdateInfo& out);
  MpcStatistics statistics() const;
  // Updates done and failed so far (cheap: no percentiles; from the thread in real time).
  long updates() const;
  long failures() const;

 private:
  void applyOldestPending();  // the oldest pending policy becomes the active one

  std::unique_ptr<mpc::Mpc> sync_;
  std::unique_ptr<mpc::MpcThread> thread_;
  ParameterSetter setter_;
  Eigen::VectorXd parameters_;  // parameter_size: the synchronous setter's argument
  double period_, latency_;
  mpc::Policy active_;
  // policies published but not yet in force, oldest at pending_head_, in force from their
  // pending_from_ [s]
  std::vector<mpc::Policy> pending_;
  std::vector<double> pending_from_;
  size_t pending_head_ = 0, pending_count_ = 0;
  MpcUpdateInfo last_;
  long overruns_ = 0;
};

}  // namespace aimpc::control
