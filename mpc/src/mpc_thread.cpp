#include "aimpc/mpc/mpc_thread.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace aimpc::mpc {

MpcThread::MpcThread(const ocp::OptimalControlProblem& problem, MpcSettings settings,
                     const ocp::Reference& initial_reference, double period, ParameterSetter setter,
                     int parameter_size)
    : mpc_(problem, std::move(settings)),
      period_(period),
      obs_x_(Eigen::VectorXd::Zero(problem.dynamics->nx())),
      work_x_(obs_x_),
      obs_params_(Eigen::VectorXd::Zero(parameter_size)),
      work_params_(obs_params_),
      setter_(std::move(setter)),
      pending_ref_(initial_reference),
      ref_(initial_reference),
      thread_([this] { loop(); }) {}

MpcThread::~MpcThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void MpcThread::postObservation(double t, ocp::ConstVectorRef x) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (fresh_) skipped_.fetch_add(1);
    obs_t_ = t;
    obs_x_ = x;
    fresh_ = true;
  }
  cv_.notify_one();
}

void MpcThread::postObservation(double t, ocp::ConstVectorRef x, ocp::ConstVectorRef params) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (fresh_) skipped_.fetch_add(1);
    obs_t_ = t;
    obs_x_ = x;
    obs_params_ = params;
    params_fresh_ = true;
    fresh_ = true;
  }
  cv_.notify_one();
}

void MpcThread::setReference(const ocp::Reference& ref) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_ref_ = ref;
  reference_changed_ = true;
}

double MpcThread::solveTimePercentile(double p) const {
  long total = 0;
  for (long c : histogram_)
    total += c;
  if (total == 0) return 0.0;
  const double target = p * total;
  long seen = 0;
  for (size_t i = 0; i + 1 < histogram_.size(); ++i) {
    seen += histogram_[i];
    if (seen >= target) return std::min(1e-3 * std::pow(1.01, i + 0.5), max_solve_ms_);
  }
  return max_solve_ms_;
}

bool MpcThread::popRecord(UpdateRecord& out) {
  const long tail = tail_.load(std::memory_order_relaxed);
  if (tail == head_.load(std::memory_order_acquire)) return false;
  out = records_[tail % kRecords];
  tail_.store(tail + 1, std::memory_order_release);
  return true;
}

void MpcThread::waitForUpdates(long n) {
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [&] { return updates_.load() >= n || stop_; });
}

void MpcThread::loop() {
  for (;;) {
    double t;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return stop_ || fresh_; });
      if (stop_) return;
      t = obs_t_;
      work_x_ = obs_x_;
      fresh_ = false;
      const bool apply_params = params_fresh_ && setter_;
      if (apply_params) work_params_ = obs_params_;
      params_fresh_ = false;
      if (apply_params) setter_(work_params_);
      if (reference_changed_) {
        ref_ = pending_ref_;
        reference_changed_ = false;
      }
    }
    const auto start = std::chrono::steady_clock::now();
    const MpcUpdate u = mpc_.update(t, work_x_, ref_);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (u.published) {
      exchange_.writeBuffer() = mpc_.policy();
      exchange_.publish();
    } else {
      failures_.fetch_add(1);
    }
    if (seconds > period_) overruns_.fetch_add(1);
    const long head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) < kRecords) {
      records_[head % kRecords] = recordOf(t, 1e3 * seconds, u);
      head_.store(head + 1, std::memory_order_release);
    } else {
      dropped_.fetch_add(1);
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const double ms = 1e3 * seconds;
      const double bin = ms > 1e-3 ? std::floor(std::log(ms / 1e-3) / std::log(1.01)) : 0.0;
      ++histogram_[static_cast<size_t>(std::min<double>(kBins - 1, bin))];
      max_solve_ms_ = std::max(max_solve_ms_, ms);
      updates_.fetch_add(1);
    }
    done_cv_.notify_all();
  }
}

}  // namespace aimpc::mpc
