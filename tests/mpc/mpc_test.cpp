// Receding-horizon behaviour: warm start, failure handling, policy evaluation and hand-over,
// the threaded runner, and no allocation per update.
#include "aimpc/mpc/mpc.h"

#include <gtest/gtest.h>

#include <thread>

#include "aimpc/config/mpc_settings.h"
#include "aimpc/mpc/mpc_thread.h"
#include "aimpc/mpc/policy_exchange.h"
#include "aimpc/ocp/quadratic_cost.h"
#include "aimpc/ocp/robot_environment_dynamics.h"
#include "aimpc/ocp/robot_problem.h"
#include "allocation_counter.h"
#include "ballbot_fixture.h"
#include "test_dynamics.h"

namespace aimpc::mpc {
namespace {

using testing::PendulumDynamics;

struct PendulumSetup {
  std::shared_ptr<PendulumDynamics> dyn = std::make_shared<PendulumDynamics>();
  ocp::OptimalControlProblem problem;
  ocp::Reference ref{2, 1};
  PendulumSetup() {
    problem.dynamics = dyn;
    problem.running.push_back(std::make_shared<ocp::QuadraticTrackingCost>(
        "track", Eigen::Vector2d(10, 1), Eigen::VectorXd::Constant(1, 0.1)));
    problem.terminal.push_back(std::make_shared<ocp::QuadraticTrackingCost>(
        "final", Eigen::Vector2d(100, 10), Eigen::VectorXd()));
    ref.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
  }
};

MpcSettings convergingSettings() {
  MpcSettings s;
  s.grid = solver::TimeGrid::uniform(30, 1.5);
  s.solver.relative_cost_tolerance = 1e-6;
  s.iterations_per_update = 50;
  return s;
}

TEST(Mpc, WarmStartCutsIterations) {
  PendulumSetup p;
  const Eigen::Vector2d x0(0.4, 0.0);
  Mpc cold(p.problem, convergingSettings());
  const MpcUpdate first = cold.update(0.0, x0, p.ref);
  ASSERT_TRUE(first.published);
  // Advance the state along the plan by 5 ms; re-solve warm and cold.
  Eigen::Vector2d x1;
  cold.policy().plannedState(0.005, x1);
  const MpcUpdate warm = cold.update(0.005, x1, p.ref);
  Mpc fresh(p.problem, convergingSettings());
  const MpcUpdate from_scratch = fresh.update(0.005, x1, p.ref);
  ASSERT_EQ(warm.solve.status, solver::SolverStatus::kConverged);
  ASSERT_EQ(from_scratch.solve.status, solver::SolverStatus::kConverged);
  EXPECT_LT(warm.solve.iterations, from_scratch.solve.iterations)
      << "warm " << warm.solve.iterations << " cold " << from_scratch.solve.iterations;
  EXPECT_NEAR(warm.solve.cost, from_scratch.solve.cost, 1e-3 * from_scratch.solve.cost);
}

TEST(Mpc, NonFiniteDynamicsFailAndKeepTheLastGoodPolicy) {
  PendulumSetup p;
  MpcSettings s;
  s.grid = solver::TimeGrid::uniform(30, 1.5);
  Mpc mpc(p.problem, s);
  ASSERT_TRUE(mpc.update(0.0, Eigen::Vector2d(0.3, 0), p.ref).published);
  const Policy before = mpc.policy();
  p.dyn->inject_nan = true;
  const MpcUpdate bad = mpc.update(0.005, Eigen::Vector2d(0.29, 0), p.ref);
  EXPECT_FALSE(bad.published);
  EXPECT_EQ(bad.solve.status, solver::SolverStatus::kNonFinite);
  EXPECT_EQ(mpc.failures(), 1);
  EXPECT_EQ(mpc.policy().update_index, before.update_index);
  EXPECT_EQ(mpc.policy().times, before.times);
  for (size_t k = 0; k < before.u.size(); ++k)
    EXPECT_EQ(mpc.policy().u[k], before.u[k]);
  // A NaN measurement is rejected the same way.
  p.dyn->inject_nan = false;
  EXPECT_FALSE(mpc.update(0.01, Eigen::Vector2d(std::nan(""), 0), p.ref).published);
  EXPECT_TRUE(mpc.update(0.01, Eigen::Vector2d(0.28, 0), p.ref).published);
}

// A warm start that diverges (here: one poisoned evaluation in its first rollout) is retried at
// once from a cold start, and that update publishes; a persistent fault still publishes nothing.
TEST(Mpc, FailedWarmStartIsRetriedFromAColdStart) {
  PendulumSetup p;
  MpcSettings s;
  s.grid = solver::TimeGrid::uniform(30, 1.5);
  Mpc mpc(p.problem, s);
  ASSERT_TRUE(mpc.update(0.0, Eigen::Vector2d(0.3, 0), p.ref).published);
  EXPECT_EQ(mpc.solver().coldStartHold()[0], 0.0);  // the first start keeps u_ref
  p.dyn->nan_evaluations = 1;
  const MpcUpdate up = mpc.update(0.005, Eigen::Vector2d(0.29, 0), p.ref);
  EXPECT_TRUE(up.restarted);
  // the restart's guess holds the pendulum: u_ref (0) + du = -m g l sin(theta) (ocp_solver.h)
  EXPECT_NEAR(mpc.solver().coldStartHold()[0], -9.81 * std::sin(0.29), 1e-7);
  EXPECT_TRUE(up.published);
  EXPECT_EQ(mpc.restarts(), 1);
  EXPECT_EQ(mpc.failures(), 0);
  EXPECT_EQ(p.dyn->nan_evaluations, 0);
  const MpcUpdate next = mpc.update(0.01, Eigen::Vector2d(0.28, 0), p.ref);
  EXPECT_FALSE(next.restarted);  // warm again
  EXPECT_TRUE(next.published);
}

// With one-linearization interval models the same poisoned evaluation is absorbed inside the
// solve by the SLQ's retry with the exact models' gains: no cold restart, and the MPC counts it.
TEST(Mpc, CountsTheSlqRetriesWithTheExactModels) {
  PendulumSetup p;
  MpcSettings s;
  s.grid = solver::TimeGrid::uniform(30, 1.5);
  s.solver.linearization = solver::Linearization::kMidpointRk4;
  Mpc mpc(p.problem, s);
  ASSERT_TRUE(mpc.update(0.0, Eigen::Vector2d(0.3, 0), p.ref).published);
  EXPECT_EQ(mpc.exactModelRetries(), 0);
  p.dyn->nan_evaluations = 1;
  const MpcUpdate up = mpc.update(0.005, Eigen::Vector2d(0.29, 0), p.ref);
  EXPECT_TRUE(up.published);
  EXPECT_TRUE(up.solve.exact_model_retry);
  EXPECT_FALSE(up.restarted);
  EXPECT_EQ(mpc.exactModelRetries(), 1);
  EXPECT_EQ(mpc.restarts(), 0);
  EXPECT_TRUE(mpc.update(0.01, Eigen::Vector2d(0.28, 0), p.ref).published);
  EXPECT_EQ(mpc.exactModelRetries(), 1);
}

TEST(Policy, EvaluatesFeedforwardPlusFeedbackWithZeroOrderHold) {
  Policy p;
  p.times = {0.0, 0.1, 0.3};
  p.x = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 4)};
  p.u = {Eigen::VectorXd::Constant(1, 5.0), Eigen::VectorXd::Constant(1, 7.0)};
  p.gains = {(Eigen::MatrixXd(1, 2) << 1, 10).finished(),
             (Eigen::MatrixXd(1, 2) << -1, 0.5).finished()};
  Eigen::VectorXd u(1);
  // t = 0.05: x* = (0.5, 1), u* = 5, K = [1 10]; x = (0, 0) -> 5 + K (x - x*) = 5 - 0.5 - 10
  ASSERT_TRUE(p.evaluate(0.05, Eigen::Vector2d(0, 0), u));
  EXPECT_DOUBLE_EQ(u[0], -5.5);
  // t = 0.2: x* = (2, 3), u* = 7, K = [-1 0.5]; x = (1, 1) -> 7 + 1 - 1
  ASSERT_TRUE(p.evaluate(0.2, Eigen::Vector2d(1, 2), u));
  EXPECT_DOUBLE_EQ(u[0], 7.5);
  // Past the horizon the last node holds: x* = (3, 4), u* = 7.
  ASSERT_TRUE(p.evaluate(1.0, Eigen::Vector2d(3, 4), u));
  EXPECT_DOUBLE_EQ(u[0], 7.0);
  EXPECT_FALSE(p.evaluate(0.2, Eigen::Vector2d(std::nan(""), 0), u));
  EXPECT_FALSE(Policy{}.evaluate(0.0, Eigen::Vector2d(0, 0), u));
}

TEST(PolicyExchange, ReaderSeesNewestAndNeverATornPolicy) {
  PolicyExchange ex;
  EXPECT_TRUE(ex.latest().empty());
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (long i = 0; i < 20000; ++i) {
      Policy& p = ex.writeBuffer();
      p.times.assign(3, static_cast<double>(i));
      p.u.assign(2, Eigen::VectorXd::Constant(4, static_cast<double>(i)));
      p.update_index = i;
      ex.publish();
    }
    done = true;
  });
  long last = -1;
  while (!done) {
    const Policy& p = ex.latest();
    if (p.empty()) continue;
    ASSERT_GE(p.update_index, last);  // never goes back in time
    for (double t : p.times)
      ASSERT_EQ(t, static_cast<double>(p.update_index));
    for (const auto& u : p.u)
      ASSERT_TRUE((u.array() == p.update_index).all());
    last = p.update_index;
  }
  writer.join();
  EXPECT_EQ(ex.latest().update_index, 19999);
}

TEST(MpcThread, SolvesInTheBackgroundAndPublishes) {
  PendulumSetup p;
  MpcSettings s;
  s.grid = solver::TimeGrid::uniform(30, 1.5);
  MpcThread runner(p.problem, s, p.ref, 0.005);
  EXPECT_TRUE(runner.latestPolicy().empty());
  runner.postObservation(0.0, Eigen::Vector2d(0.3, 0.0));
  runner.waitForUpdates(1);
  for (int i = 1; i <= 5; ++i) {
    runner.postObservation(0.005 * i, Eigen::Vector2d(0.3, 0.0));
    runner.waitForUpdates(i + 1);
  }
  const Policy& policy = runner.latestPolicy();
  ASSERT_FALSE(policy.empty());
  EXPECT_GE(policy.update_index, 1);
  EXPECT_EQ(runner.failures(), 0);
  // one record per update, in order, with the observation's time
  UpdateRecord r;
  for (int i = 0; i <= 5; ++i) {
    ASSERT_TRUE(runner.popRecord(r)) << i;
    EXPECT_EQ(r.time, 0.005 * i);
    EXPECT_TRUE(r.published);
    EXPECT_TRUE(solver::succeeded(r.status));
    EXPECT_EQ(r.iterations, 1);  // iterations_per_update (solve_ms, a wall time, is not asserted)
    EXPECT_GT(r.cost, 0.0);
  }
  EXPECT_FALSE(runner.popRecord(r));
  EXPECT_EQ(runner.droppedRecords(), 0);
  // a poisoned evaluation makes the next update restart from a cold start: its record says so
  p.dyn->nan_evaluations = 1;
  runner.postObservation(0.03, Eigen::Vector2d(0.3, 0.0));
  runner.waitForUpdates(7);
  ASSERT_TRUE(runner.popRecord(r));
  EXPECT_EQ(r.time, 0.03);
  EXPECT_TRUE(r.restarted);
  EXPECT_TRUE(r.published);
  Eigen::VectorXd u(1);
  EXPECT_TRUE(policy.evaluate(0.03, Eigen::Vector2d(0.3, 0.0), u));
  EXPECT_LT(u[0], 0.0);  // pushes the pendulum back towards upright (theta = 0)
}

// Parameters posted with observations reach the model in the MPC thread before the update that
// uses them, and the round trip (post, set, solve, publish) allocates nothing after warm-up.
TEST(MpcThread, PostedParametersReachTheModelWithoutAllocation) {
  PendulumSetup p;
  MpcSettings s;
  s.grid = solver::TimeGrid::uniform(30, 1.5);
  std::vector<double> seen;
  seen.reserve(64);
  auto setter = [&p, &seen](const Eigen::VectorXd& params) {
    p.dyn->damping = params[0];
    seen.push_back(params[1]);
  };
  MpcThread runner(p.problem, s, p.ref, 0.005, setter, 2);
  const Eigen::Vector2d x(0.3, 0.0);
  for (int i = 0; i < 3; ++i) {
    runner.postObservation(0.005 * i, x, Eigen::Vector2d(0.1, i));
    runner.waitForUpdates(i + 1);
  }
  testing::AllocationScope scope;
  for (int i = 3; i < 13; ++i) {
    runner.postObservation(0.005 * i, x, Eigen::Vector2d(0.5, i));
    runner.waitForUpdates(i + 1);
    runner.setReference(p.ref);
    UpdateRecord r;
    while (runner.popRecord(r)) {
    }
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(p.dyn->damping, 0.5);
  ASSERT_EQ(seen.size(), 13u);  // one set per observation, in order
  for (int i = 0; i < 13; ++i)
    EXPECT_EQ(seen[i], i);
  EXPECT_EQ(runner.failures(), 0);
}

// The settings of config/mpc.yaml, RK4 substeps included (the composite steps must not
// allocate either).
MpcSettings shippedGrid() {
  MpcSettings s =
      config::readMpcSettings(config::loadYamlFile(config::configDirectory() + "/mpc.yaml").root());
  EXPECT_GT(s.solver.max_integration_step, 0.0);
  return s;
}

TEST(Mpc, BallbotUpdateAllocatesNothingAfterWarmUp) {
  testing::PlanningModel pm;
  const auto problem = ocp::makeRobotProblem(pm.robot, ocp::defaultRobotProblemSettings(pm.robot));
  ocp::Reference ref(pm.robot.nx(), pm.robot.nu());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(pm.robot.nx());
  x[pm.robot.dofIndex("shoulder_pitch")] = 0.3;
  ref.setConstant(x, Eigen::VectorXd::Zero(pm.robot.nu()));
  for (const auto algorithm : {solver::Algorithm::kSlq, solver::Algorithm::kSqp})
    for (int threads : {1, 2}) {
      MpcSettings s = shippedGrid();
      s.solver.threads = threads;
      s.solver.algorithm = algorithm;
      s.solver.adaptive_substeps = true;
      Mpc mpc(problem, s);
      Eigen::VectorXd u(pm.robot.nu());
      for (int i = 0; i < 3; ++i)
        mpc.update(0.005 * i, x, ref);
      testing::AllocationScope scope;
      for (int i = 3; i < 13; ++i) {
        x[0] += 1e-4;
        ASSERT_TRUE(mpc.update(0.005 * i, x, ref).published);
        ASSERT_TRUE(mpc.policy().evaluate(0.005 * i + 0.001, x, u));
      }
      EXPECT_EQ(scope.count(), 0u) << toString(algorithm) << ", " << threads << " thread(s)";
    }
}

// The same with the robot-environment model (eq. 8 plus the guide) whose parameters change
// before every update, as an interaction controller does.
TEST(Mpc, BallbotEnvironmentUpdateAllocatesNothingAfterWarmUp) {
  testing::PlanningModel pm;
  auto problem = ocp::makeRobotProblem(pm.robot, ocp::defaultRobotProblemSettings(pm.robot));
  auto env = std::make_shared<ocp::RobotEnvironmentDynamics>(pm.robot, "grasp");
  problem.dynamics = env;
  ocp::Reference ref(pm.robot.nx(), pm.robot.nu());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(pm.robot.nx());
  x[pm.robot.dofIndex("shoulder_pitch")] = 0.3;
  ref.setConstant(x, Eigen::VectorXd::Zero(pm.robot.nu()));
  model::EnvironmentParameters e;
  e.mass = 2.0;
  e.damping = 10.0;
  e.static_force = 3.0;
  e.guide_mass = 50.0;
  e.guide_stiffness = 2000.0;
  e.guide_damping = 400.0;
  e.guide_anchor = Eigen::Vector3d(0.4, 0.0, 1.16);
  for (const auto algorithm : {solver::Algorithm::kSlq, solver::Algorithm::kSqp}) {
    MpcSettings s = shippedGrid();
    s.solver.algorithm = algorithm;
    s.solver.adaptive_substeps = true;
    Mpc mpc(problem, s);
    for (int i = 0; i < 3; ++i) {
      env->setParameters(e, 0.005);
      mpc.update(0.005 * i, x, ref);
    }
    testing::AllocationScope scope;
    for (int i = 3; i < 13; ++i) {
      e.virtual_force.x() = 0.1 * i;
      env->setParameters(e, 0.005);
      ASSERT_TRUE(mpc.update(0.005 * i, x, ref).published);
    }
    EXPECT_EQ(scope.count(), 0u) << toString(algorithm);
  }
}

}  // namespace
}  // namespace aimpc::mpc
