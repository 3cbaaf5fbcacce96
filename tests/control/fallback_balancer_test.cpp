// FallbackBalancer (control/fallback_balancer.h) on the shipped ballbot planning model: the
// Riccati solution satisfies the discrete algebraic Riccati equation, the closed loop is stable,
// the discretization composes as an exponential does, the nonlinear planning model under the LQR
// returns upright from a tilt with the arm held, and control() does not allocate.
#include "aimpc/control/fallback_balancer.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "aimpc/model/forward_dynamics.h"
#include "allocation_counter.h"
#include "ballbot_fixture.h"

namespace aimpc::control {
namespace {

Eigen::VectorXd startState(const model::RobotModel& m) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.nx());
  x[m.dofIndex("shoulder_pitch")] = 0.3;
  x[m.dofIndex("elbow")] = 0.6;
  return x;
}

TEST(FallbackBalancer, RiccatiSolutionSatisfiesTheDiscreteRiccatiEquation) {
  testing::PlanningModel pm;
  const FallbackBalancer f(pm.robot, startState(pm.robot), 0.001);
  const Eigen::MatrixXd &a = f.discreteA(), &b = f.discreteB(), &p = f.riccati();
  const Eigen::MatrixXd s = f.inputWeight() + b.transpose() * p * b;
  const Eigen::MatrixXd rhs = f.stateWeight() + a.transpose() * p * a -
                              a.transpose() * p * b * s.ldlt().solve(b.transpose() * p * a);
  EXPECT_LT((rhs - p).norm() / p.norm(), 1e-9);
  // P is symmetric positive definite
  EXPECT_LT((p - p.transpose()).norm(), 1e-9 * p.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(p);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  // K is the minimizer of the one-step Bellman problem
  EXPECT_LT((f.gain() - s.ldlt().solve(b.transpose() * p * a)).norm(), 1e-9 * f.gain().norm());
}

TEST(FallbackBalancer, ClosedLoopIsStableWhereTheOpenLoopIsNot) {
  testing::PlanningModel pm;
  const FallbackBalancer f(pm.robot, startState(pm.robot), 0.001);
  const Eigen::MatrixXd closed = f.discreteA() - f.discreteB() * f.gain();
  const double open_radius = f.discreteA().eigenvalues().cwiseAbs().maxCoeff();
  const double closed_radius = closed.eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_GT(open_radius, 1.0 + 1e-6) << "the upright ballbot is unstable";
  EXPECT_LT(closed_radius, 1.0);
}

TEST(FallbackBalancer, DiscretizationComposesAsTheExponential) {
  testing::PlanningModel pm;
  const FallbackBalancer f1(pm.robot, startState(pm.robot), 0.002);
  const FallbackBalancer f2(pm.robot, startState(pm.robot), 0.001);
  // e^{A 2h} = (e^{A h})^2 and B_d(2h) = A_d(h) B_d(h) + B_d(h)
  const Eigen::MatrixXd &a1 = f1.discreteA(), &a2 = f2.discreteA();
  EXPECT_LT((a1 - a2 * a2).norm() / a1.norm(), 1e-10);
  const Eigen::MatrixXd b2 = a2 * f2.discreteB() + f2.discreteB();
  EXPECT_LT((f1.discreteB() - b2).norm() / f1.discreteB().norm(), 1e-10);
}

TEST(FallbackBalancer, PlanningModelReturnsToItsEquilibriumFromATiltWithTheArmHeld) {
  testing::PlanningModel pm;
  const model::RobotModel& m = pm.robot;
  const double h = 0.001;
  FallbackBalancer f(m, startState(m), h);
  const auto& w = m.omniwheels();
  Eigen::VectorXd x = startState(m);
  f.engage(x);
  x[w.dof_pitch] = 3.0 * M_PI / 180.0;
  x[w.dof_roll] = -2.0 * M_PI / 180.0;
  Eigen::VectorXd u(m.nu()), k1, k2, k3, k4;
  const int nv = m.nv();
  const auto flow = [&](const Eigen::VectorXd& s, Eigen::VectorXd& out) {
    ASSERT_TRUE(model::forwardDynamics(m, pm.data, s.head(nv), s.tail(nv), u));
    out.resize(m.nx());
    out << s.tail(nv), pm.data.qdd;
  };
  double max_tilt = 0.0;
  for (int i = 0; i < 5000; ++i) {  // 5 s, the input held over each tick
    ASSERT_TRUE(f.control(x, u));
    flow(x, k1);
    flow(x + 0.5 * h * k1, k2);
    flow(x + 0.5 * h * k2, k3);
    flow(x + h * k3, k4);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    max_tilt = std::max(max_tilt, std::hypot(x[w.dof_pitch], x[w.dof_roll]));
  }
  EXPECT_LT(max_tilt, 10.0 * M_PI / 180.0);
  // to the pose's equilibrium (the arm's weight ahead of the ball tilts the base back)
  EXPECT_NEAR(x[w.dof_pitch], f.holdState()[w.dof_pitch], 0.2 * M_PI / 180.0);
  EXPECT_NEAR(x[w.dof_roll], f.holdState()[w.dof_roll], 0.2 * M_PI / 180.0);
  EXPECT_LT(x.tail(nv).norm(), 0.01) << "at rest";
  EXPECT_LT(std::hypot(x[w.dof_x], x[w.dof_y]), 0.3) << "the ball stays near where it was";
  EXPECT_NEAR(x[m.dofIndex("elbow")], 0.6, 0.05) << "the arm is held";
}

// At the hold state and its inputs nothing accelerates (model::forwardDynamics, not the
// Newton residual it solved), for the start pose and for an arm raised elsewhere.
TEST(FallbackBalancer, HoldIsAnEquilibriumOfTheForwardDynamics) {
  testing::PlanningModel pm;
  const model::RobotModel& m = pm.robot;
  FallbackBalancer f(m, startState(m), 0.001);
  Eigen::VectorXd x = startState(m);
  for (int pose = 0; pose < 2; ++pose) {
    if (pose == 1) {
      x[m.dofIndex("shoulder_pitch")] = 0.9;
      x[m.dofIndex("shoulder_yaw")] = 0.5;
      f.engage(x);
    }
    const Eigen::VectorXd& xh = f.holdState();
    ASSERT_TRUE(
        model::forwardDynamics(m, pm.data, xh.head(m.nv()), xh.tail(m.nv()), f.holdInput()));
    EXPECT_LT(pm.data.qdd.norm(), 1e-8) << "pose " << pose;
    EXPECT_EQ(xh.tail(m.nv()).norm(), 0.0);
    EXPECT_DOUBLE_EQ(xh[m.dofIndex("elbow")], 0.6);
  }
  EXPECT_GT(std::abs(f.holdState()[m.omniwheels().dof_pitch]), 1e-3) << "a tilted equilibrium";
}

TEST(FallbackBalancer, ControlAndEngageDoNotAllocate) {
  testing::PlanningModel pm;
  FallbackBalancer f(pm.robot, startState(pm.robot), 0.001);
  Eigen::VectorXd x = startState(pm.robot), u(pm.robot.nu());
  x[0] = 0.1;
  const testing::AllocationScope scope;
  f.engage(x);
  for (int i = 0; i < 10; ++i)
    f.control(x, u);
  EXPECT_EQ(scope.count(), 0u);
}

TEST(FallbackBalancer, NonFiniteStateGivesZeroTorquesAndFalse) {
  testing::PlanningModel pm;
  FallbackBalancer f(pm.robot, startState(pm.robot), 0.001);
  Eigen::VectorXd x = startState(pm.robot), u = Eigen::VectorXd::Ones(pm.robot.nu());
  x[3] = NAN;
  EXPECT_FALSE(f.control(x, u));
  EXPECT_EQ(u.norm(), 0.0);
}

}  // namespace
}  // namespace aimpc::control
