// The kernels of one MPC update on the shipped ballbot planning models, each timed alone, with
// robot:0 the manipulator (planning/ballbot.xml: 16 states, 6 inputs; `aimpc bench mpc`) and
// robot:1 the arm-less base (planning/ballbot_base.xml: 10 states, 3 inputs;
// `--problem ballbot-base`): forward dynamics (the rollouts' RK4 stages), its derivatives (the
// interval models'), both with the environment model too (manipulator only), one interval model
// per linearization scheme, the cost quadratization of the
// robot problem and the Riccati recursion over the shipped 40-interval grid. States are seeded
// random (the same every run). `aimpc bench mpc` times the whole update in closed loop; this says
// where its time goes.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "aimpc/model/environment_dynamics.h"
#include "aimpc/model/forward_dynamics.h"
#include "aimpc/ocp/robot_dynamics.h"
#include "aimpc/ocp/robot_problem.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/robot_model_builder.h"
#include "aimpc/solver/interval_model.h"
#include "aimpc/solver/riccati.h"

namespace {

using namespace aimpc;

struct Ballbot {
  sim::MjModelPtr mj;
  model::RobotModel robot;
  Eigen::VectorXd x, u;
  Ballbot(const std::string& file, std::vector<std::string> frames)
      : mj(sim::loadModel(file)),
        robot(sim::buildRobotModel(mj.get(), sim::RobotModelOptions{std::move(frames)})),
        x(robot.nx()),
        u(robot.nu()) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(-0.2, 0.2);
    for (int i = 0; i < x.size(); ++i)
      x[i] = uni(rng);
    for (int i = 0; i < u.size(); ++i)
      u[i] = 5.0 * uni(rng);
  }
};

// robot:0 the manipulator, robot:1 the base
Ballbot& ballbot(const benchmark::State& state) {
  static Ballbot manipulator(sim::planningModelPath(), {"grasp"});
  static Ballbot base(sim::modelsDirectory() + "/planning/ballbot_base.xml", {});
  return state.range(0) == 0 ? manipulator : base;
}

void forwardDynamics(benchmark::State& state) {
  Ballbot& b = ballbot(state);
  model::RobotData data(b.robot);
  const int nv = b.robot.nv();
  for (auto _ : state) {
    model::forwardDynamics(b.robot, data, b.x.head(nv), b.x.tail(nv), b.u);
    benchmark::DoNotOptimize(data.qdd.data());
  }
}
BENCHMARK(forwardDynamics)->ArgName("robot")->DenseRange(0, 1);

void forwardDynamicsDerivatives(benchmark::State& state) {
  Ballbot& b = ballbot(state);
  model::RobotData data(b.robot);
  Eigen::MatrixXd a(b.robot.nx(), b.robot.nx()), bm(b.robot.nx(), b.robot.nu());
  for (auto _ : state) {
    model::stateSpaceJacobians(b.robot, data, b.x, b.u, a, bm);
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(forwardDynamicsDerivatives)->ArgName("robot")->DenseRange(0, 1);

// The manipulator's forward dynamics with the robot-environment model of eq. 8 at the grasp
// (`--problem ballbot-environment`'s load: 2 kg, 13 N s/m, -2 N along world x), and its
// derivatives (A, B): the articulated-body pass with the environment as a load on the grasp's
// body; the derivatives also form Mt = M + J^T Lambda J for their solve.
model::EnvironmentParameters benchEnvironment(const model::RobotModel& robot) {
  model::EnvironmentParameters e;
  e.frame = robot.frameIndex("grasp");
  e.mass = 2.0;
  e.damping = 13.0;
  e.static_force = -2.0;
  e.direction = Eigen::Vector3d::UnitX();
  return e;
}

void environmentForwardDynamics(benchmark::State& state) {
  Ballbot& b = ballbot(state);
  model::RobotData data(b.robot);
  const model::EnvironmentParameters e = benchEnvironment(b.robot);
  const int nv = b.robot.nv();
  for (auto _ : state) {
    model::environmentForwardDynamics(b.robot, data, e, b.x.head(nv), b.x.tail(nv), b.u);
    benchmark::DoNotOptimize(data.qdd.data());
  }
}
BENCHMARK(environmentForwardDynamics)->ArgName("robot")->Arg(0);

void environmentForwardDynamicsDerivatives(benchmark::State& state) {
  Ballbot& b = ballbot(state);
  model::RobotData data(b.robot);
  const model::EnvironmentParameters e = benchEnvironment(b.robot);
  const int nv = b.robot.nv();
  Eigen::MatrixXd a(b.robot.nx(), b.robot.nx()), bm(b.robot.nx(), b.robot.nu());
  for (auto _ : state) {
    model::environmentForwardDynamicsDerivatives(b.robot, data, e, b.x.head(nv), b.x.tail(nv), b.u);
    model::assembleStateSpaceJacobians(data, a, bm);
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(environmentForwardDynamicsDerivatives)->ArgName("robot")->Arg(0);

// One interval of 0.03 s with range(2) RK4 substeps; range(1) the solver::Linearization.
void intervalModel(benchmark::State& state) {
  Ballbot& b = ballbot(state);
  const ocp::RobotDynamics f(b.robot);
  auto data = f.createData();
  solver::IntervalWorkspace w(f.nx(), f.nu());
  Eigen::MatrixXd ad(f.nx(), f.nx()), bd(f.nx(), f.nu());
  const auto method = static_cast<solver::Linearization>(state.range(1));
  const int substeps = static_cast<int>(state.range(2));
  double stiffness = 0.0;
  for (auto _ : state) {
    solver::linearizeInterval(f, *data, method, 0.0, b.x, b.u, 0.03, substeps, w, nullptr, ad, bd,
                              &stiffness, 2.0 / 0.03);
    benchmark::DoNotOptimize(ad.data());
  }
}
BENCHMARK(intervalModel)
    ->ArgNames({"robot", "method", "substeps"})
    ->ArgsProduct({{0, 1},
                   {static_cast<int>(solver::Linearization::kExactRk4),
                    static_cast<int>(solver::Linearization::kNodeRk4),
                    static_cast<int>(solver::Linearization::kMidpointRk4)},
                   {1, 2}});

// The RK4 Jacobians of one 0.02 s substep's linear system with the stiffness bound of the
// midpoint model (its part besides the dynamics derivative): range(1) = 0 stops the bound at
// A^2, 1 goes on to A^8.
void midpointSubstepJacobians(benchmark::State& state) {
  Ballbot& b = ballbot(state);
  const ocp::RobotDynamics f(b.robot);
  auto data = f.createData();
  solver::IntervalWorkspace w(f.nx(), f.nu());
  Eigen::VectorXd xdot(f.nx());
  Eigen::MatrixXd a(f.nx(), f.nx()), bm(f.nx(), f.nu()), ad(f.nx(), f.nx()), bd(f.nx(), f.nu());
  f.linearize(*data, 0.0, b.x, b.u, xdot, a, bm);
  const double enough = state.range(1) == 0 ? 1e300 : 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver::rk4JacobiansOfLinearWithBound(a, bm, 0.02, w, enough, ad, bd));
    benchmark::DoNotOptimize(ad.data());
  }
}
BENCHMARK(midpointSubstepJacobians)
    ->ArgNames({"robot", "bound_to_a8"})
    ->ArgsProduct({{0, 1}, {0, 1}});

void runningQuadratic(benchmark::State& state) {
  Ballbot& b = ballbot(state);
  const auto problem = ocp::makeRobotProblem(b.robot, ocp::defaultRobotProblemSettings(b.robot));
  ocp::ProblemData data = ocp::createProblemData(problem);
  ocp::Reference ref(b.robot.nx(), b.robot.nu());
  ref.setConstant(Eigen::VectorXd::Zero(b.robot.nx()), Eigen::VectorXd::Zero(b.robot.nu()));
  ocp::QuadraticApproximation q(b.robot.nx(), b.robot.nu());
  for (auto _ : state) {
    ocp::runningQuadratic(problem, data, ref, 0.0, b.x, b.u, 0.03, q);
    benchmark::DoNotOptimize(q.dxx.data());
  }
}
BENCHMARK(runningQuadratic)->ArgName("robot")->DenseRange(0, 1);

// The backward pass over 40 intervals of the shipped sizes, at the interval models and cost
// quadratization of one random state.
void riccatiBackward(benchmark::State& state) {
  Ballbot& b = ballbot(state);
  const int nx = b.robot.nx(), nu = b.robot.nu(), n = 40;
  const ocp::RobotDynamics f(b.robot);
  auto data = f.createData();
  solver::IntervalWorkspace w(nx, nu);
  const auto problem = ocp::makeRobotProblem(b.robot, ocp::defaultRobotProblemSettings(b.robot));
  ocp::ProblemData pdata = ocp::createProblemData(problem);
  ocp::Reference ref(nx, nu);
  ref.setConstant(Eigen::VectorXd::Zero(nx), Eigen::VectorXd::Zero(nu));
  std::vector<Eigen::MatrixXd> a(n, Eigen::MatrixXd(nx, nx)), bm(n, Eigen::MatrixXd(nx, nu));
  std::vector<ocp::QuadraticApproximation> q(n, ocp::QuadraticApproximation(nx, nu));
  ocp::QuadraticApproximation qf(nx, nu);
  for (int k = 0; k < n; ++k) {
    solver::linearizeInterval(f, *data, solver::Linearization::kExactRk4, 0.0, b.x, b.u, 0.0375, 1,
                              w, nullptr, a[k], bm[k]);
    ocp::runningQuadratic(problem, pdata, ref, 0.0, b.x, b.u, 0.0375, q[k]);
  }
  ocp::terminalQuadratic(problem, pdata, ref, 0.0, b.x, qf);
  solver::RiccatiRecursion riccati(nx, nu);
  std::vector<Eigen::VectorXd> l(n, Eigen::VectorXd(nu));
  std::vector<Eigen::MatrixXd> k(n, Eigen::MatrixXd(nu, nx));
  const solver::Regularization reg{1e-8, 1e8, 10.0};
  for (auto _ : state) {
    double mu = 1e-6, expected = 0.0;
    riccati.backward(a, bm, q, qf, nullptr, reg, mu, l, k, expected);
    benchmark::DoNotOptimize(k[0].data());
  }
}
BENCHMARK(riccatiBackward)->ArgName("robot")->DenseRange(0, 1);

}  // namespace

BENCHMARK_MAIN();
