// Zero-order-hold discretization of a linear system xdot = A x + B u over h [s] (issue 14: the
// LQ model of an interval from one linearization at its start node):
//   A_d = e^{A h},   B_d = (integral_0^h e^{A s} ds) B = h phi1(A h) B,
//   phi1(X) = sum_{j >= 0} X^j / (j + 1)!,  e^X = I + X phi1(X),
// by scaling and squaring (Moler & Van Loan 2003, method 3): X_s = A h / 2^s with
// |X_s|_1 <= 1/2, phi1(X_s) by a Horner series of the lowest order p <= 8 whose truncation
// |X_s|^(p+1) / (p+1)! is below 1e-10 (p = 3 for |X_s| = 0.01, 8 for 0.5: then 5e-9), then s
// squarings (relative error of A_d and B_d about 1e-9, tests/solver), of
// the augmented [[E, F], [0, I]]^2 = [[E^2, E F + F], [0, I]], starting from E = e^{X_s},
// F = h_s phi1(X_s) B. Stable for any stiffness (a mode lambda < 0 gives e^{lambda h} in
// (0, 1)), unlike explicit RK4 beyond |lambda| h = 2.785.
// Dimensions: A n x n, B n x m; ad n x n, bd n x m. Workspace for (n, m); no allocation.
#pragma once

#include <Eigen/Core>

namespace aimpc::solver {

struct ZohWorkspace {
  ZohWorkspace(int n, int m);
  Eigen::MatrixXd x, phi, tmp, e2, f, f2;
};

// Returns false (outputs unspecified) when A, B or h is not finite, h < 0, or the sizes differ.
bool zohDiscretize(const Eigen::Ref<const Eigen::MatrixXd>& a,
                   const Eigen::Ref<const Eigen::MatrixXd>& b, double h, ZohWorkspace& w,
                   Eigen::Ref<Eigen::MatrixXd> ad, Eigen::Ref<Eigen::MatrixXd> bd);

}  // namespace aimpc::solver
