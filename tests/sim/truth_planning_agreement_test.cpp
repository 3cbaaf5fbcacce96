// The truth model (free ball rolling on the floor with contacts, base on a ball joint driven by
// three motors along the omniwheel torque axes) and the planning model (slides + ZYX hinges,
// our RobotModel with S^T(q)) are the same robot: the actuation map and the no-slip reduction
// are right together. Trajectories are compared coordinate by coordinate; the error is
// max_t |x_truth - x_planning| relative to the planning coordinate's excursion max_t |x(t) - x(0)|.
#include <gtest/gtest.h>

#include <iostream>

#include "aimpc/model/forward_dynamics.h"
#include "aimpc/model/inverse_dynamics.h"
#include "aimpc/sim/ballbot_state.h"
#include "ballbot_fixture.h"

namespace aimpc::sim {
namespace {

using testing::PlanningModel;

// Planning trajectory under constant u with RK4 at dt, sampled every step.
std::vector<Eigen::VectorXd> planningTrajectory(PlanningModel& p, Eigen::VectorXd x,
                                                const Eigen::VectorXd& u, double dt, int steps) {
  const int nv = p.robot.nv();
  auto f = [&](const Eigen::VectorXd& s) {
    Eigen::VectorXd dx(2 * nv);
    model::forwardDynamics(p.robot, p.data, s.head(nv), s.tail(nv), u);
    dx << s.tail(nv), p.data.qdd;
    return dx;
  };
  std::vector<Eigen::VectorXd> traj{x};
  for (int k = 0; k < steps; ++k) {
    const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2),
                          k4 = f(x + dt * k3);
    x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    traj.push_back(x);
  }
  return traj;
}

struct Comparison {
  Eigen::VectorXd relative_error;  // per position coordinate
  Eigen::VectorXd excursion;
};

Comparison runBoth(const Eigen::VectorXd& x0, const Eigen::VectorXd& u, double duration) {
  PlanningModel p;
  const MjModelPtr truth = loadModel(truthModelPath());
  // Joint-range constraints are not part of the planning dynamics (the MPC keeps the arm inside
  // them with soft constraints); switch them off so the arm may swing freely in both models.
  truth->opt.disableflags |= mjDSBL_LIMIT;
  const MjDataPtr d = makeData(truth.get());
  const BallbotTruthState state(truth.get(), p.robot);
  state.write(truth.get(), d.get(), x0);
  for (int k = 0; k < p.robot.nu(); ++k)
    d->ctrl[k] = u[k];  // same actuator order
  const double dt = truth->opt.timestep;
  const int steps = static_cast<int>(std::lround(duration / dt));
  const auto plan = planningTrajectory(p, x0, u, dt, steps);
  const int nv = p.robot.nv();
  Eigen::VectorXd x(2 * nv), err = Eigen::VectorXd::Zero(nv), exc = Eigen::VectorXd::Zero(nv);
  for (int k = 1; k <= steps; ++k) {
    mj_step(truth.get(), d.get());
    EXPECT_EQ(activeWarning(d.get()), "");
    state.read(truth.get(), d.get(), x);
    err = err.cwiseMax((x.head(nv) - plan[k].head(nv)).cwiseAbs());
    exc = exc.cwiseMax((plan[k].head(nv) - x0.head(nv)).cwiseAbs());
  }
  return {err.cwiseQuotient(exc.cwiseMax(1e-9)), exc};
}

void report(const char* what, const Comparison& c) {
  std::cout << what << "\n  excursion      " << c.excursion.transpose() << "\n  relative error "
            << c.relative_error.transpose() << "\n";
}

TEST(TruthPlanningAgreement, SameTorquesFor300ms) {
  PlanningModel p;
  const int nv = p.robot.nv();
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * nv);
  x0[p.robot.dofIndex("shoulder_pitch")] = 0.3;
  x0[p.robot.dofIndex("elbow")] = 0.6;
  // Arm torques: gravity compensation plus an offset; wheel torques that drive and yaw.
  const Eigen::VectorXd g = model::gravityForces(p.robot, p.data, x0.head(nv));
  Eigen::VectorXd u(p.robot.nu());
  u << 0.6, -0.4, 0.3, g[5] + 0.3, g[6] + 0.5, g[7] - 0.2;
  const Comparison c = runBoth(x0, u, 0.3);
  report("constant torques, 0.3 s", c);
  for (int i = 0; i < nv; ++i)
    EXPECT_LT(c.relative_error[i], 0.02) << p.robot.dof(i).name << " excursion " << c.excursion[i];
}

TEST(TruthPlanningAgreement, FreeResponseFromTiltFor500ms) {
  PlanningModel p;
  const int nv = p.robot.nv();
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * nv);
  x0[p.robot.dofIndex("base_pitch")] = 0.05;
  const Comparison c = runBoth(x0, Eigen::VectorXd::Zero(p.robot.nu()), 0.5);
  report("free response from 0.05 rad pitch, 0.5 s", c);
  EXPECT_GT(c.excursion[p.robot.dofIndex("base_pitch")], 0.1);  // it really falls
  for (int i = 0; i < nv; ++i) {
    if (c.excursion[i] < 1e-6) continue;  // symmetric motion: y, yaw, roll, shoulder yaw stay 0
    EXPECT_LT(c.relative_error[i], 0.02) << p.robot.dof(i).name << " excursion " << c.excursion[i];
  }
}

}  // namespace
}  // namespace aimpc::sim
