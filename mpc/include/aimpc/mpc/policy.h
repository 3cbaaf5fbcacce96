// The policy an MPC update publishes (DESIGN.md section 6): node times t_k, planned states x_k,
// inputs u_k and feedback gains K_k. The low level evaluates, at the simulation rate,
//   tau = u*(t) + K(t) (x - x*(t)),
// the solver's own feedback law (K = -Q_uu^-1 Q_ux of solver/riccati.h acts on the deviation from
// the plan, as in its rollout; the paper's tau* + Kp (q* - q) + Kd (qdot* - qdot) is the same law
// with [Kp Kd] = -K),
// with x*(t) linear between nodes and u*, K held over each interval [t_k, t_{k+1}) (the
// zero-order hold the solver planned with); before t_0 the first node, after the horizon the
// last. Evaluation does not allocate; copying a policy onto one of the same size neither.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace aimpc::mpc {

struct Policy {
  std::vector<double> times;           // N + 1 [s]
  std::vector<Eigen::VectorXd> x;      // N + 1
  std::vector<Eigen::VectorXd> u;      // N
  std::vector<Eigen::MatrixXd> gains;  // N, nu x nx
  long update_index = -1;              // which MPC update produced it (-1: none yet)

  bool empty() const { return u.empty(); }
  int nx() const { return x.empty() ? 0 : static_cast<int>(x[0].size()); }
  int nu() const { return u.empty() ? 0 : static_cast<int>(u[0].size()); }
  // u_out = u*(t) + K(t) (x_measured - x*(t)). Returns false when the policy is empty or the
  // result is not finite (u_out is then unspecified).
  bool evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x_measured,
                Eigen::Ref<Eigen::VectorXd> u_out) const;
  // x*(t) and u*(t) alone.
  void plannedState(double t, Eigen::Ref<Eigen::VectorXd> x_out) const;
  void plannedInput(double t, Eigen::Ref<Eigen::VectorXd> u_out) const;

 private:
  int interval(double t, double& w) const;
};

}  // namespace aimpc::mpc
