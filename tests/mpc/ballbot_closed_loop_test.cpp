// MPC in closed loop with the planning model itself as the plant (RK4 at 1 ms, MPC every 5 ms,
// policy tau = u*(t) + K(t)(x - x*(t)) torque-limited at 1 kHz): the ballbot manipulator holds
// its balance and moves the base 1 m; between slow updates the policy's feedback alone keeps it
// up (the sign of the law); with either solver (SLQ, multiple-shooting SQP).
#include <gtest/gtest.h>

#include <iostream>

#include "aimpc/mpc/mpc.h"
#include "aimpc/ocp/robot_problem.h"
#include "aimpc/solver/rk4.h"
#include "allocation_counter.h"
#include "ballbot_fixture.h"

namespace aimpc::mpc {
namespace {

class BallbotClosedLoop : public ::testing::TestWithParam<solver::Algorithm> {
 protected:
  MpcSettings settings() const {
    MpcSettings s;
    s.solver.algorithm = GetParam();
    return s;
  }
};
INSTANTIATE_TEST_SUITE_P(Solvers, BallbotClosedLoop,
                         ::testing::Values(solver::Algorithm::kSlq, solver::Algorithm::kSqp),
                         [](const auto& info) { return std::string(toString(info.param)); });

struct ClosedLoop {
  testing::PlanningModel p;
  ocp::OptimalControlProblem problem =
      ocp::makeRobotProblem(p.robot, ocp::defaultRobotProblemSettings(p.robot));
  ocp::Reference ref{p.robot.nx(), p.robot.nu()};
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(p.robot.nx());
  ClosedLoop() {
    x0[p.robot.dofIndex("shoulder_pitch")] = 0.3;
    x0[p.robot.dofIndex("elbow")] = 0.6;
  }
};

TEST_P(BallbotClosedLoop, HoldsBalanceAndMovesTheBaseOneMetre) {
  ClosedLoop c;
  const auto& robot = c.p.robot;
  Eigen::VectorXd target = c.x0;
  target[robot.dofIndex("ball_x")] = 1.0;
  c.ref.setConstant(target, Eigen::VectorXd::Zero(robot.nu()));
  Mpc mpc(c.problem, settings());
  auto plant = c.problem.dynamics->createData();
  solver::Rk4Workspace rk4(robot.nx(), robot.nu());
  Eigen::VectorXd x = c.x0, u(robot.nu()), xn(robot.nx());
  const double dt = 0.001;
  double max_tilt = 0.0;
  const int pitch = robot.dofIndex("base_pitch"), roll = robot.dofIndex("base_roll");
  for (int step = 0; step < 6000; ++step) {
    const double t = step * dt;
    if (step % 5 == 0) {
      const MpcUpdate up = mpc.update(t, x, c.ref);
      ASSERT_TRUE(up.published) << "t " << t << " " << solver::toString(up.solve.status) << " x "
                                << x.transpose();
    }
    ASSERT_TRUE(mpc.policy().evaluate(t, x, u));
    for (int k = 0; k < robot.nu(); ++k)
      u[k] = std::clamp(u[k], -robot.input(k).limit, robot.input(k).limit);
    ASSERT_TRUE(solver::rk4Step(*c.problem.dynamics, *plant, t, x, u, dt, rk4, xn));
    x = xn;
    max_tilt = std::max({max_tilt, std::abs(x[pitch]), std::abs(x[roll])});
  }
  const double final_x = x[robot.dofIndex("ball_x")];
  std::cout << "final ball x " << final_x << " m, max tilt " << max_tilt * 180 / M_PI
            << " deg, failures " << mpc.failures() << "\n";
  EXPECT_NEAR(final_x, 1.0, 0.02);
  EXPECT_LT(max_tilt, 15.0 * M_PI / 180.0);
  EXPECT_LT(std::abs(x[robot.nv() + robot.dofIndex("ball_x")]), 0.05);
}

// MPC updates only every 100 ms from a base tilted by 3 deg: between updates the robot is held by
// the policy's feedback alone, so it falls when the law's sign is not the solver's.
TEST_P(BallbotClosedLoop, FeedbackAloneHoldsTheBalanceBetweenSlowUpdates) {
  ClosedLoop c;
  const auto& robot = c.p.robot;
  c.ref.setConstant(c.x0, Eigen::VectorXd::Zero(robot.nu()));
  Mpc mpc(c.problem, settings());
  auto plant = c.problem.dynamics->createData();
  solver::Rk4Workspace rk4(robot.nx(), robot.nu());
  Eigen::VectorXd x = c.x0, u(robot.nu()), xn(robot.nx());
  const int pitch = robot.dofIndex("base_pitch"), roll = robot.dofIndex("base_roll");
  x[pitch] = 3.0 * M_PI / 180.0;
  double max_tilt = 0.0;
  for (int step = 0; step < 3000; ++step) {
    const double t = step * 0.001;
    if (step % 100 == 0) {
      ASSERT_TRUE(mpc.update(t, x, c.ref).published) << t;
    }
    ASSERT_TRUE(mpc.policy().evaluate(t, x, u));
    for (int k = 0; k < robot.nu(); ++k)
      u[k] = std::clamp(u[k], -robot.input(k).limit, robot.input(k).limit);
    ASSERT_TRUE(solver::rk4Step(*c.problem.dynamics, *plant, t, x, u, 0.001, rk4, xn));
    x = xn;
    max_tilt = std::max({max_tilt, std::abs(x[pitch]), std::abs(x[roll])});
  }
  // with the opposite sign the rollout diverges within the first second (no policy published)
  EXPECT_LT(max_tilt, 15.0 * M_PI / 180.0);
  EXPECT_LT(std::abs(x[pitch]), 5.0 * M_PI / 180.0) << "on its way back upright";
}

}  // namespace
}  // namespace aimpc::mpc
