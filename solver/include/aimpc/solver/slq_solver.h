// Sequential Linear Quadratic (SLQ) solver of the optimal control problem of paper eqs. 1-4
// (Farshidian et al. 2017), single shooting in discrete time on a fixed grid (ocp_solver.h):
//   1. roll the current policy u = u_k + K_k (x - x_k) out from the measured state with
//      composite RK4 (zero-order hold on u over each interval);
//   2. the LQ model of every interval (interval_model.h) and the Gauss-Newton quadratization of
//      the cost, the running cost scaled by the interval length h_k (rectangle rule);
//   3. Riccati backward pass with Levenberg-Marquardt regularization of Q_uu (riccati.h, no
//      defects), giving the feedforward l_k and the feedback gains K_k;
//   4. Armijo backtracking line search on alpha in [min_step, 1] with sequential rollouts of
//      u = u_k + alpha l_k + K_k (x - x_k);
//   5. stop on a relative cost change below the tolerance or the iteration limit.
#pragma once

#include <atomic>

#include "aimpc/solver/ocp_solver.h"

namespace aimpc::solver {

class SlqSolver final : public OcpSolver {
 public:
  SlqSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid, SolverSettings settings);
  SolverResult solve(double t0, ocp::ConstVectorRef x0, const ocp::Reference& ref,
                     int iterations) override;

 private:
  // Rolls out u = u_k + alpha l_k + K_k (x - x_k) into (xt_, ut_); returns the cost or NaN.
  // With `ready`, stores k + 1 into it (release) once xt_[k] and ut_[k] are final, and n_ at the
  // end (also on failure). With `modeled`, each step is linearizeOne()'s with the end state (exact
  // RK4: the same end state) and *modeled says whether all interval models were finite.
  double rollout(ocp::ConstVectorRef x0, const ocp::Reference& ref, double alpha,
                 std::atomic<int>* ready = nullptr, bool* modeled = nullptr);
  // rollout(x0, ref, 0) and the interval models and cost quadratization around (xt_, ut_)
  // (linearized: all finite). With worker threads the workers take the intervals in order as
  // the rollout releases them; once it is done, all threads take the rest from interval N-1
  // down, and the calling thread runs the first Riccati pass behind them (pass_done: it went
  // through on finite models, its gains ready for usePipelinedPass; otherwise solve()'s
  // backward() decides). On one thread with exact_rk4 the rollout's steps are the interval
  // models' own. Every interval is computed the same on any thread, and the pass is backward()'s
  // arithmetic, so the result does not depend on the thread count.
  // solve() retries a warm rollout that fails with the gains of one-linearization interval
  // models (not exact_rk4) once, with the gains of the exact RK4 Jacobians around the last
  // solution (exact_models_): at a 2 ms MPC period the heavy door's MRAC run diverged there.
  double rolloutAndLinearize(ocp::ConstVectorRef x0, const ocp::Reference& ref, bool& linearized,
                             SolverTimings& timings, bool& pass_done);
  std::vector<Eigen::VectorXd> xt_, ut_;
  // midpoint_rk4 with worker threads: the midpoint state of each substep of each interval (up to
  // its most substeps), from the rollout
  std::vector<std::vector<Eigen::VectorXd>> x_mid_;
  Eigen::VectorXd dx_;  // the rollout's x - x_k (worker 0's thread only)
};

}  // namespace aimpc::solver
