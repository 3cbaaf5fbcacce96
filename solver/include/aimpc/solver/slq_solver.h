// Sequential Linear Quadratic (SLQ) solver of the optimal control problem of paper eqs. 1-4
// (Farshidian et al. 2017), in discrete time on a fixed grid over the horizon:
//   1. roll the current policy u = u_k + K_k (x - x_k) out from the measured state with RK4
//      (zero-order hold on u over each interval, split into substeps no longer than
//      max_integration_step);
//   2. linearize the RK4 step exactly (rk4.h) and quadratize the cost (Gauss-Newton), the
//      running cost scaled by the interval length h_k (rectangle rule);
//   3. Riccati backward pass with Levenberg-Marquardt regularization of Q_uu, giving the
//      feedforward l_k and the feedback gains K_k = -Q_uu^-1 Q_ux;
//   4. Armijo backtracking line search on alpha in [min_step, 1]:
//      u = u_k + alpha l_k + K_k (x - x_k);
//   5. stop on a relative cost change below the tolerance or the iteration limit.
// Nothing throws out of solve(); every failure is a status. A non-finite value anywhere rejects
// the iteration and leaves the last accepted solution untouched. No allocation in solve() after
// construction (per-thread workspaces are built once).
#pragma once

#include <Eigen/Cholesky>
#include <memory>
#include <string>
#include <vector>

#include "aimpc/ocp/problem.h"
#include "aimpc/solver/rk4.h"
#include "aimpc/solver/worker_pool.h"
#include "aimpc/solver/zoh_discretization.h"

namespace aimpc::solver {

// Interval lengths h_k [s] of the horizon grid, k = 0..N-1.
struct TimeGrid {
  std::vector<double> steps;
  static TimeGrid uniform(int intervals, double horizon);
  // Lengths growing geometrically from first_step so that they sum to horizon: fine where the
  // policy is used (the next few milliseconds), coarse at the far end. Throws
  // std::invalid_argument when first_step * intervals > horizon.
  static TimeGrid geometric(int intervals, double horizon, double first_step);
  int intervals() const { return static_cast<int>(steps.size()); }
  double horizon() const;
};

struct SlqSettings {
  int max_iterations = 1;                 // per solve() call
  double relative_cost_tolerance = 1e-3;  // |dJ| / |J| to stop
  double min_step = 0.1;                  // smallest alpha tried
  double step_factor = 0.5;               // alpha <- alpha * step_factor
  double armijo = 1e-4;                   // sufficient decrease factor
  double initial_regularization = 1e-6;   // mu on Q_uu [cost / input^2]
  double min_regularization = 1e-8;
  double max_regularization = 1e8;
  double regularization_factor = 10.0;
  int threads = 1;  // worker threads for linearization
  // Longest RK4 substep [s] of the rollout and its linearization: an interval h_k is integrated
  // with ceil(h_k / max_integration_step) substeps (rk4.h); 0 = one step per interval.
  double max_integration_step = 0.0;
  // The LQ model of an interval (step 2):
  //   kExactRk4: the exact Jacobians of the composite RK4 step of the rollout (the dynamics'
  //              derivatives at every stage of every substep: 4 per substep);
  //   kNodeExponential: on the intervals the rollout splits into substeps (the long tail of a
  //              geometric grid), one linearization of f at the interval's start node
  //              (x_k, u_k), discretized exactly for a zero-order hold (zoh_discretization.h:
  //              e^{A h}), stable for any stiffness; one-substep intervals (the front, where
  //              the policy is used) keep the exact RK4 Jacobians. The rollout stays composite
  //              RK4.
  enum class Linearization { kExactRk4, kNodeExponential };
  Linearization linearization = Linearization::kExactRk4;
};

enum class SlqStatus {
  kConverged,           // relative cost change below tolerance
  kIterationLimit,      // ran max_iterations, still improving
  kNoDescent,           // the line search found no acceptable step; solution unchanged
  kNonFinite,           // NaN/Inf in rollout, derivatives or backward pass; solution unchanged
  kRegularizationLimit  // Q_uu could not be made positive definite
};
const char* toString(SlqStatus status);
inline bool succeeded(SlqStatus s) {
  return s == SlqStatus::kConverged || s == SlqStatus::kIterationLimit ||
         s == SlqStatus::kNoDescent;
}

struct SlqTimings {  // [us], summed over the iterations of one solve()
  double rollout = 0, linearization = 0, backward_pass = 0, line_search = 0;
};

struct SlqResult {
  SlqStatus status = SlqStatus::kIterationLimit;
  int iterations = 0;
  double cost = 0.0;
  double step = 0.0;  // last accepted alpha (0 when none)
  SlqTimings timings;
};

class SlqSolver {
 public:
  // The problem must outlive the solver. Throws std::invalid_argument for bad settings.
  SlqSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid, SlqSettings settings);

  // Fresh start: u_k = u_ref(t_k), K_k = 0, x from a rollout at the next solve.
  void reset();
  // Runs up to `iterations` SLQ iterations from (t0, x0). When t0 moved forward since the last
  // solve, the previous solution is first shifted to the new grid (warm start).
  SlqResult solve(double t0, ocp::ConstVectorRef x0, const ocp::Reference& ref, int iterations);

  int intervals() const { return grid_.intervals(); }
  const TimeGrid& grid() const { return grid_; }
  const SlqSettings& settings() const { return settings_; }
  const std::vector<double>& times() const { return t_; }            // N + 1
  const std::vector<Eigen::VectorXd>& states() const { return x_; }  // N + 1
  const std::vector<Eigen::VectorXd>& inputs() const { return u_; }  // N
  const std::vector<Eigen::MatrixXd>& gains() const { return k_; }   // N, nu x nx
  bool hasSolution() const { return has_solution_; }
  double regularization() const { return mu_; }

 private:
  struct Worker {
    explicit Worker(const ocp::OptimalControlProblem& p);
    ocp::ProblemData data;
    Rk4Workspace rk4;
    Eigen::VectorXd x_next;
    Eigen::MatrixXd a_c, b_c;  // node linearization (continuous)
    ZohWorkspace zoh;
  };
  void setTimes(double t0);
  void shiftTo(double t0);
  // Rolls out u = u_k + alpha l_k + K_k (x - x_k) into (xt_, ut_); returns the cost or NaN.
  double rollout(ocp::ConstVectorRef x0, const ocp::Reference& ref, double alpha);
  bool linearize(const ocp::Reference& ref);
  bool backwardPass(double& expected_decrease);

  const ocp::OptimalControlProblem& problem_;
  TimeGrid grid_;
  SlqSettings settings_;
  int nx_, nu_, n_;
  WorkerPool pool_;
  std::vector<std::unique_ptr<Worker>> workers_;
  bool has_solution_ = false;
  double mu_;
  std::vector<double> t_, offsets_;
  std::vector<int> substeps_;  // RK4 substeps of each interval
  std::vector<Eigen::VectorXd> x_, u_, l_, xt_, ut_;
  std::vector<Eigen::MatrixXd> k_, a_, b_;
  std::vector<ocp::QuadraticApproximation> q_;
  ocp::QuadraticApproximation qf_;
  // backward pass scratch
  Eigen::MatrixXd s_, sa_, sb_, qxx_, quu_, qux_, quu_inv_qux_;
  Eigen::VectorXd sv_, qx_, qu_;
  Eigen::LLT<Eigen::MatrixXd> quu_llt_;
  const ocp::Reference* ref_ = nullptr;
};

}  // namespace aimpc::solver
