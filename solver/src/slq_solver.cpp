#include "aimpc/solver/slq_solver.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aimpc::solver {
namespace {

using Clock = std::chrono::steady_clock;
double microseconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

const char* toString(SlqStatus s) {
  switch (s) {
    case SlqStatus::kConverged:
      return "converged";
    case SlqStatus::kIterationLimit:
      return "iteration_limit";
    case SlqStatus::kNoDescent:
      return "no_descent";
    case SlqStatus::kNonFinite:
      return "non_finite";
    case SlqStatus::kRegularizationLimit:
      return "regularization_limit";
  }
  return "unknown";
}

TimeGrid TimeGrid::uniform(int intervals, double horizon) {
  if (intervals < 1 || !(horizon > 0.0))
    throw std::invalid_argument("TimeGrid: intervals >= 1 and horizon > 0 required");
  return {std::vector<double>(intervals, horizon / intervals)};
}

TimeGrid TimeGrid::geometric(int intervals, double horizon, double first_step) {
  if (intervals < 1 || !(horizon > 0.0) || !(first_step > 0.0))
    throw std::invalid_argument("TimeGrid: intervals >= 1, horizon > 0, first_step > 0 required");
  if (first_step * intervals > horizon * (1 + 1e-12))
    throw std::invalid_argument("TimeGrid: first_step * intervals exceeds the horizon");
  // Solve first_step * (r^N - 1) / (r - 1) = horizon for r >= 1 by bisection.
  double lo = 1.0, hi = 2.0;
  const auto sum = [&](double r) {
    return std::abs(r - 1.0) < 1e-12 ? first_step * intervals
                                     : first_step * (std::pow(r, intervals) - 1.0) / (r - 1.0);
  };
  while (sum(hi) < horizon)
    hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sum(mid) < horizon ? lo : hi) = mid;
  }
  TimeGrid g;
  double h = first_step, total = 0.0;
  for (int k = 0; k < intervals; ++k, h *= hi) {
    g.steps.push_back(h);
    total += h;
  }
  for (double& s : g.steps)
    s *= horizon / total;  // exact sum
  return g;
}

double TimeGrid::horizon() const {
  double t = 0.0;
  for (double s : steps)
    t += s;
  return t;
}

SlqSolver::Worker::Worker(const ocp::OptimalControlProblem& p)
    : data(ocp::createProblemData(p)),
      rk4(p.dynamics->nx(), p.dynamics->nu()),
      x_next(p.dynamics->nx()),
      a_c(p.dynamics->nx(), p.dynamics->nx()),
      b_c(p.dynamics->nx(), p.dynamics->nu()),
      zoh(p.dynamics->nx(), p.dynamics->nu()) {}

SlqSolver::SlqSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid, SlqSettings settings)
    : problem_(problem),
      grid_(std::move(grid)),
      settings_(settings),
      nx_(problem.dynamics->nx()),
      nu_(problem.dynamics->nu()),
      n_(grid_.intervals()),
      pool_(settings.threads),
      mu_(settings.initial_regularization) {
  if (n_ < 1) throw std::invalid_argument("SlqSolver: the grid has no interval");
  for (double h : grid_.steps)
    if (!(h > 0.0) || !std::isfinite(h))
      throw std::invalid_argument("SlqSolver: grid steps must be finite and > 0");
  if (settings_.max_iterations < 1) throw std::invalid_argument("SlqSolver: max_iterations < 1");
  if (!(settings_.min_step > 0.0 && settings_.min_step <= 1.0))
    throw std::invalid_argument("SlqSolver: min_step must be in (0, 1]");
  if (!(settings_.step_factor > 0.0 && settings_.step_factor < 1.0))
    throw std::invalid_argument("SlqSolver: step_factor must be in (0, 1)");
  if (!(settings_.max_integration_step >= 0.0) || !std::isfinite(settings_.max_integration_step))
    throw std::invalid_argument("SlqSolver: max_integration_step must be finite and >= 0");
  for (double h : grid_.steps)
    substeps_.push_back(rk4Substeps(h, settings_.max_integration_step));
  for (int w = 0; w < pool_.threads(); ++w)
    workers_.push_back(std::make_unique<Worker>(problem));
  t_.assign(n_ + 1, 0.0);
  offsets_.assign(n_ + 1, 0.0);
  for (int k = 0; k < n_; ++k)
    offsets_[k + 1] = offsets_[k] + grid_.steps[k];
  x_.assign(n_ + 1, Eigen::VectorXd::Zero(nx_));
  xt_ = x_;
  u_.assign(n_, Eigen::VectorXd::Zero(nu_));
  ut_ = u_;
  l_ = u_;
  k_.assign(n_, Eigen::MatrixXd::Zero(nu_, nx_));
  a_.assign(n_, Eigen::MatrixXd::Zero(nx_, nx_));
  b_.assign(n_, Eigen::MatrixXd::Zero(nx_, nu_));
  q_.assign(n_, ocp::QuadraticApproximation(nx_, nu_));
  qf_.resize(nx_, nu_);
  s_.setZero(nx_, nx_);
  sa_.setZero(nx_, nx_);
  sb_.setZero(nx_, nu_);
  qxx_.setZero(nx_, nx_);
  quu_.setZero(nu_, nu_);
  qux_.setZero(nu_, nx_);
  quu_inv_qux_.setZero(nu_, nx_);
  sv_.setZero(nx_);
  qx_.setZero(nx_);
  qu_.setZero(nu_);
  quu_llt_ = Eigen::LLT<Eigen::MatrixXd>(nu_);
}

void SlqSolver::reset() {
  has_solution_ = false;
  mu_ = settings_.initial_regularization;
}

void SlqSolver::setTimes(double t0) {
  for (int k = 0; k <= n_; ++k)
    t_[k] = t0 + offsets_[k];
}

void SlqSolver::shiftTo(double t0) {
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

double SlqSolver::rollout(ocp::ConstVectorRef x0, const ocp::Reference& ref, double alpha) {
  Worker& w = *workers_[0];
  xt_[0] = x0;
  double cost = 0.0;
  for (int k = 0; k < n_; ++k) {
    ut_[k] = u_[k];
    if (alpha != 0.0) ut_[k] += alpha * l_[k];
    ut_[k].noalias() += k_[k] * (xt_[k] - x_[k]);
    cost += grid_.steps[k] * ocp::runningCost(problem_, w.data, ref, t_[k], xt_[k], ut_[k]);
    if (!rk4Integrate(*problem_.dynamics, *w.data.dynamics, t_[k], xt_[k], ut_[k], grid_.steps[k],
                      substeps_[k], w.rk4, xt_[k + 1]))
      return kNaN;
  }
  cost += ocp::terminalCost(problem_, w.data, ref, t_[n_], xt_[n_]);
  return std::isfinite(cost) ? cost : kNaN;
}

bool SlqSolver::linearize(const ocp::Reference& ref) {
  bool ok[64];
  const int threads = pool_.threads();
  for (int i = 0; i < threads && i < 64; ++i)
    ok[i] = true;
  auto body = [&](int worker, int begin, int end) {
    Worker& w = *workers_[worker];
    for (int k = begin; k < end; ++k) {
      const bool node = settings_.linearization == SlqSettings::Linearization::kNodeExponential &&
                        substeps_[k] > 1;
      const bool good = node ? problem_.dynamics->linearize(*w.data.dynamics, t_[k], x_[k], u_[k],
                                                            w.x_next, w.a_c, w.b_c) &&
                                   zohDiscretize(w.a_c, w.b_c, grid_.steps[k], w.zoh, a_[k], b_[k])
                             : rk4IntegrateDerivatives(*problem_.dynamics, *w.data.dynamics, t_[k],
                                                       x_[k], u_[k], grid_.steps[k], substeps_[k],
                                                       w.rk4, w.x_next, a_[k], b_[k]);
      ocp::runningQuadratic(problem_, w.data, ref, t_[k], x_[k], u_[k], grid_.steps[k], q_[k]);
      if (!good || !std::isfinite(q_[k].value) || !q_[k].dx.allFinite() || !q_[k].du.allFinite() ||
          !q_[k].dxx.allFinite() || !q_[k].duu.allFinite())
        ok[worker] = false;
    }
  };
  pool_.parallelFor(n_, body);
  ocp::terminalQuadratic(problem_, workers_[0]->data, ref, t_[n_], x_[n_], qf_);
  bool all = qf_.dx.allFinite() && qf_.dxx.allFinite();
  for (int i = 0; i < threads && i < 64; ++i)
    all = all && ok[i];
  return all;
}

bool SlqSolver::backwardPass(double& expected) {
  for (;;) {
    s_ = qf_.dxx;
    sv_ = qf_.dx;
    expected = 0.0;
    bool ok = true;
    for (int k = n_ - 1; k >= 0 && ok; --k) {
      const Eigen::MatrixXd& a = a_[k];
      const Eigen::MatrixXd& b = b_[k];
      const ocp::QuadraticApproximation& q = q_[k];
      sa_.noalias() = s_ * a;
      sb_.noalias() = s_ * b;
      qx_ = q.dx;
      qx_.noalias() += a.transpose() * sv_;
      qu_ = q.du;
      qu_.noalias() += b.transpose() * sv_;
      qxx_ = q.dxx;
      qxx_.noalias() += a.transpose() * sa_;
      quu_ = q.duu;
      quu_.noalias() += b.transpose() * sb_;
      qux_ = q.dux;
      qux_.noalias() += b.transpose() * sa_;
      quu_.diagonal().array() += mu_;
      quu_llt_.compute(quu_);
      if (quu_llt_.info() != Eigen::Success) {
        ok = false;
        break;
      }
      // l = -Quu^-1 Qu, K = -Quu^-1 Qux
      l_[k] = -qu_;
      quu_llt_.solveInPlace(l_[k]);
      k_[k] = -qux_;
      quu_llt_.solveInPlace(k_[k]);
      expected += l_[k].dot(qu_);
      // s = Qx + K^T Qu (with l: + K^T Quu l + Qux^T l, which cancel to Qux^T l + K^T Qu ...)
      sv_ = qx_;
      sv_.noalias() += k_[k].transpose() * qu_;
      // S = Qxx + Qux^T K (exact for the regularized Quu), symmetrized
      s_ = qxx_;
      s_.noalias() += qux_.transpose() * k_[k];
      s_ = 0.5 * (s_ + s_.transpose()).eval();
      if (!sv_.allFinite() || !s_.allFinite()) return false;
    }
    if (ok) {
      mu_ = std::max(settings_.min_regularization, mu_ / settings_.regularization_factor);
      return true;
    }
    mu_ = std::max(mu_ * settings_.regularization_factor, 1e-9);
    if (mu_ > settings_.max_regularization) return false;
  }
}

SlqResult SlqSolver::solve(double t0, ocp::ConstVectorRef x0, const ocp::Reference& ref,
                           int iterations) {
  SlqResult result;
  if (!std::isfinite(t0) || x0.size() != nx_ || !x0.allFinite()) {
    result.status = SlqStatus::kNonFinite;
    return result;
  }
  if (!has_solution_) {
    // Cold start: around the guess x_k = x0, u_k = u_ref(t_k) compute the Riccati gains once, so
    // that the first rollout is stabilized by feedback (an unstable robot rolled out with
    // open-loop inputs falls over and its linearization is useless).
    setTimes(t0);
    for (int k = 0; k <= n_; ++k)
      x_[k] = x0;
    for (int k = 0; k < n_; ++k) {
      ref.input(t_[k], u_[k]);
      k_[k].setZero();
    }
    double unused = 0.0;
    if (!linearize(ref) || !backwardPass(unused))
      for (auto& gain : k_)
        gain.setZero();
    mu_ = settings_.initial_regularization;
    has_solution_ = true;
  } else if (t0 > t_[0]) {
    shiftTo(t0);
  } else if (t0 < t_[0]) {
    has_solution_ = false;
    return solve(t0, x0, ref, iterations);
  }
  // 1. Rollout of the current policy from the measured state.
  auto t_start = Clock::now();
  double cost = rollout(x0, ref, 0.0);
  auto t_end = Clock::now();
  result.timings.rollout += microseconds(t_start, t_end);
  if (!std::isfinite(cost)) {
    result.status = SlqStatus::kNonFinite;
    return result;
  }
  std::swap(x_, xt_);
  std::swap(u_, ut_);
  result.cost = cost;
  result.status = SlqStatus::kIterationLimit;
  for (int it = 0; it < iterations; ++it) {
    result.iterations = it + 1;
    t_start = Clock::now();
    const bool lin_ok = linearize(ref);
    t_end = Clock::now();
    result.timings.linearization += microseconds(t_start, t_end);
    if (!lin_ok) {
      result.status = SlqStatus::kNonFinite;
      return result;
    }
    // 3.-4. Backward pass and line search; when no step of the Newton direction descends,
    // raise the Levenberg-Marquardt regularization (shorter, more gradient-like steps) and retry.
    double accepted = 0.0, new_cost = cost;
    for (int attempt = 0; attempt < 8 && accepted == 0.0; ++attempt) {
      t_start = Clock::now();
      double expected = 0.0;
      const bool back_ok = backwardPass(expected);
      t_end = Clock::now();
      result.timings.backward_pass += microseconds(t_start, t_end);
      if (!back_ok) {
        result.status = mu_ > settings_.max_regularization ? SlqStatus::kRegularizationLimit
                                                           : SlqStatus::kNonFinite;
        mu_ = settings_.initial_regularization;
        return result;
      }
      t_start = Clock::now();
      for (double alpha = 1.0; alpha >= settings_.min_step * (1 - 1e-12);
           alpha *= settings_.step_factor) {
        const double c = rollout(x0, ref, alpha);
        if (std::isfinite(c) && c <= cost + settings_.armijo * alpha * expected) {
          accepted = alpha;
          new_cost = c;
          break;
        }
      }
      t_end = Clock::now();
      result.timings.line_search += microseconds(t_start, t_end);
      if (accepted == 0.0) {
        mu_ = std::max(mu_, 1e-6) * 100.0;
        if (mu_ > settings_.max_regularization) break;
      }
    }
    if (accepted == 0.0) {
      result.status = SlqStatus::kNoDescent;
      result.step = 0.0;
      mu_ = settings_.initial_regularization;
      return result;
    }
    std::swap(x_, xt_);
    std::swap(u_, ut_);
    result.step = accepted;
    const double change = std::abs(cost - new_cost) / std::max(std::abs(cost), 1e-12);
    cost = new_cost;
    result.cost = cost;
    if (change < settings_.relative_cost_tolerance) {
      result.status = SlqStatus::kConverged;
      return result;
    }
  }
  return result;
}

}  // namespace aimpc::solver
