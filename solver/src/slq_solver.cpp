#include "aimpc/solver/slq_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace aimpc::solver {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

SlqSolver::SlqSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid,
                     SolverSettings settings)
    : OcpSolver(problem, std::move(grid), settings), xt_(x_), ut_(u_), dx_(x_[0]) {
  for (int k = 0; k < n_; ++k)
    x_mid_.emplace_back(max_substeps_[k], x_[0]);
}

double SlqSolver::rollout(ocp::ConstVectorRef x0, const ocp::Reference& ref, double alpha,
                          std::atomic<int>* ready, bool* modeled) {
  Worker& w = *workers_[0];
  xt_[0] = x0;
  double cost = 0.0;
  // the workers' midpoint models start from the midpoint states the rollout stores
  const bool record = ready && settings_.linearization == Linearization::kMidpointRk4;
  int k = 0;
  for (; k < n_; ++k) {
    ut_[k] = u_[k];
    if (alpha != 0.0) ut_[k] += alpha * l_[k];
    dx_ = xt_[k] - x_[k];  // a named vector: the product would allocate a temporary for it
    ut_[k].noalias() += k_[k] * dx_;
    if (ready && !record) ready->store(k + 1, std::memory_order_release);  // (xt_[k], ut_[k])
    cost += grid_.steps[k] * ocp::runningCost(problem_, w.data, ref, t_[k], xt_[k], ut_[k]);
    const bool stepped =
        modeled  ? linearizeOne(w, k, xt_, ut_, ref, &xt_[k + 1])
        : record ? rk4IntegrateRecordingMidpoints(*problem_.dynamics, *w.data.dynamics, t_[k],
                                                  xt_[k], ut_[k], grid_.steps[k], substeps_[k],
                                                  w.interval.rk4, xt_[k + 1], x_mid_[k].data())
                 : rk4Integrate(*problem_.dynamics, *w.data.dynamics, t_[k], xt_[k], ut_[k],
                                grid_.steps[k], substeps_[k], w.interval.rk4, xt_[k + 1]);
    if (record) ready->store(k + 1, std::memory_order_release);  // and x_mid_[k]
    if (!stepped) break;
  }
  if (ready) ready->store(n_, std::memory_order_release);  // on failure too: nobody waits on
  if (k < n_) return kNaN;
  cost += ocp::terminalCost(problem_, w.data, ref, t_[n_], xt_[n_]);
  if (modeled) *modeled = linearizeTerminal(xt_[n_], ref);
  return std::isfinite(cost) ? cost : kNaN;
}

double SlqSolver::rolloutAndLinearize(ocp::ConstVectorRef x0, const ocp::Reference& ref,
                                      bool& linearized, SolverTimings& timings, bool& pass_done) {
  const auto start = std::chrono::steady_clock::now();
  pass_done = false;
  if (pool_.threads() == 1) {
    // the interval models come with the end state (the same as the rollout's: a Dynamics'
    // linearize() gives flow()'s xdot): one pass
    linearized = false;
    const double cost = rollout(x0, ref, 0.0, nullptr, &linearized);
    linearized = linearized && std::isfinite(cost);
    timings.linearization += microsecondsSince(start);
    return cost;
  }
  // 1. The calling thread rolls out; the workers model the intervals in order behind it, until
  // it is done: the intervals before `front` are then theirs.
  std::atomic<int> ready{0}, next{0};
  int front = 0;
  double cost = kNaN, rollout_us = 0.0;
  clearWorkerFailures();
  auto behind = [&](int worker, int, int) {
    if (worker == 0) {
      cost = rollout(x0, ref, 0.0, &ready);
      rollout_us = microsecondsSince(start);
      front = std::min(next.exchange(2 * n_, std::memory_order_relaxed), n_);
      return;
    }
    Worker& w = *workers_[worker];
    for (int k = next.fetch_add(1, std::memory_order_relaxed); k < n_;
         k = next.fetch_add(1, std::memory_order_relaxed)) {
      while (ready.load(std::memory_order_acquire) <= k)
        WorkerPool::relax();
      if (!linearizeOne(w, k, xt_, ut_, ref, nullptr, x_mid_[k].data())) w.ok = false;
    }
  };
  pool_.parallelFor(pool_.threads(), behind);
  linearized = false;
  if (std::isfinite(cost) && linearizeTerminal(xt_[n_], ref)) {
    // 2. The rest, N-1 down to front, by all threads, with the first Riccati pass behind them on
    // the calling thread (it needs interval N-1 first: the rollout's last).
    auto rest = [&](int worker, int k) {
      if (k >= front &&
          !linearizeOne(*workers_[worker], k, xt_, ut_, ref, nullptr, x_mid_[k].data()))
        workers_[worker]->ok = false;
    };
    pass_done = backwardBehind(rest, nullptr);
    linearized = workersOk();
    pass_done = pass_done && linearized;
  }
  timings.rollout += rollout_us;
  timings.linearization += microsecondsSince(start) - rollout_us;
  return cost;
}

SolverResult SlqSolver::solve(double t0, ocp::ConstVectorRef x0, const ocp::Reference& ref,
                              int iterations) {
  SolverResult result;
  const Start start_kind = begin(t0, x0, ref);
  if (start_kind == Start::kInvalid) {
    result.status = SolverStatus::kNonFinite;
    return result;
  }
  if (start_kind == Start::kCold) {
    // Around the guess compute the Riccati gains once, so that the first rollout is stabilized
    // by feedback (an unstable robot rolled out with open-loop inputs falls over and its
    // linearization is useless).
    double unused = 0.0;
    if (!linearize(ref, nullptr) || backward(nullptr, unused) != RiccatiOutcome::kOk)
      for (auto& gain : k_)
        gain.setZero();
    mu_ = settings_.initial_regularization;
  }
  if (settings_.adaptive_substeps && start_kind == Start::kWarm) adaptSubsteps(true);
  // 1.-2. Rollout of the current policy from the measured state, and the interval models around
  // it (as its nodes come out, when there are worker threads).
  bool linearized = false, pass_done = false;  // pass_done: the first Riccati pass came with it
  double cost = rolloutAndLinearize(x0, ref, linearized, result.timings, pass_done);
  if (!std::isfinite(cost) && start_kind == Start::kWarm &&
      settings_.linearization != Linearization::kExactRk4) {
    // The gains from the one-linearization interval models did not hold the rollout (it
    // diverged): once more with those of the exact RK4 Jacobians around the last solution.
    exact_models_ = true;
    result.exact_model_retry = true;
    double unused = 0.0;
    if (linearize(ref, nullptr) && backward(nullptr, unused) == RiccatiOutcome::kOk)
      cost = rolloutAndLinearize(x0, ref, linearized, result.timings, pass_done);
    exact_models_ = false;
  }
  if (!std::isfinite(cost)) {
    result.status = SolverStatus::kNonFinite;
    return result;
  }
  std::swap(x_, xt_);
  std::swap(u_, ut_);
  result.cost = cost;
  result.status = SolverStatus::kIterationLimit;
  for (int it = 0; it < iterations; ++it) {
    result.iterations = it + 1;
    if (it > 0) {  // around the last accepted rollout
      const auto start = std::chrono::steady_clock::now();
      linearized = linearize(ref, nullptr);
      result.timings.linearization += microsecondsSince(start);
    }
    if (!linearized) {
      result.status = SolverStatus::kNonFinite;
      return result;
    }
    // 3.-4. Backward pass and line search; when no step of the Newton direction descends,
    // raise the Levenberg-Marquardt regularization (shorter, more gradient-like steps) and retry.
    double expected = 0.0, new_cost = cost;
    const double accepted = step(
        result,
        [&] {
          return usePipelinedPass(pass_done, expected) ? RiccatiOutcome::kOk
                                                       : backward(nullptr, expected);
        },
        [&] {
          for (double alpha = 1.0; alpha >= settings_.min_step * (1 - 1e-12);
               alpha *= settings_.step_factor) {
            const double c = rollout(x0, ref, alpha);
            if (std::isfinite(c) && c <= cost + settings_.armijo * alpha * expected) {
              new_cost = c;
              return alpha;
            }
          }
          return 0.0;
        });
    if (accepted == 0.0) return result;
    std::swap(x_, xt_);
    std::swap(u_, ut_);
    result.step = accepted;
    const double change = std::abs(cost - new_cost) / std::max(std::abs(cost), 1e-12);
    cost = new_cost;
    result.cost = cost;
    if (change < settings_.relative_cost_tolerance) {
      result.status = SolverStatus::kConverged;
      return result;
    }
  }
  return result;
}

}  // namespace aimpc::solver
