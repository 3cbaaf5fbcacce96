// The shipped planning model: the omniwheel map at q = 0 equals DESIGN.md section 4, the exact
// derivatives of f(x, u) match central finite differences at random states, and the gripper
// reaches a handle 1.0 m above the floor and 0.5 m in front of the ball centre within the
// joint ranges.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "aimpc/model/actuation.h"
#include "aimpc/model/forward_dynamics.h"
#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/kinematics.h"
#include "ballbot_fixture.h"
#include "finite_difference.h"

namespace aimpc::sim {
namespace {

using testing::PlanningModel;

TEST(PlanningModel, OmniwheelMapAtZeroEqualsDesignMatrix) {
  PlanningModel p;
  const Eigen::MatrixXd& st =
      model::actuationMatrix(p.robot, p.data, Eigen::VectorXd::Zero(p.robot.nv()));
  Eigen::Matrix<double, 5, 3> expected;
  expected << 0, -9.568, 9.568, 11.049, -5.524, -5.524, -1.381, -1.381, -1.381, 0, 1.196, -1.196,
      1.381, -0.691, -0.691;
  EXPECT_LT((st.topLeftCorner(5, 3) - expected).cwiseAbs().maxCoeff(), 1e-3) << st;
  // Arm inputs drive their own joints only.
  EXPECT_EQ(st.bottomRightCorner(3, 3), Eigen::MatrixXd::Identity(3, 3));
  EXPECT_TRUE(st.topRightCorner(5, 3).isZero(0.0));
}

TEST(PlanningModel, FlowDerivativesMatchFiniteDifferences) {
  PlanningModel p;
  testing::RandomState rs(21);
  model::RobotData scratch(p.robot);
  const int nv = p.robot.nv(), nx = p.robot.nx(), nu = p.robot.nu();
  Eigen::MatrixXd a(nx, nx), b(nx, nu);
  for (int s = 0; s < 50; ++s) {
    Eigen::VectorXd x(nx);
    x << rs.q(p.robot), rs.v(p.robot);
    const Eigen::VectorXd u = rs.u(p.robot);
    ASSERT_TRUE(model::stateSpaceJacobians(p.robot, p.data, x, u, a, b));
    const auto fx = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
      model::forwardDynamics(p.robot, scratch, y.head(nv), y.tail(nv), u);
      Eigen::VectorXd f(nx);
      f << y.tail(nv), scratch.qdd;
      return f;
    };
    const auto fu = [&](const Eigen::VectorXd& w) -> Eigen::VectorXd {
      model::forwardDynamics(p.robot, scratch, x.head(nv), x.tail(nv), w);
      Eigen::VectorXd f(nx);
      f << x.tail(nv), scratch.qdd;
      return f;
    };
    ASSERT_LT(testing::relativeError(a, testing::centralDifference(fx, x)), 1e-6) << s;
    ASSERT_LT(testing::relativeError(b, testing::centralDifference(fu, u)), 1e-6) << s;
  }
}

TEST(PlanningModel, GripperReachesHandleHeightInsideJointRanges) {
  PlanningModel p;
  const int nv = p.robot.nv(), f = p.robot.frameIndex("grasp");
  const int pitch = p.robot.dofIndex("shoulder_pitch"), elbow = p.robot.dofIndex("elbow");
  const Eigen::Vector3d target(0.5, 0.0, 1.0);  // world: floor at z = 0, ball centre at x = 0
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nv);
  q[pitch] = 0.5;
  q[elbow] = 0.5;
  Eigen::MatrixXd jp(3, nv), jr(3, nv);
  for (int it = 0; it < 50; ++it) {
    model::forwardKinematics(p.robot, p.data, q);
    const Eigen::Vector3d e = target - model::framePose(p.robot, p.data, f).translation;
    if (e.norm() < 1e-10) break;
    model::frameJacobians(p.robot, p.data, f, jp, jr);
    Eigen::Matrix2d jxz;
    jxz << jp(0, pitch), jp(0, elbow), jp(2, pitch), jp(2, elbow);
    const Eigen::Vector2d dq = jxz.lu().solve(Eigen::Vector2d(e.x(), e.z()));
    q[pitch] += dq[0];
    q[elbow] += dq[1];
  }
  model::forwardKinematics(p.robot, p.data, q);
  EXPECT_LT((model::framePose(p.robot, p.data, f).translation - target).norm(), 1e-6);
  for (int j : {pitch, elbow}) {
    EXPECT_GT(q[j], p.robot.dof(j).lower + 0.1) << p.robot.dof(j).name;
    EXPECT_LT(q[j], p.robot.dof(j).upper - 0.1) << p.robot.dof(j).name;
  }
}

}  // namespace
}  // namespace aimpc::sim

namespace aimpc::sim {
namespace {
TEST(PlanningModel, ArmlessBaseModelHasTenStatesAndThreeWheels) {
  const MjModelPtr m = loadModel(modelsDirectory() + "/planning/ballbot_base.xml");
  const model::RobotModel robot = buildRobotModel(m.get(), RobotModelOptions{{}});
  EXPECT_EQ(robot.nx(), 10);
  EXPECT_EQ(robot.nu(), 3);
  EXPECT_NEAR(robot.totalMass(), 2.65 + 18.66, 1e-12);
}
}  // namespace
}  // namespace aimpc::sim
