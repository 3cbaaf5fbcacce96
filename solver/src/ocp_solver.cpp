#include "aimpc/solver/ocp_solver.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

#include "aimpc/model/all_finite.h"
#include "aimpc/solver/slq_solver.h"
#include "aimpc/solver/sqp_solver.h"

namespace aimpc::solver {

const char* toString(Algorithm a) {
  return a == Algorithm::kSqp ? "sqp" : "slq";
}

const char* toString(SolverStatus s) {
  switch (s) {
    case SolverStatus::kConverged:
      return "converged";
    case SolverStatus::kIterationLimit:
      return "iteration_limit";
    case SolverStatus::kNoDescent:
      return "no_descent";
    case SolverStatus::kNonFinite:
      return "non_finite";
    case SolverStatus::kRegularizationLimit:
      return "regularization_limit";
  }
  return "unknown";
}

OcpSolver::Worker::Worker(const ocp::OptimalControlProblem& p)
    : data(ocp::createProblemData(p)), interval(p.dynamics->nx(), p.dynamics->nu()) {}

OcpSolver::OcpSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid,
                     SolverSettings settings)
    : problem_(problem),
      grid_(std::move(grid)),
      settings_(settings),
      nx_(problem.dynamics->nx()),
      nu_(problem.dynamics->nu()),
      n_(grid_.intervals()),
      pool_(settings.threads),
      mu_(settings.initial_regularization),
      riccati_(nx_, nu_),
      hold_(nx_, nu_),
      hold_du_(Eigen::VectorXd::Zero(nu_)) {
  if (n_ < 1) throw std::invalid_argument("solver: the grid has no interval");
  for (double h : grid_.steps)
    if (!(h > 0.0) || !std::isfinite(h))
      throw std::invalid_argument("solver: grid steps must be finite and > 0");
  if (settings_.max_iterations < 1) throw std::invalid_argument("solver: max_iterations < 1");
  if (!(settings_.min_step > 0.0 && settings_.min_step <= 1.0))
    throw std::invalid_argument("solver: min_step must be in (0, 1]");
  if (!(settings_.step_factor > 0.0 && settings_.step_factor < 1.0))
    throw std::invalid_argument("solver: step_factor must be in (0, 1)");
  if (!(settings_.max_integration_step >= 0.0) || !std::isfinite(settings_.max_integration_step))
    throw std::invalid_argument("solver: max_integration_step must be finite and >= 0");
  for (double h : grid_.steps)
    max_substeps_.push_back(rk4Substeps(h, settings_.max_integration_step));
  substeps_ = max_substeps_;
  weights_.assign(n_, 0.0);
  substep_weights_.assign(n_, 0.0);
  stiffness_.assign(n_, 0.0);
  adaptSubsteps(false);
  // Each worker's data (written at every dynamics and cost evaluation) comes from a malloc
  // arena of its own: worker w > 0 allocates it in its pool thread, worker 0 (the calling
  // thread's) in a short-lived thread of its own. Allocated here, in the main arena, the
  // workers' small objects filled heap holes beside each other's and beside the per-interval
  // arrays (a_, b_, q_, the nodes) that the other thread writes, and shared cache lines with
  // them: on two threads each interval model took up to 1.5 times as long (false sharing).
  // With the per-interval blocks on cache lines of their own too (EIGEN_MAX_ALIGN_BYTES=64,
  // CMakeLists.txt) `aimpc bench mpc`'s two-thread SQP went from 0.41 to 0.35 ms (manipulator;
  // docs/results.md, MPC update time).
  workers_.resize(pool_.threads());
  std::vector<std::exception_ptr> errors(pool_.threads());
  auto build = [&](int worker) {
    try {
      workers_[worker] = std::make_unique<Worker>(problem);
    } catch (...) {
      errors[worker] = std::current_exception();
    }
  };
  auto make = [&](int worker, int, int) {
    if (worker > 0) build(worker);
  };
  pool_.parallelFor(pool_.threads(), make);
  std::thread([&] { build(0); }).join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  pool_.reservePipeline(n_);
  t_.assign(n_ + 1, 0.0);
  offsets_.assign(n_ + 1, 0.0);
  for (int k = 0; k < n_; ++k)
    offsets_[k + 1] = offsets_[k] + grid_.steps[k];
  x_.assign(n_ + 1, Eigen::VectorXd::Zero(nx_));
  u_.assign(n_, Eigen::VectorXd::Zero(nu_));
  l_ = u_;
  l_pass_ = u_;
  k_.assign(n_, Eigen::MatrixXd::Zero(nu_, nx_));
  k_pass_ = k_;
  a_.assign(n_, Eigen::MatrixXd::Zero(nx_, nx_));
  b_.assign(n_, Eigen::MatrixXd::Zero(nx_, nu_));
  q_.assign(n_, ocp::QuadraticApproximation(nx_, nu_));
  qf_.resize(nx_, nu_);
}

void OcpSolver::reset() {
  has_solution_ = false;
  hold_after_reset_ = true;
  mu_ = settings_.initial_regularization;
  adaptSubsteps(false);
}

void OcpSolver::adaptSubsteps(bool from_stiffness) {
  for (int k = 0; k < n_; ++k) {
    const int n = from_stiffness
                      ? substepsForStiffness(stiffness_[k], grid_.steps[k], max_substeps_[k])
                      : max_substeps_[k];
    substeps_[k] = n;
    substep_weights_[k] = n;
    // dynamics derivative evaluations of the interval model (a flow counts about a third)
    const Linearization method = intervalMethod(k);
    weights_[k] = exactRk4Jacobians(method, n)            ? 4.0 * n
                  : method == Linearization::kMidpointRk4 ? 2.0 * n
                                                          : 1.5 + n;
  }
}

void OcpSolver::setTimes(double t0) {
  for (int k = 0; k <= n_; ++k)
    t_[k] = t0 + offsets_[k];
}

void OcpSolver::shiftTo(double t0) {
  // New node times are never earlier than the old ones (t0 moved forward), so the nodes can be
  // re-interpolated in place in increasing order.
  int j = 0;
  for (int k = 0; k <= n_; ++k) {
    const double tk = t0 + offsets_[k];
    while (j < n_ && t_[j + 1] <= tk)
      ++j;
    if (j >= n_) {
      x_[k] = x_[n_];
      if (k < n_) {
        u_[k] = u_[n_ - 1];
        k_[k] = k_[n_ - 1];
      }
      continue;
    }
    const double w = (tk - t_[j]) / (t_[j + 1] - t_[j]);
    x_[k] = (1.0 - w) * x_[j] + w * x_[j + 1];
    if (k < n_) {
      const int jn = std::min(j + 1, n_ - 1);
      u_[k] = (1.0 - w) * u_[j] + w * u_[jn];
      k_[k] = (1.0 - w) * k_[j] + w * k_[jn];
    }
  }
  setTimes(t0);
}

OcpSolver::Start OcpSolver::begin(double t0, ocp::ConstVectorRef x0, const ocp::Reference& ref) {
  if (!std::isfinite(t0) || x0.size() != nx_ || !model::allFinite(x0)) return Start::kInvalid;
  if (has_solution_ && t0 >= t_[0]) {
    if (t0 > t_[0]) shiftTo(t0);
    return Start::kWarm;
  }
  setTimes(t0);
  for (int k = 0; k <= n_; ++k)
    x_[k] = x0;
  for (int k = 0; k < n_; ++k) {
    ref.input(t_[k], u_[k]);
    k_[k].setZero();
  }
  hold_du_.setZero();
  if (hold_after_reset_) {
    holdInput(*problem_.dynamics, *workers_[0]->data.dynamics, t0, x0, u_[0], hold_, hold_du_);
    for (int k = 0; k < n_; ++k)
      u_[k] += hold_du_;
    hold_after_reset_ = false;
  }
  adaptSubsteps(false);
  has_solution_ = true;
  return Start::kCold;
}

Linearization OcpSolver::intervalMethod(int k) const {
  if (exact_models_) return Linearization::kExactRk4;
  // stiff for one linearization at the last iteration: the exact Jacobians straight away, not
  // after paying for the midpoint's
  if (settings_.linearization == Linearization::kMidpointRk4 &&
      stiffness_[k] > midpointStiffnessLimit(grid_.steps[k], substeps_[k]))
    return Linearization::kExactRk4;
  return settings_.linearization;
}

bool OcpSolver::linearizeOne(Worker& w, int k, const std::vector<Eigen::VectorXd>& x,
                             const std::vector<Eigen::VectorXd>& u, const ocp::Reference& ref,
                             Eigen::VectorXd* x_next, const Eigen::VectorXd* x_mid) {
  const double h = grid_.steps[k];
  const bool adaptive = settings_.adaptive_substeps && max_substeps_[k] > 1;
  const Linearization method = intervalMethod(k);
  double* stiffness = adaptive ? &stiffness_[k] : nullptr;
  double enough = oneSubstepStiffness(h);
  if (settings_.linearization == Linearization::kMidpointRk4) {
    // The bound is kept on every interval and decided against the midpoint limit, so that an
    // interval sent to the exact Jacobians returns to the midpoint model once it is below.
    const double limit = midpointStiffnessLimit(h, substeps_[k]);
    stiffness = &stiffness_[k];
    enough = adaptive ? std::min(enough, limit) : limit;
  }
  const bool good =
      linearizeInterval(*problem_.dynamics, *w.data.dynamics, method, t_[k], x[k], u[k], h,
                        substeps_[k], w.interval, x_next, a_[k], b_[k], stiffness, enough, x_mid);
  ocp::runningQuadratic(problem_, w.data, ref, t_[k], x[k], u[k], grid_.steps[k], q_[k]);
  return good && std::isfinite(q_[k].value) && model::allFinite(q_[k].dx) &&
         model::allFinite(q_[k].du) && model::allFinite(q_[k].dxx) && model::allFinite(q_[k].duu);
}

bool OcpSolver::linearizeTerminal(const Eigen::VectorXd& x_end, const ocp::Reference& ref) {
  ocp::terminalQuadratic(problem_, workers_[0]->data, ref, t_[n_], x_end, qf_);
  return std::isfinite(qf_.value) && model::allFinite(qf_.dx) && model::allFinite(qf_.dxx);
}

bool OcpSolver::linearize(const ocp::Reference& ref, std::vector<Eigen::VectorXd>* x_next) {
  clearWorkerFailures();
  auto body = [&](int worker, int begin, int end) {
    Worker& w = *workers_[worker];
    for (int k = begin; k < end; ++k)
      if (!linearizeOne(w, k, x_, u_, ref, x_next ? &(*x_next)[k] : nullptr)) w.ok = false;
  };
  pool_.parallelFor(n_, body, weights_.data());
  const bool terminal = linearizeTerminal(x_[n_], ref);
  return terminal && workersOk();
}

bool OcpSolver::linearizeWithBackward(const ocp::Reference& ref,
                                      std::vector<Eigen::VectorXd>& x_next,
                                      std::vector<Eigen::VectorXd>& defects, bool& pass_done) {
  clearWorkerFailures();
  const bool terminal = linearizeTerminal(x_[n_], ref);
  auto produce = [&](int worker, int k) {
    Worker& w = *workers_[worker];
    if (!linearizeOne(w, k, x_, u_, ref, &x_next[k])) w.ok = false;
    defects[k] = x_next[k] - x_[k + 1];
  };
  pass_done = backwardBehind(produce, &defects);
  const bool all = terminal && workersOk();
  pass_done = pass_done && all;  // a failed model: the iteration ends
  return all;
}

RiccatiOutcome OcpSolver::backward(const std::vector<Eigen::VectorXd>* defects, double& expected) {
  const Regularization reg{settings_.min_regularization, settings_.max_regularization,
                           settings_.regularization_factor};
  return riccati_.backward(a_, b_, q_, qf_, defects, reg, mu_, l_, k_, expected);
}

std::unique_ptr<OcpSolver> makeOcpSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid,
                                         const SolverSettings& settings) {
  if (settings.algorithm == Algorithm::kSqp)
    return std::make_unique<SqpSolver>(problem, std::move(grid), settings);
  return std::make_unique<SlqSolver>(problem, std::move(grid), settings);
}

}  // namespace aimpc::solver
