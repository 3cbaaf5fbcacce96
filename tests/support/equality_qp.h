// The dense reference solution of an equality-constrained QP for the solver tests:
//   min 1/2 z^T H z + g^T z  s.t.  C z = d,
// from its KKT system [H C^T; C 0] [z; lambda] = [-g; d] by full-pivoting LU.
#pragma once

#include <Eigen/Dense>

namespace aimpc::testing {

inline Eigen::VectorXd solveEqualityQp(const Eigen::MatrixXd& h, const Eigen::VectorXd& g,
                                       const Eigen::MatrixXd& c, const Eigen::VectorXd& d) {
  const auto nz = h.rows(), nc = c.rows();
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(nz + nc, nz + nc);
  kkt.topLeftCorner(nz, nz) = h;
  kkt.topRightCorner(nz, nc) = c.transpose();
  kkt.bottomLeftCorner(nc, nz) = c;
  Eigen::VectorXd rhs(nz + nc);
  rhs << -g, d;
  return kkt.fullPivLu().solve(rhs).head(nz);
}

}  // namespace aimpc::testing
