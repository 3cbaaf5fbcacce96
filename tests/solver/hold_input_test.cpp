// holdInput (hold_input.h) against closed forms: the pendulum's gravity torque, the
// least-squares solution of a linear system (Eigen's SVD), an input that moves nothing, and
// dynamics that cannot be evaluated.
#include "aimpc/solver/hold_input.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "test_dynamics.h"

namespace aimpc::solver {
namespace {

TEST(HoldInput, CancelsThePendulumsGravityTorque) {
  testing::PendulumDynamics f;
  f.mass = 2.0;
  auto data = f.createData();
  HoldInputWorkspace w(2, 1);
  Eigen::VectorXd du(1);
  const Eigen::Vector2d x(0.5, 0.0);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Constant(1, 0.7);
  ASSERT_TRUE(holdInput(f, *data, 0.0, x, u0, w, du));
  const double hold = -2.0 * 9.81 * std::sin(0.5);  // xdot = 0 at rest: u = -m g l sin(theta)
  EXPECT_NEAR(u0[0] + du[0], hold, 1e-8 * std::abs(hold));  // the ridge: 1e-9 of du
}

TEST(HoldInput, IsTheLeastSquaresInputOfALinearSystem) {
  // 4 states, 3 inputs of which the last moves nothing: the first two are the least-squares
  // solution of B du = -(A x + B u0), the third stays 0
  Eigen::MatrixXd a(4, 4), b = Eigen::MatrixXd::Zero(4, 3);
  a << 0, 0, 1, 0, 0, 0, 0, 1, 3, -1, -0.2, 0, 0.5, 2, 0, -0.1;
  b(2, 0) = 1.5;
  b(3, 0) = 0.4;
  b(3, 1) = -2.0;
  b(2, 1) = 0.3;
  testing::LinearDynamics f(a, b);
  auto data = f.createData();
  HoldInputWorkspace w(4, 3);
  const Eigen::Vector4d x(0.1, -0.2, 0.3, 0.05);
  const Eigen::Vector3d u0(0.2, -0.1, 5.0);
  Eigen::VectorXd du(3);
  ASSERT_TRUE(holdInput(f, *data, 0.0, x, u0, w, du));
  const Eigen::MatrixXd b_used = b.leftCols(2);
  const Eigen::Vector2d expected =
      b_used.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(-(a * x + b * u0));
  EXPECT_NEAR((du.head(2) - expected).norm(), 0.0, 1e-8 * expected.norm());
  EXPECT_EQ(du[2], 0.0);
}

TEST(HoldInput, FailsWithZeroCorrectionWhenTheDynamicsFail) {
  testing::PendulumDynamics f;
  f.inject_nan = true;
  auto data = f.createData();
  HoldInputWorkspace w(2, 1);
  Eigen::VectorXd du = Eigen::VectorXd::Constant(1, 3.0);
  EXPECT_FALSE(
      holdInput(f, *data, 0.0, Eigen::Vector2d(0.5, 0.0), Eigen::VectorXd::Zero(1), w, du));
  EXPECT_EQ(du[0], 0.0);
}

}  // namespace
}  // namespace aimpc::solver
