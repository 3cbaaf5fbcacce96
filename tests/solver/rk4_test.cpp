// RK4 step and composite RK4 (rk4.h): the step of a linear system equals the closed-form
// truncated exponential series, the Jacobians equal central finite differences of the step on a
// nonlinear pendulum, the composite step equals repeated single steps, and on a stiff mode the
// long single step diverges while the substeps stay on the exact decay.
#include "aimpc/solver/rk4.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "test_dynamics.h"

namespace aimpc::solver {
namespace {

using testing::LinearDynamics;
using testing::PendulumDynamics;

TEST(Rk4, SubstepsCoverTheIntervalWithoutExceedingTheLimit) {
  EXPECT_EQ(rk4Substeps(0.0927, 0.03), 4);
  EXPECT_EQ(rk4Substeps(0.06, 0.03), 2);  // an exact multiple gets no extra substep
  EXPECT_EQ(rk4Substeps(0.061, 0.03), 3);
  EXPECT_EQ(rk4Substeps(0.01, 0.03), 1);
  EXPECT_EQ(rk4Substeps(0.5, 0.0), 1);  // no limit
  for (double h = 0.001; h < 0.2; h += 0.0037) {
    const int n = rk4Substeps(h, 0.03);
    EXPECT_LE(h / n, 0.03 * (1 + 1e-9)) << h;
    if (n > 1) {
      EXPECT_GT(h / (n - 1), 0.03) << h;  // and no more substeps than needed
    }
  }
}

TEST(Rk4, LinearStepIsTheTruncatedExponentialSeries) {
  Eigen::MatrixXd a(3, 3), b(3, 1);
  a << 0, 1, 0, -4, -0.5, 1, 0.3, 0, -2;
  b << 0, 1, 0.5;
  LinearDynamics f(a, b);
  auto data = f.createData();
  Rk4Workspace w(3, 1);
  const double h = 0.07;
  const Eigen::Vector3d x(0.3, -0.2, 0.9);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.4);
  Eigen::VectorXd xn(3);
  ASSERT_TRUE(rk4Step(f, *data, 0.0, x, u, h, w, xn));
  const Eigen::MatrixXd ha = h * a, i = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::MatrixXd phi = i + ha + ha * ha / 2 + ha * ha * ha / 6 + ha * ha * ha * ha / 24;
  const Eigen::MatrixXd gamma = h * (i + ha / 2 + ha * ha / 6 + ha * ha * ha / 24) * b;
  EXPECT_LT((xn - (phi * x + gamma * u)).norm(), 1e-14);
  Eigen::MatrixXd ad(3, 3), bd(3, 1);
  ASSERT_TRUE(rk4IntegrateDerivatives(f, *data, 0.0, x, u, h, 3, w, xn, ad, bd));
  // Three substeps of h/3: Phi_3^3 and sum Phi_3^j Gamma_3.
  const Eigen::MatrixXd hs = ha / 3;
  const Eigen::MatrixXd p3 = i + hs + hs * hs / 2 + hs * hs * hs / 6 + hs * hs * hs * hs / 24;
  const Eigen::MatrixXd g3 = h / 3 * (i + hs / 2 + hs * hs / 6 + hs * hs * hs / 24) * b;
  EXPECT_LT((ad - p3 * p3 * p3).norm(), 1e-13);
  EXPECT_LT((bd - (p3 * p3 * g3 + p3 * g3 + g3)).norm(), 1e-13);
  EXPECT_LT((xn - (p3 * p3 * p3 * x + (p3 * p3 * g3 + p3 * g3 + g3) * u)).norm(), 1e-13);
}

TEST(Rk4, CompositeStepEqualsRepeatedSingleSteps) {
  PendulumDynamics f;
  auto data = f.createData();
  Rk4Workspace w(2, 1);
  const Eigen::Vector2d x(0.4, -1.1);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 2.0);
  const double h = 0.09, t = 1.3;
  for (int n : {1, 2, 5}) {
    Eigen::VectorXd composite(2), single(2), next(2);
    ASSERT_TRUE(rk4Integrate(f, *data, t, x, u, h, n, w, composite));
    single = x;
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(rk4Step(f, *data, t + i * h / n, single, u, h / n, w, next));
      single = next;
    }
    EXPECT_EQ(composite, single) << n;  // bitwise: the same operations in the same order
    Eigen::VectorXd with_derivatives(2);
    Eigen::MatrixXd ad(2, 2), bd(2, 1);
    ASSERT_TRUE(rk4IntegrateDerivatives(f, *data, t, x, u, h, n, w, with_derivatives, ad, bd));
    EXPECT_LT((with_derivatives - single).norm(), 1e-15) << n;
  }
}

TEST(Rk4, CompositeJacobiansMatchFiniteDifferences) {
  PendulumDynamics f;
  f.damping = 3.0;
  auto data = f.createData();
  Rk4Workspace w(2, 1);
  const Eigen::Vector2d x(0.7, 0.5);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, -1.5);
  const double h = 0.12;
  for (int n : {1, 4}) {
    Eigen::VectorXd xn(2), xp(2), xm(2);
    Eigen::MatrixXd ad(2, 2), bd(2, 1), ad_fd(2, 2), bd_fd(2, 1);
    ASSERT_TRUE(rk4IntegrateDerivatives(f, *data, 0.0, x, u, h, n, w, xn, ad, bd));
    const double eps = 1e-6;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d dx = Eigen::Vector2d::Zero();
      dx[j] = eps;
      ASSERT_TRUE(rk4Integrate(f, *data, 0.0, x + dx, u, h, n, w, xp));
      ASSERT_TRUE(rk4Integrate(f, *data, 0.0, x - dx, u, h, n, w, xm));
      ad_fd.col(j) = (xp - xm) / (2 * eps);
    }
    Eigen::VectorXd du = Eigen::VectorXd::Constant(1, eps);
    ASSERT_TRUE(rk4Integrate(f, *data, 0.0, x, u + du, h, n, w, xp));
    ASSERT_TRUE(rk4Integrate(f, *data, 0.0, x, u - du, h, n, w, xm));
    bd_fd.col(0) = (xp - xm) / (2 * eps);
    EXPECT_LT((ad - ad_fd).norm(), 1e-8) << n;
    EXPECT_LT((bd - bd_fd).norm(), 1e-8) << n;
  }
}

TEST(Rk4, SubstepsKeepAStiffModeStableWhereOneLongStepDiverges) {
  // xdot = -lambda x with lambda h = 6: one RK4 step multiplies x by
  // R(-6) = 1 - 6 + 18 - 36 + 54 = 31; four substeps (lambda h / 4 = 1.5) by R(-1.5)^4.
  const double lambda = 65.0, h = 6.0 / lambda;
  LinearDynamics f(Eigen::MatrixXd::Constant(1, 1, -lambda), Eigen::MatrixXd::Zero(1, 1));
  auto data = f.createData();
  Rk4Workspace w(1, 1);
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(1), u = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd xn(1);
  ASSERT_TRUE(rk4Integrate(f, *data, 0.0, x, u, h, 1, w, xn));
  EXPECT_NEAR(xn[0], 31.0, 1e-12);
  ASSERT_TRUE(rk4Integrate(f, *data, 0.0, x, u, h, rk4Substeps(h, 0.03), w, xn));
  const double z = -1.5, r = 1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24;
  EXPECT_EQ(rk4Substeps(h, 0.03), 4);
  EXPECT_NEAR(xn[0], std::pow(r, 4), 1e-12);
  EXPECT_LT(std::abs(xn[0]), 0.01);  // exact: exp(-6) = 0.0025
}

}  // namespace
}  // namespace aimpc::solver
