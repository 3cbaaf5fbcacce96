// The environment-augmented MPC model as an OCP Dynamics: Jacobians equal finite differences of
// its flow on the shipped planning model, its xdot is the flow's; parameters are projected and
// rate-limited, visibly.
#include "aimpc/ocp/robot_environment_dynamics.h"

#include <gtest/gtest.h>

#include "aimpc/ocp/robot_dynamics.h"
#include "ballbot_fixture.h"
#include "finite_difference.h"

namespace aimpc::ocp {
namespace {

model::EnvironmentParameters door() {
  model::EnvironmentParameters e;
  e.mass = 3.0;
  e.damping = 8.0;
  e.stiffness = 0.0;
  e.static_force = 5.0;
  e.equilibrium = 0.4;
  e.direction = Eigen::Vector3d(0.8, 0.6, 0.0);
  e.virtual_force = Eigen::Vector3d(4.0, -2.0, 1.0);
  e.guide_mass = 50.0;  // the hinge holds the handle across v
  e.guide_stiffness = 2000.0;
  e.guide_damping = 400.0;
  e.guide_anchor = Eigen::Vector3d(0.4, 0.0, 1.1);
  return e;
}

TEST(RobotEnvironmentDynamics, JacobiansMatchFiniteDifferencesOnTheBallbot) {
  testing::PlanningModel p;
  RobotEnvironmentDynamics dyn(p.robot, "grasp");
  EXPECT_FALSE(dyn.setParameters(door(), 0.0).rate_limited);
  auto data = dyn.createData();
  testing::RandomState rs(5);
  const int nx = dyn.nx(), nu = dyn.nu();
  Eigen::MatrixXd a(nx, nx), b(nx, nu);
  Eigen::VectorXd xdot(nx);
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd x(nx);
    x << rs.q(p.robot), rs.v(p.robot);
    const Eigen::VectorXd u = rs.u(p.robot);
    ASSERT_TRUE(dyn.linearize(*data, 0.0, x, u, xdot, a, b));
    const auto fx = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
      Eigen::VectorXd f(nx);
      dyn.flow(*data, 0.0, y, u, f);
      return f;
    };
    const auto fu = [&](const Eigen::VectorXd& w) -> Eigen::VectorXd {
      Eigen::VectorXd f(nx);
      dyn.flow(*data, 0.0, x, w, f);
      return f;
    };
    EXPECT_LT(testing::relativeError(a, testing::centralDifference(fx, x)), 1e-6) << s;
    EXPECT_LT(testing::relativeError(b, testing::centralDifference(fu, u)), 1e-6) << s;
  }
}

// The Dynamics contract the one-thread SLQ rollout relies on: linearize() gives flow()'s xdot bit
// for bit, for the robot alone and with the environment.
TEST(RobotEnvironmentDynamics, LinearizeGivesTheFlowBitForBit) {
  testing::PlanningModel p;
  RobotEnvironmentDynamics env(p.robot, "grasp");
  env.setParameters(door(), 0.0);
  const RobotDynamics robot(p.robot);
  testing::RandomState rs(11);
  const int nx = env.nx(), nu = env.nu();
  Eigen::MatrixXd a(nx, nx), b(nx, nu);
  Eigen::VectorXd from_flow(nx), from_linearize(nx);
  for (const Dynamics* f :
       {static_cast<const Dynamics*>(&robot), static_cast<const Dynamics*>(&env)}) {
    auto data = f->createData();
    for (int s = 0; s < 50; ++s) {
      Eigen::VectorXd x(nx);
      x << rs.q(p.robot), rs.v(p.robot);
      const Eigen::VectorXd u = rs.u(p.robot);
      ASSERT_TRUE(f->flow(*data, 0.0, x, u, from_flow));
      ASSERT_TRUE(f->linearize(*data, 0.0, x, u, from_linearize, a, b));
      EXPECT_EQ(from_flow, from_linearize) << s;
    }
  }
}

TEST(RobotEnvironmentDynamics, ProjectsAndRateLimitsVisibly) {
  testing::PlanningModel p;
  EnvironmentRateLimits limits;
  limits.mass = 10.0;  // kg/s
  RobotEnvironmentDynamics dyn(p.robot, "grasp", limits);
  model::EnvironmentParameters e = door();
  e.mass = -2.0;
  const ParameterUpdate first = dyn.setParameters(e, 0.0);
  EXPECT_TRUE(first.projected);
  EXPECT_EQ(dyn.parameters().mass, 0.0);
  e.mass = 5.0;
  const ParameterUpdate second = dyn.setParameters(e, 0.1);  // at most 1 kg in 0.1 s
  EXPECT_TRUE(second.rate_limited);
  EXPECT_DOUBLE_EQ(dyn.parameters().mass, 1.0);
  e.mass = std::nan("");
  EXPECT_TRUE(dyn.setParameters(e, 0.1).rejected);
  EXPECT_DOUBLE_EQ(dyn.parameters().mass, 1.0);
  EXPECT_THROW(RobotEnvironmentDynamics(p.robot, "no_frame"), std::invalid_argument);
}

}  // namespace
}  // namespace aimpc::ocp
