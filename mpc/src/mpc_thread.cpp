#include "aimpc/mpc/mpc_thread.h"

#include <chrono>

namespace aimpc::mpc {

MpcThread::MpcThread(const ocp::OptimalControlProblem& problem, MpcSettings settings,
                     const ocp::Reference& initial_reference, double period)
    : mpc_(problem, std::move(settings)),
      period_(period),
      obs_x_(Eigen::VectorXd::Zero(problem.dynamics->nx())),
      work_x_(obs_x_),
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
    obs_t_ = t;
    obs_x_ = x;
    fresh_ = true;
  }
  cv_.notify_one();
}

void MpcThread::setReference(const ocp::Reference& ref) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_ref_ = ref;
  reference_changed_ = true;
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
    {
      std::lock_guard<std::mutex> lock(mutex_);
      updates_.fetch_add(1);
    }
    done_cv_.notify_all();
  }
}

}  // namespace aimpc::mpc
