// The omniwheel actuation map S^T(q): the unit-test matrix of DESIGN.md section 4 at q = 0, the
// virtual-power definition at random q (body rates from finite differences of the kinematic
// model's base rotation, independent of the Euler-rate formula), and d(S^T u)/dq.
#include "aimpc/model/actuation.h"

#include <gtest/gtest.h>

#include "aimpc/model/kinematics.h"
#include "finite_difference.h"
#include "random_robot.h"

namespace aimpc::model {
namespace {

using testing::centralDifference;
using testing::randomRobot;
using testing::relativeError;

Eigen::Vector3d vee(const Eigen::Matrix3d& s) {
  return 0.5 * Eigen::Vector3d(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1));
}

TEST(Actuation, OmniwheelMapAtZeroEqualsDesignMatrix) {
  const RobotModel model(randomRobot(1, 3, true));
  RobotData data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv());
  const Eigen::MatrixXd& st = actuationMatrix(model, data, q);
  Eigen::Matrix<double, 5, 3> expected;
  expected << 0, -9.568, 9.568,  //
      11.049, -5.524, -5.524,    //
      -1.381, -1.381, -1.381,    //
      0, 1.196, -1.196,          //
      1.381, -0.691, -0.691;
  EXPECT_LT((st.topLeftCorner(5, 3) - expected).cwiseAbs().maxCoeff(), 1e-3) << st;
  EXPECT_TRUE(st.bottomLeftCorner(model.nv() - 5, 3).isZero(0.0));
}

TEST(Actuation, EqualsVirtualPowerMapAtRandomConfigurations) {
  const RobotModel model(randomRobot(2, 3, true));
  RobotData data(model), kin(model);
  const auto& w = model.omniwheels();
  const int nv = model.nv();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(nv);
    for (int i = 0; i < nv; ++i)
      q[i] = 0.6 * uni(rng);
    // J_phi column j: wheel speeds for v = e_j.
    Eigen::MatrixXd jphi(3, nv);
    forwardKinematics(model, kin, q);
    const Eigen::Matrix3d r = kin.rotation[w.dof_roll];
    for (int j = 0; j < nv; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      forwardKinematics(model, kin, qp);
      const Eigen::Matrix3d rp = kin.rotation[w.dof_roll];
      forwardKinematics(model, kin, qm);
      const Eigen::Matrix3d rm = kin.rotation[w.dof_roll];
      const Eigen::Vector3d omega_body = vee(r.transpose() * (rp - rm) / (2 * h));
      const Eigen::Vector3d omega_ball =
          Eigen::Vector3d(j == w.dof_y ? -1.0 : 0.0, j == w.dof_x ? 1.0 : 0.0, 0.0) / w.ball_radius;
      for (int i = 0; i < 3; ++i)
        jphi(i, j) = (w.ball_radius / w.wheel_radius) *
                     model.wheelAxes().col(i).dot(r.transpose() * omega_ball - omega_body);
    }
    const Eigen::MatrixXd& st = actuationMatrix(model, data, q);
    EXPECT_LT((st.leftCols(3) - jphi.transpose()).cwiseAbs().maxCoeff(), 1e-7) << trial;
  }
}

TEST(Actuation, ForceDerivativeMatchesFiniteDifferences) {
  const RobotModel model(randomRobot(3, 3, true));
  RobotData data(model), scratch(model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::VectorXd q(model.nv()), u(model.nu());
  for (int i = 0; i < model.nv(); ++i)
    q[i] = 0.6 * uni(rng);
  for (int k = 0; k < model.nu(); ++k)
    u[k] = 5 * uni(rng);
  actuationForce(model, data, q, u, true);
  EXPECT_LT((data.actuation_force - actuationMatrix(model, scratch, q) * u).norm(), 1e-12);
  const auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    actuationForce(model, scratch, x, u, false);
    return scratch.actuation_force;
  };
  EXPECT_LT(relativeError(data.dactuation_dq, centralDifference(f, q)), 1e-7);
}

}  // namespace
}  // namespace aimpc::model
