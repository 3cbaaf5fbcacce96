#include "aimpc/control/mpc_driver.h"

#include <utility>

namespace aimpc::control {

MpcDriver::MpcDriver(const ocp::OptimalControlProblem& problem, const mpc::MpcSettings& settings,
                     const ocp::Reference& initial_reference, double period, double latency,
                     bool realtime, ParameterSetter setter, int parameter_size)
    : setter_(std::move(setter)),
      parameters_(Eigen::VectorXd::Zero(parameter_size)),
      period_(period),
      latency_(latency) {
  if (realtime)
    thread_ = std::make_unique<mpc::MpcThread>(problem, settings, initial_reference, period,
                                               setter_, parameter_size);
  else
    sync_ = std::make_unique<mpc::Mpc>(problem, settings);
}

void MpcDriver::update(double t, ocp::ConstVectorRef x, const ocp::Reference& ref,
                       ocp::ConstVectorRef parameters) {
  if (thread_) {
    thread_->setReference(ref);
    thread_->postObservation(t, x, parameters);
    return;
  }
  if (setter_) {
    parameters_ = parameters;  // the setter takes a vector: a copy into ours, not a temporary
    setter_(parameters_);
  }
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const mpc::MpcUpdate up = sync_->update(t, x, ref);
  last_.valid = true;
  last_.time = t;
  last_.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  last_.status = up.solve.status;
  last_.iterations = up.solve.iterations;
  last_.cost = up.solve.cost;
  last_.published = up.published;
  last_.restarted = up.restarted;
  if (last_.solve_ms > 1e3 * period_) ++overruns_;
  if (up.published) {
    pending_ = sync_->policy();
    pending_from_ = t + latency_;
  }
}

void MpcDriver::waitForFirstUpdate() {
  if (thread_) thread_->waitForUpdates(1);
}

const mpc::Policy& MpcDriver::policy(double t) {
  if (thread_) return thread_->latestPolicy();
  if (pending_from_ >= 0 && t + 1e-12 >= pending_from_) {
    std::swap(active_, pending_);
    pending_from_ = -1.0;
  }
  return active_;
}

long MpcDriver::updates() const {
  return thread_ ? thread_->updates() : sync_->updates();
}

long MpcDriver::failures() const {
  return thread_ ? thread_->failures() : sync_->failures();
}

MpcStatistics MpcDriver::statistics() const {
  MpcStatistics s;
  if (thread_) {
    s.updates = thread_->updates();
    s.failures = thread_->failures();
    s.overruns = thread_->overruns();
    s.not_started = thread_->skipped();
    s.solve_ms_p50 = thread_->solveTimePercentile(0.5);
    s.solve_ms_p99 = thread_->solveTimePercentile(0.99);
    s.solve_ms_max = thread_->maxSolveTime();
  } else {
    s.updates = sync_->updates();
    s.failures = sync_->failures();
    s.restarts = sync_->restarts();
    s.exact_model_retries = sync_->exactModelRetries();
    s.overruns = overruns_;
  }
  return s;
}

}  // namespace aimpc::control
