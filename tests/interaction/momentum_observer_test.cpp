// The momentum observer recovers a constant external generalized force acting on the planning
// model (simulated with RK4 at 1 ms, the force added to its dynamics) after a few time constants,
// and it ignores everything the model explains (zero estimate without external force).
#include "aimpc/interaction/momentum_observer.h"

#include <gtest/gtest.h>

#include "aimpc/model/actuation.h"
#include "aimpc/ocp/robot_dynamics.h"
#include "aimpc/solver/rk4.h"
#include "ballbot_fixture.h"

namespace aimpc::interaction {
namespace {

Eigen::VectorXd estimate(const Eigen::VectorXd& f_ext, double gain, double duration) {
  testing::PlanningModel p;
  const int nv = p.robot.nv(), nx = p.robot.nx(), nu = p.robot.nu();
  ocp::RobotDynamics dyn(p.robot);
  dyn.setExternalForce(f_ext);
  auto data = dyn.createData();
  solver::Rk4Workspace rk4(nx, nu);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nx), xn(nx), u(nu);
  x[p.robot.dofIndex("shoulder_pitch")] = 0.3;
  MomentumObserver obs(p.robot, gain);
  obs.reset(x.head(nv), x.tail(nv));
  const double dt = 0.001;
  for (int k = 0; k < static_cast<int>(duration / dt); ++k) {
    const double t = k * dt;
    for (int i = 0; i < nu; ++i)
      u[i] = 0.5 * std::sin(3.0 * t + i);  // excite every joint
    EXPECT_TRUE(solver::rk4Step(dyn, *data, t, x, u, dt, rk4, xn));
    x = xn;
    model::actuationForce(p.robot, p.data, x.head(nv), u, false);  // S^T u over the step
    EXPECT_TRUE(obs.update(dt, x.head(nv), x.tail(nv), p.data.actuation_force));
  }
  return obs.externalForce();
}

TEST(MomentumObserver, RecoversConstantExternalForce) {
  Eigen::VectorXd f(8);
  f << 3.0, -2.0, 0.5, 1.5, -1.0, 0.3, -0.8, 0.4;
  const Eigen::VectorXd r = estimate(f, 50.0, 0.5);
  EXPECT_LT((r - f).cwiseAbs().maxCoeff(), 0.02 * f.cwiseAbs().maxCoeff()) << r.transpose();
}

TEST(MomentumObserver, ZeroWithoutExternalForce) {
  const Eigen::VectorXd r = estimate(Eigen::VectorXd::Zero(8), 50.0, 0.5);
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 0.02) << r.transpose();  // [N, N m]: discretization only
}

TEST(MomentumObserver, RejectsBadGainAndNonFiniteInput) {
  testing::PlanningModel p;
  EXPECT_THROW(MomentumObserver(p.robot, 0.0), std::invalid_argument);
  MomentumObserver obs(p.robot, 10.0);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(8);
  obs.reset(z, z);
  Eigen::VectorXd bad = z;
  bad[2] = std::nan("");
  EXPECT_FALSE(obs.update(0.001, bad, z, z));
  EXPECT_TRUE(obs.externalForce().allFinite());
}

}  // namespace
}  // namespace aimpc::interaction
