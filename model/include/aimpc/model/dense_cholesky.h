// Small dense Cholesky factorization M = L L^T and in-place solves, written as plain loops:
// for the 5-30 dof matrices of this library they beat Eigen's dynamic-size blocked LLT, whose
// per-call overhead dominated the linearization (measured with `aimpc bench dynamics`) and the
// Riccati recursion (solver/riccati.h).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace aimpc::model {

// Lower factor into l (upper part untouched) and 1 / L(i, i) into inv_diag. Returns false
// unless M is positive definite.
inline bool choleskyFactor(const Eigen::MatrixXd& m, Eigen::MatrixXd& l,
                           Eigen::VectorXd& inv_diag) {
  const int n = static_cast<int>(m.rows());
  for (int j = 0; j < n; ++j) {
    double d = m(j, j);
    for (int k = 0; k < j; ++k)
      d -= l(j, k) * l(j, k);
    if (!(d > 0.0)) return false;  // also rejects NaN
    const double ljj = std::sqrt(d);
    l(j, j) = ljj;
    const double inv = 1.0 / ljj;
    inv_diag[j] = inv;
    for (int i = j + 1; i < n; ++i) {
      double s = m(i, j);
      for (int k = 0; k < j; ++k)
        s -= l(i, k) * l(j, k);
      l(i, j) = s * inv;
    }
  }
  return true;
}

// b <- (L L^T)^-1 b for a vector b (size n). inv_diag holds 1 / L(i, i).
inline void choleskySolveInPlace(const Eigen::MatrixXd& l, const Eigen::VectorXd& inv_diag,
                                 Eigen::VectorXd& b) {
  const int n = static_cast<int>(l.rows());
  const double* lp = l.data();
  double* x = b.data();
  for (int k = 0; k < n; ++k) {  // L y = b, axpy form over contiguous columns of L
    const double xk = (x[k] *= inv_diag[k]);
    const double* lk = lp + k * n;
    for (int i = k + 1; i < n; ++i)
      x[i] -= lk[i] * xk;
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y, dot products over columns of L
    const double* li = lp + i * n;
    double s = x[i];
    for (int k = i + 1; k < n; ++k)
      s -= li[k] * x[k];
    x[i] = s * inv_diag[i];
  }
}

using RowMajorMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// B <- (L L^T)^-1 B for a row-major B with many columns: whole rows are updated at once
// (contiguous, vectorizable), which beats column-by-column substitution for n x 22 systems.
inline void choleskySolveInPlace(const Eigen::MatrixXd& l, const Eigen::VectorXd& inv_diag,
                                 RowMajorMatrixXd& b) {
  const int n = static_cast<int>(l.rows());
  const int m = static_cast<int>(b.cols());
  double* bp = b.data();
  for (int i = 0; i < n; ++i) {
    double* ri = bp + i * m;
    for (int k = 0; k < i; ++k) {
      const double lik = l(i, k);
      const double* rk = bp + k * m;
      for (int c = 0; c < m; ++c)
        ri[c] -= lik * rk[c];
    }
    const double s = inv_diag[i];
    for (int c = 0; c < m; ++c)
      ri[c] *= s;
  }
  for (int i = n - 1; i >= 0; --i) {
    double* ri = bp + i * m;
    for (int k = i + 1; k < n; ++k) {
      const double lki = l(k, i);
      const double* rk = bp + k * m;
      for (int c = 0; c < m; ++c)
        ri[c] -= lki * rk[c];
    }
    const double s = inv_diag[i];
    for (int c = 0; c < m; ++c)
      ri[c] *= s;
  }
}

}  // namespace aimpc::model
