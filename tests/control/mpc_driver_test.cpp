// The synchronous MpcDriver: a policy takes effect `latency` after its update, also when the
// latency is longer than the MPC period (several policies in flight), and bad timing is refused.
#include "aimpc/control/mpc_driver.h"

#include <gtest/gtest.h>

#include "aimpc/ocp/quadratic_cost.h"
#include "test_dynamics.h"

namespace aimpc::control {
namespace {

struct PendulumProblem {
  ocp::OptimalControlProblem problem;
  ocp::Reference ref{2, 1};
  PendulumProblem() {
    problem.dynamics = std::make_shared<testing::PendulumDynamics>();
    problem.running.push_back(std::make_shared<ocp::QuadraticTrackingCost>(
        "track", Eigen::Vector2d(10, 1), Eigen::VectorXd::Constant(1, 0.1)));
    problem.terminal.push_back(std::make_shared<ocp::QuadraticTrackingCost>(
        "final", Eigen::Vector2d(100, 10), Eigen::VectorXd()));
    ref.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
  }
};

mpc::MpcSettings pendulumSettings() {
  mpc::MpcSettings s;
  s.grid = solver::TimeGrid::uniform(20, 1.0);
  return s;
}

// Updates every 2 ms, a clock ticking every 1 ms; returns which update's policy is in force at
// each tick (-1: none yet).
std::vector<long> updateIndexInForce(double latency, int ticks) {
  PendulumProblem p;
  const double period = 0.002, tick = 0.001;
  MpcDriver driver(p.problem, pendulumSettings(), p.ref, period, latency, false, nullptr, 0);
  std::vector<long> in_force;
  const Eigen::Vector2d x(0.3, 0.0);
  for (int i = 0; i < ticks; ++i) {
    const double t = i * tick;
    if (i % 2 == 0) driver.update(t, x, p.ref, Eigen::VectorXd());
    in_force.push_back(driver.policy(t).update_index);
  }
  return in_force;
}

TEST(MpcDriver, PolicyTakesEffectOneLatencyAfterItsUpdate) {
  for (double latency : {0.0, 0.001, 0.0015, 0.002, 0.003, 0.005}) {
    SCOPED_TRACE(latency);
    const std::vector<long> in_force = updateIndexInForce(latency, 20);
    for (int i = 0; i < 20; ++i) {
      const double t = i * 0.001;
      // the newest update (every 2 ms, index j at 2 j ms) whose t_j + latency <= t
      long expected = -1;
      for (long j = 0; 2e-3 * j <= t + 1e-12; ++j)
        if (2e-3 * j + latency <= t + 1e-12) expected = j;
      EXPECT_EQ(in_force[i], expected) << "tick " << i;
    }
  }
}

TEST(MpcDriver, RefusesNonPositivePeriodAndNegativeLatency) {
  PendulumProblem p;
  EXPECT_THROW(MpcDriver(p.problem, pendulumSettings(), p.ref, 0.0, 0.0, false, nullptr, 0),
               std::invalid_argument);
  try {
    MpcDriver(p.problem, pendulumSettings(), p.ref, 0.002, -1e-3, false, nullptr, 0);
    FAIL() << "a negative latency was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("latency"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aimpc::control
