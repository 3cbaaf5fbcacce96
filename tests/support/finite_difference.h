// Central finite differences, the independent reference for every analytic derivative.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace aimpc::testing {

// J(:, j) = (f(x + h e_j) - f(x - h e_j)) / (2 h); f: VectorXd -> VectorXd.
template <class F>
Eigen::MatrixXd centralDifference(F&& f, const Eigen::VectorXd& x, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd jac(f0.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    jac.col(j) = (f(xp) - f(xm)) / (2.0 * h);
  }
  return jac;
}

// max |a - b| / max(1, max |b|): the "relative" error of the tests.
inline double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace aimpc::testing
