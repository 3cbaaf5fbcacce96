#include "aimpc/solver/sqp_solver.h"

#include <chrono>
#include <cmath>

namespace aimpc::solver {

SqpSolver::SqpSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid,
                     SolverSettings settings)
    : OcpSolver(problem, std::move(grid), settings),
      f_(u_.size(), Eigen::VectorXd::Zero(nx_)),
      c_(f_),
      dx_(x_),
      du_(u_),
      xt_(x_),
      ut_(u_),
      ft_(f_),
      node_cost_(n_, 0.0),
      node_defect_(n_, 0.0) {}

bool SqpSolver::evaluateTrial(ocp::ConstVectorRef x0, const ocp::Reference& ref, double alpha,
                              double& cost, double& defect) {
  clearWorkerFailures();
  for (int k = 0; k <= n_; ++k)
    xt_[k] = x_[k] + alpha * dx_[k];
  for (int k = 0; k < n_; ++k)
    ut_[k] = u_[k] + alpha * du_[k];
  auto body = [&](int worker, int begin, int end) {
    Worker& w = *workers_[worker];
    for (int k = begin; k < end; ++k) {
      node_cost_[k] =
          grid_.steps[k] * ocp::runningCost(problem_, w.data, ref, t_[k], xt_[k], ut_[k]);
      if (!rk4Integrate(*problem_.dynamics, *w.data.dynamics, t_[k], xt_[k], ut_[k], grid_.steps[k],
                        substeps_[k], w.interval.rk4, ft_[k])) {
        w.ok = false;
        continue;
      }
      node_defect_[k] = (ft_[k] - xt_[k + 1]).squaredNorm();
    }
  };
  pool_.parallelFor(n_, body, substep_weights_.data());
  if (!workersOk()) return false;
  cost = ocp::terminalCost(problem_, workers_[0]->data, ref, t_[n_], xt_[n_]);
  double sq = (x0 - xt_[0]).squaredNorm();
  for (int k = 0; k < n_; ++k) {
    cost += node_cost_[k];
    sq += node_defect_[k];
  }
  defect = std::sqrt(sq);
  return std::isfinite(cost) && std::isfinite(defect);
}

SolverResult SqpSolver::solve(double t0, ocp::ConstVectorRef x0, const ocp::Reference& ref,
                              int iterations) {
  SolverResult result;
  const Start start_kind = begin(t0, x0, ref);
  if (start_kind == Start::kInvalid) {
    result.status = SolverStatus::kNonFinite;
    return result;
  }
  if (start_kind == Start::kCold) mu_ = settings_.initial_regularization;
  result.status = SolverStatus::kIterationLimit;
  for (int it = 0; it < iterations; ++it) {
    result.iterations = it + 1;
    // 1. Interval models, defects and cost at the current nodes (the substeps from the last
    // iteration's stiffness, when adaptive), and the first Riccati pass behind them.
    const auto start = std::chrono::steady_clock::now();
    if (settings_.adaptive_substeps && (it > 0 || start_kind == Start::kWarm)) adaptSubsteps(true);
    bool pass_done = false;  // the first Riccati pass, behind the interval models
    const bool lin_ok = linearizeWithBackward(ref, f_, c_, pass_done);
    double cost = qf_.value, sq = (x0 - x_[0]).squaredNorm();
    for (int k = 0; k < n_; ++k) {
      cost += q_[k].value;
      sq += c_[k].squaredNorm();
    }
    const double defect = std::sqrt(sq);
    result.timings.linearization += microsecondsSince(start);
    if (!lin_ok || !std::isfinite(cost) || !std::isfinite(defect)) {
      result.status = SolverStatus::kNonFinite;
      return result;
    }
    if (it == 0) {
      result.cost = cost;
      result.defect_norm = defect;
    }
    // 2.-3. QP step and filter line search; when no trial is accepted, raise the regularization
    // (shorter, more gradient-like steps) and retry.
    double new_cost = cost, new_defect = defect, slope = 0.0;  // slope: dJ along the step
    const double accepted = step(
        result,
        [&] {
          double expected = 0.0;
          const RiccatiOutcome back =
              usePipelinedPass(pass_done, expected) ? RiccatiOutcome::kOk : backward(&c_, expected);
          if (back != RiccatiOutcome::kOk) return back;
          dx_[0] = x0 - x_[0];
          RiccatiRecursion::forward(a_, b_, &c_, l_, k_, dx_, du_);
          slope = qf_.dx.dot(dx_[n_]);
          for (int k = 0; k < n_; ++k)
            slope += q_[k].dx.dot(dx_[k]) + q_[k].du.dot(du_[k]);
          return std::isfinite(slope) ? RiccatiOutcome::kOk : RiccatiOutcome::kNonFinite;
        },
        [&] {
          for (double alpha = 1.0; alpha >= settings_.min_step * (1 - 1e-12);
               alpha *= settings_.step_factor) {
            double c = 0.0, theta = 0.0;
            if (!evaluateTrial(x0, ref, alpha, c, theta) || theta > kMaxDefect) continue;
            const bool ok =
                theta < kMinDefect && defect < kMinDefect && slope < 0.0
                    ? c <= cost + settings_.armijo * alpha * slope
                    : c < cost - kFilterMargin * defect || theta < (1.0 - kFilterMargin) * defect;
            if (ok) {
              new_cost = c;
              new_defect = theta;
              return alpha;
            }
          }
          return 0.0;
        });
    if (accepted == 0.0) return result;
    std::swap(x_, xt_);
    std::swap(u_, ut_);
    result.step = accepted;
    result.cost = new_cost;
    result.defect_norm = new_defect;
    const double change = std::abs(cost - new_cost) / std::max(std::abs(cost), 1e-12);
    if (change < settings_.relative_cost_tolerance && new_defect < kMinDefect) {
      result.status = SolverStatus::kConverged;
      return result;
    }
  }
  return result;
}

}  // namespace aimpc::solver
