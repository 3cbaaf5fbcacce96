// Riccati recursion of the LQ subproblem that both solvers of the optimal control problem solve
// every iteration (SLQ: Farshidian et al. 2017; multiple-shooting SQP: Grandia et al. 2023,
// "Perceptive locomotion through nonlinear model predictive control", section IV):
//   min  sum_k 1/2 [dx; du]^T [Qxx Qux^T; Qux Quu]_k [dx; du] + qx_k^T dx + qu_k^T du
//        + 1/2 dx_N^T Qf_xx dx_N + qf_x^T dx_N
//   s.t. dx_{k+1} = A_k dx_k + B_k du_k + c_k,   k = 0..N-1,
// with the defects c_k = F(x_k, u_k) - x_{k+1} of multiple shooting (c = 0 for single
// shooting: SLQ). Backward, from S_N = Qf_xx, s_N = qf_x:
//   s' = s_{k+1} + S_{k+1} c_k,
//   Qx = qx + A^T s',  Qu = qu + B^T s',  Qxx = Qxx + A^T S A,  Quu = Quu + B^T S B + mu I,
//   Qux = Qux + B^T S A,  l_k = -Quu^-1 Qu,  K_k = -Quu^-1 Qux,
//   S_k = Qxx + Qux^T K_k (symmetrized),  s_k = Qx + K_k^T Qu;
// and expected = sum_k l_k^T Qu_k (< 0 for a descent direction). Forward, from dx_0:
//   du_k = l_k + K_k dx_k,  dx_{k+1} = A_k dx_k + B_k du_k + c_k.
// Levenberg-Marquardt: when Quu + mu I is not positive definite at some k, mu grows by `factor`
// (at least to 1e-9) and the pass restarts, up to mu_max; after a pass mu shrinks by `factor`
// (not below mu_min). Dimensions: A nx x nx, B nx x nu, K nu x nx. No allocation. The products
// are taken with [A B] as one matrix (H = [A B]^T S [A B] gives Qxx, Qux and Quu at once, two
// products where there were five) and Q_uu is factored by model/dense_cholesky.h. The shipped
// robots' sizes take compile-time-sized products (fixed_sizes.h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "aimpc/ocp/cost.h"

namespace aimpc::solver {

struct Regularization {
  double min = 1e-8, max = 1e8, factor = 10.0;  // [cost / input^2], [-]
};

enum class RiccatiOutcome { kOk, kRegularizationLimit, kNonFinite };

class RiccatiRecursion {
 public:
  RiccatiRecursion(int nx, int nu);
  // defects: nullptr for c = 0. mu [cost / input^2] in/out.
  RiccatiOutcome backward(const std::vector<Eigen::MatrixXd>& a,
                          const std::vector<Eigen::MatrixXd>& b,
                          const std::vector<ocp::QuadraticApproximation>& q,
                          const ocp::QuadraticApproximation& qf,
                          const std::vector<Eigen::VectorXd>* defects, const Regularization& reg,
                          double& mu, std::vector<Eigen::VectorXd>& l,
                          std::vector<Eigen::MatrixXd>& k, double& expected);
  // One pass at a fixed mu, step by step (what backward() repeats under its schedule), for a
  // caller that has the interval models one at a time, N-1 first: start(qf), then
  // step(k, ...) for k = N-1 down to 0. step() returns false when Q_uu + mu I is not positive
  // definite (non_finite: when S or s is not finite); expected() sums l_k^T Qu_k of the steps.
  // mu is not changed: after a successful pass backward()'s mu / factor is the caller's.
  void start(const ocp::QuadraticApproximation& qf);
  bool step(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
            const ocp::QuadraticApproximation& q, const Eigen::VectorXd* defect, double mu,
            Eigen::VectorXd& l, Eigen::MatrixXd& k, bool& non_finite);
  double expected() const { return expected_; }
  // dx (N + 1, dx[0] given) and du (N) of the step, all sized already; defects as in backward().
  static void forward(const std::vector<Eigen::MatrixXd>& a, const std::vector<Eigen::MatrixXd>& b,
                      const std::vector<Eigen::VectorXd>* defects,
                      const std::vector<Eigen::VectorXd>& l, const std::vector<Eigen::MatrixXd>& k,
                      std::vector<Eigen::VectorXd>& dx, std::vector<Eigen::VectorXd>& du);

 private:
  bool pass(const std::vector<Eigen::MatrixXd>& a, const std::vector<Eigen::MatrixXd>& b,
            const std::vector<ocp::QuadraticApproximation>& q,
            const ocp::QuadraticApproximation& qf, const std::vector<Eigen::VectorXd>* defects,
            double mu, std::vector<Eigen::VectorXd>& l, std::vector<Eigen::MatrixXd>& k,
            double& expected, bool& non_finite);
  // step() for compile-time sizes (fixed_sizes.h), chosen at construction
  template <int NX, int NU>
  bool stepSized(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                 const ocp::QuadraticApproximation& q, const Eigen::VectorXd* defect, double mu,
                 Eigen::VectorXd& l, Eigen::MatrixXd& k, bool& non_finite);
  using StepFunction = bool (RiccatiRecursion::*)(const Eigen::MatrixXd&, const Eigen::MatrixXd&,
                                                  const ocp::QuadraticApproximation&,
                                                  const Eigen::VectorXd*, double, Eigen::VectorXd&,
                                                  Eigen::MatrixXd&, bool&);
  int nx_, nu_;
  Eigen::MatrixXd s_, ab_, sab_, h_, quu_, qux_, quu_factor_;
  Eigen::VectorXd sv_, g_, qu_, quu_inv_diag_;
  // [Qu Qux] in, [l K] out of the solve with Q_uu (rows: inputs)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> lk_;
  double expected_ = 0.0;
  StepFunction step_;
};

}  // namespace aimpc::solver
