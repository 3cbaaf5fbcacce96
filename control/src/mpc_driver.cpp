#include "aimpc/control/mpc_driver.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace aimpc::control {

MpcDriver::MpcDriver(const ocp::OptimalControlProblem& problem, const mpc::MpcSettings& settings,
                     const ocp::Reference& initial_reference, double period, double latency,
                     bool realtime, ParameterSetter setter, int parameter_size)
    : setter_(std::move(setter)),
      parameters_(Eigen::VectorXd::Zero(parameter_size)),
      period_(period),
      latency_(latency) {
  if (!(period > 0.0) || !std::isfinite(period))
    throw std::invalid_argument("MpcDriver: period must be finite and > 0");
  if (!(latency >= 0.0) || !std::isfinite(latency))
    throw std::invalid_argument("MpcDriver: latency must be finite and >= 0");
  // updates come every period, each waits latency: at most ceil(latency / period) + 1 in flight
  const size_t ring = static_cast<size_t>(std::ceil(latency / period)) + 1;
  pending_.resize(ring);
  pending_from_.assign(ring, 0.0);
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
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  static_cast<mpc::UpdateRecord&>(last_) = mpc::recordOf(t, ms, up);
  last_.valid = true;
  if (last_.solve_ms > 1e3 * period_) ++overruns_;
  if (up.published) {
    // a full ring (updates faster than the period): the oldest takes effect now, early
    if (pending_count_ == pending_.size()) applyOldestPending();
    const size_t slot = (pending_head_ + pending_count_) % pending_.size();
    pending_[slot] = sync_->policy();
    pending_from_[slot] = t + latency_;
    ++pending_count_;
  }
}

bool MpcDriver::popRealtimeUpdate(MpcUpdateInfo& out) {
  if (!thread_ || !thread_->popRecord(out)) return false;  // out is an mpc::UpdateRecord
  out.valid = true;
  return true;
}

void MpcDriver::waitForFirstUpdate() {
  if (thread_) thread_->waitForUpdates(1);
}

const mpc::Policy& MpcDriver::policy(double t) {
  if (thread_) return thread_->latestPolicy();
  while (pending_count_ > 0 && t + 1e-12 >= pending_from_[pending_head_])
    applyOldestPending();
  return active_;
}

void MpcDriver::applyOldestPending() {
  std::swap(active_, pending_[pending_head_]);
  pending_head_ = (pending_head_ + 1) % pending_.size();
  --pending_count_;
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
    s.records_dropped = thread_->droppedRecords();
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
