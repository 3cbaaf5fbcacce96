// Multiple-shooting Gauss-Newton SQP for the optimal control problem of paper eqs. 1-4 on the
// solvers' fixed grid (ocp_solver.h), after OCS2's SqpSolver (Grandia et al. 2023, section IV):
// the nodes x_0..x_N and the inputs u_0..u_{N-1} are the decision variables, the dynamics are
// the equality constraints x_{k+1} = F(x_k, u_k) (composite RK4 of each interval from its own
// node: every interval independent of the others, so evaluated in parallel), and x_0 = the
// measured state. One iteration:
//   1. at every node the interval model (A_k, B_k, F_k; interval_model.h), the defect
//      c_k = F_k - x_{k+1} and the Gauss-Newton cost quadratization (running cost h_k-scaled);
//   2. the QP of the step (dx, du) with dx_{k+1} = A_k dx_k + B_k du_k + c_k,
//      dx_0 = x0 - x_0, solved by the Riccati recursion (riccati.h): gains K_k, l_k, then the
//      forward pass du_k = l_k + K_k dx_k;
//   3. a filter line search on alpha in [min_step, 1] (Waechter & Biegler 2006, as OCS2): the
//      trial w + alpha dw is accepted when its defect norm theta (2-norm of the stacked
//      defects, the initial one included) or its cost J decreases enough,
//        theta' < (1 - g) theta  or  J' < J - g theta   (g = 1e-6),
//      and, when both theta and theta' are below 1e-6 and the step descends (dJ < 0, dJ the
//      cost's directional derivative), by Armijo's J' <= J + armijo alpha dJ; theta' above 1e6
//      is rejected;
//   4. stop when the relative cost change is below the tolerance with theta below 1e-6
//      (kConverged) or after the iteration limit.
// The published policy is u = u_k + K_k (x - x_k) with the QP's Riccati gains. No rollout: a
// cold start needs no stabilizing gains (the guess x_k = x0 is closed by the first QP step).
#pragma once

#include "aimpc/solver/ocp_solver.h"

namespace aimpc::solver {

class SqpSolver final : public OcpSolver {
 public:
  SqpSolver(const ocp::OptimalControlProblem& problem, TimeGrid grid, SolverSettings settings);
  SolverResult solve(double t0, ocp::ConstVectorRef x0, const ocp::Reference& ref,
                     int iterations) override;

  // Defect tolerances of the filter [state units, 2-norm]: below kMinDefect the Armijo test
  // decides, above kMaxDefect a trial is rejected.
  static constexpr double kMinDefect = 1e-6, kMaxDefect = 1e6, kFilterMargin = 1e-6;

 private:
  // Cost and defect norm of the trial (x_ + alpha dx_, u_ + alpha du_) into (xt_, ut_), nodes in
  // parallel; false when a value is not finite.
  bool evaluateTrial(ocp::ConstVectorRef x0, const ocp::Reference& ref, double alpha, double& cost,
                     double& defect);
  std::vector<Eigen::VectorXd> f_, c_, dx_, du_, xt_, ut_, ft_;
  std::vector<double> node_cost_, node_defect_;
};

}  // namespace aimpc::solver
