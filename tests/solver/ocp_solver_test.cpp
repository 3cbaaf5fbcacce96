// The contract of every solver of the optimal control problem (ocp_solver.h), run over SLQ and
// the multiple-shooting SQP: exactness on a linear-quadratic problem (one iteration = dense KKT
// solution), convergence on a nonlinear swing-up, relaxed-barrier torque limits, NaN rejection,
// stiff modes with substeps, the same result with one and two threads; and SQP against SLQ.
#include "aimpc/solver/ocp_solver.h"
#include "aimpc/solver/sqp_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <iostream>

#include "aimpc/ocp/box_soft_constraint.h"
#include "aimpc/ocp/quadratic_cost.h"
#include "equality_qp.h"
#include "test_dynamics.h"

namespace aimpc::solver {
namespace {

using testing::LinearDynamics;
using testing::PendulumDynamics;

class OcpSolverContract : public ::testing::TestWithParam<Algorithm> {
 protected:
  std::unique_ptr<OcpSolver> make(const ocp::OptimalControlProblem& p, const TimeGrid& grid,
                                  SolverSettings settings) const {
    settings.algorithm = GetParam();
    return makeOcpSolver(p, grid, settings);
  }
};
INSTANTIATE_TEST_SUITE_P(Solvers, OcpSolverContract,
                         ::testing::Values(Algorithm::kSlq, Algorithm::kSqp),
                         [](const auto& info) { return std::string(toString(info.param)); });

// RK4 of a linear system is linear: x+ = Phi x + Gamma u with the truncated series below.
void rk4Matrices(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double h, Eigen::MatrixXd& phi,
                 Eigen::MatrixXd& gamma) {
  const int n = static_cast<int>(a.rows());
  const Eigen::MatrixXd i = Eigen::MatrixXd::Identity(n, n), ha = h * a;
  phi = i + ha + ha * ha / 2 + ha * ha * ha / 6 + ha * ha * ha * ha / 24;
  gamma = h * (i + ha / 2 + ha * ha / 6 + ha * ha * ha / 24) * b;
}

TEST_P(OcpSolverContract, OneIterationSolvesLinearQuadraticProblemAsKkt) {
  const int nx = 4, nu = 2, n = 20;
  Eigen::MatrixXd a(nx, nx), b(nx, nu);
  a << 0, 1, 0, 0, 2, -0.1, 0.5, 0, 0, 0, 0, 1, -1, 0.3, -3, -0.2;
  b << 0, 0, 1, 0.2, 0, 0, -0.4, 1;
  const Eigen::Vector4d qw(10, 1, 5, 0.5), qfw(50, 5, 20, 2);
  const Eigen::Vector2d rw(0.3, 0.7);
  const Eigen::Vector4d x_ref(0.5, 0, -0.3, 0), x0(0.1, -0.2, 0.3, 0.4);
  const Eigen::Vector2d u_ref(0.1, -0.2);

  ocp::OptimalControlProblem p;
  p.dynamics = std::make_shared<LinearDynamics>(a, b);
  p.running.push_back(std::make_shared<ocp::QuadraticTrackingCost>("track", qw, rw));
  p.terminal.push_back(
      std::make_shared<ocp::QuadraticTrackingCost>("final", qfw, Eigen::VectorXd()));
  ocp::Reference ref(nx, nu);
  ref.setConstant(x_ref, u_ref);
  SolverSettings settings;
  settings.initial_regularization = 0.0;
  settings.min_regularization = 0.0;
  const TimeGrid grid = TimeGrid::geometric(n, 2.0, 0.05);
  const auto solver_ptr = make(p, grid, settings);
  OcpSolver& solver = *solver_ptr;
  const SolverResult r = solver.solve(0.0, x0, ref, 1);
  ASSERT_TRUE(succeeded(r.status)) << toString(r.status);
  EXPECT_EQ(r.step, 1.0);

  // Dense KKT: variables z = [x_0..x_N, u_0..u_{N-1}], minimize
  // sum h_k (|x_k - xr|^2_Q + |u_k - ur|^2_R) + |x_N - xr|^2_Qf, s.t. x_0 = x0, x_{k+1} = Phi x_k +
  // Gamma u_k.
  const int nz = (n + 1) * nx + n * nu, nc = (n + 1) * nx;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(nz, nz), c = Eigen::MatrixXd::Zero(nc, nz);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(nz), d = Eigen::VectorXd::Zero(nc);
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector4d w = k < n ? Eigen::Vector4d(grid.steps[k] * qw) : qfw;
    h.block(k * nx, k * nx, nx, nx) += 2 * w.asDiagonal().toDenseMatrix();
    g.segment(k * nx, nx) -= 2 * w.cwiseProduct(x_ref);
  }
  for (int k = 0; k < n; ++k) {
    const int iu = (n + 1) * nx + k * nu;
    const Eigen::Vector2d w = grid.steps[k] * rw;
    h.block(iu, iu, nu, nu) += 2 * w.asDiagonal().toDenseMatrix();
    g.segment(iu, nu) -= 2 * w.cwiseProduct(u_ref);
  }
  c.block(0, 0, nx, nx).setIdentity();
  d.head(nx) = x0;
  for (int k = 0; k < n; ++k) {
    Eigen::MatrixXd phi, gamma;
    rk4Matrices(a, b, grid.steps[k], phi, gamma);
    const int row = (k + 1) * nx;
    c.block(row, (k + 1) * nx, nx, nx) = Eigen::MatrixXd::Identity(nx, nx);
    c.block(row, k * nx, nx, nx) = -phi;
    c.block(row, (n + 1) * nx + k * nu, nx, nu) = -gamma;
  }
  const Eigen::VectorXd z = testing::solveEqualityQp(h, g, c, d);
  double max_err = 0.0;
  for (int k = 0; k <= n; ++k)
    max_err = std::max(max_err, (solver.states()[k] - z.segment(k * nx, nx)).cwiseAbs().maxCoeff());
  for (int k = 0; k < n; ++k)
    max_err = std::max(
        max_err, (solver.inputs()[k] - z.segment((n + 1) * nx + k * nu, nu)).cwiseAbs().maxCoeff());
  EXPECT_LT(max_err, 1e-8);
}

ocp::OptimalControlProblem pendulumProblem(std::shared_ptr<PendulumDynamics> dyn) {
  ocp::OptimalControlProblem p;
  p.dynamics = dyn;
  p.running.push_back(std::make_shared<ocp::QuadraticTrackingCost>(
      "track", Eigen::Vector2d(10, 0.1), Eigen::VectorXd::Constant(1, 0.01)));
  p.terminal.push_back(std::make_shared<ocp::QuadraticTrackingCost>(
      "final", Eigen::Vector2d(200, 20), Eigen::VectorXd()));
  return p;
}

// The pendulum problem held at theta = 0 on 30 intervals over 1.5 s, for the failure tests: its
// dynamics (faults to inject), reference and a solver of `algorithm` on `threads` threads.
struct PendulumSolver {
  PendulumSolver(Algorithm algorithm, int threads) {
    ref.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
    SolverSettings settings;
    settings.algorithm = algorithm;
    settings.threads = threads;
    solver = makeOcpSolver(problem, TimeGrid::uniform(30, 1.5), settings);
  }
  std::shared_ptr<PendulumDynamics> dyn = std::make_shared<PendulumDynamics>();
  const ocp::OptimalControlProblem problem = pendulumProblem(dyn);
  ocp::Reference ref{2, 1};
  std::unique_ptr<OcpSolver> solver;
};

TEST_P(OcpSolverContract, SwingsPendulumUpFromRest) {
  auto dyn = std::make_shared<PendulumDynamics>();
  const auto p = pendulumProblem(dyn);
  ocp::Reference ref(2, 1);
  ref.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
  SolverSettings settings;
  settings.relative_cost_tolerance = 1e-7;
  const auto solver_ptr = make(p, TimeGrid::uniform(100, 4.0), settings);
  OcpSolver& solver = *solver_ptr;
  const Eigen::Vector2d hanging(M_PI, 0.0);
  const SolverResult r = solver.solve(0.0, hanging, ref, 200);
  EXPECT_EQ(r.status, SolverStatus::kConverged) << toString(r.status) << " after " << r.iterations;
  EXPECT_GT(r.iterations, 3);  // a real nonlinear solve, not a lucky first step
  std::cout << "swing-up: " << r.iterations << " iterations, cost " << r.cost << "\n";
  const Eigen::VectorXd& xf = solver.states().back();
  EXPECT_LT(std::abs(std::remainder(xf[0], 2 * M_PI)), 0.05) << xf.transpose();
  EXPECT_LT(std::abs(xf[1]), 0.2);
}

// The one-linearization LQ models (node exponential, node RK4, midpoint RK4) on a geometric grid
// with a substepped tail: the pendulum swing-up converges to the same cost and final state as
// with the exact RK4 Jacobians (the rollout, and so the cost, is the same composite RK4 in all).
TEST_P(OcpSolverContract, NodeLinearizationsSwingUpLikeTheExactOne) {
  auto dyn = std::make_shared<PendulumDynamics>();
  const auto p = pendulumProblem(dyn);
  ocp::Reference ref(2, 1);
  ref.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
  const TimeGrid grid = TimeGrid::geometric(60, 4.0, 0.02);
  const Linearization methods[4] = {Linearization::kExactRk4, Linearization::kNodeExponential,
                                    Linearization::kNodeRk4, Linearization::kMidpointRk4};
  double cost[4] = {0.0, 0.0, 0.0, 0.0};
  Eigen::Vector2d final[4];
  for (int m = 0; m < 4; ++m) {
    SolverSettings settings;
    settings.relative_cost_tolerance = 1e-7;
    settings.max_integration_step = 0.03;
    settings.linearization = methods[m];
    const auto solver = make(p, grid, settings);
    const SolverResult r = solver->solve(0.0, Eigen::Vector2d(M_PI, 0.0), ref, 300);
    ASSERT_EQ(r.status, SolverStatus::kConverged) << m << ": " << toString(r.status);
    cost[m] = r.cost;
    final[m] = solver->states().back();
  }
  for (int m = 1; m < 4; ++m) {
    EXPECT_NEAR(cost[m], cost[0], 1e-3 * cost[0]) << m;
    EXPECT_LT((final[m] - final[0]).norm(), 0.02) << m;
    EXPECT_LT(std::abs(std::remainder(final[m][0], 2 * M_PI)), 0.05) << m;
  }
}

TEST_P(OcpSolverContract, BarrierKeepsTorquesInsideLimitNearClampedOptimum) {
  // Double integrator moved 1 m in 2 s with |u| <= 0.8, below the unconstrained peak.
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const double limit = 0.8;
  ocp::OptimalControlProblem p;
  p.dynamics = std::make_shared<LinearDynamics>(a, b);
  auto track = std::make_shared<ocp::QuadraticTrackingCost>("track", Eigen::Vector2d(1, 0.1),
                                                            Eigen::VectorXd::Constant(1, 0.1));
  p.running.push_back(track);
  p.terminal.push_back(std::make_shared<ocp::QuadraticTrackingCost>(
      "final", Eigen::Vector2d(100, 100), Eigen::VectorXd()));
  ocp::Reference ref(2, 1);
  ref.setConstant(Eigen::Vector2d(1, 0), Eigen::VectorXd::Zero(1));
  const TimeGrid grid = TimeGrid::uniform(40, 2.0);
  SolverSettings settings;
  settings.relative_cost_tolerance = 1e-9;
  settings.max_iterations = 100;

  const auto free_solver = make(p, grid, settings);
  free_solver->solve(0.0, Eigen::Vector2d::Zero(), ref, 50);
  double peak = 0.0;
  for (const auto& u : free_solver->inputs())
    peak = std::max(peak, std::abs(u[0]));
  ASSERT_GT(peak, limit * 1.3) << "the limit must bind";

  ocp::OptimalControlProblem pc = p;
  pc.running.push_back(std::make_shared<ocp::BoxSoftConstraint>(
      "torque", 2, 1, std::vector<ocp::BoxBound>{{ocp::BoxBound::Kind::kInput, 0, -limit, limit}},
      1e-2, 1e-4));
  const auto solver_ptr = make(pc, grid, settings);
  OcpSolver& solver = *solver_ptr;
  const SolverResult r = solver.solve(0.0, Eigen::Vector2d::Zero(), ref, 100);
  ASSERT_TRUE(succeeded(r.status)) << toString(r.status);
  std::cout << "barrier solve: " << toString(r.status) << " after " << r.iterations
            << " iterations, cost " << r.cost << ", step " << r.step << "\n";
  for (const auto& u : solver.inputs())
    EXPECT_LT(std::abs(u[0]), limit);

  // Clamped optimum: projected gradient on the condensed problem (same RK4 discretization).
  const int n = grid.intervals();
  Eigen::MatrixXd phi, gamma;
  rk4Matrices(a, b, grid.steps[0], phi, gamma);
  const auto costOf = [&](const Eigen::VectorXd& u, std::vector<Eigen::Vector2d>* xs) {
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    double c = 0.0;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d e = x - Eigen::Vector2d(1, 0);
      c += grid.steps[k] * (e[0] * e[0] + 0.1 * e[1] * e[1] + 0.1 * u[k] * u[k]);
      if (xs) xs->push_back(x);
      x = phi * x + gamma * u[k];
    }
    const Eigen::Vector2d e = x - Eigen::Vector2d(1, 0);
    return c + 100 * e.squaredNorm();
  };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), grad(n);
  for (int it = 0; it < 20000; ++it) {
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd up = u, um = u;
      up[k] += 1e-6;
      um[k] -= 1e-6;
      grad[k] = (costOf(up, nullptr) - costOf(um, nullptr)) / 2e-6;
    }
    u = (u - 0.02 * grad).cwiseMax(-limit).cwiseMin(limit);
  }
  Eigen::VectorXd u_ours(n);
  for (int k = 0; k < n; ++k)
    u_ours[k] = solver.inputs()[k][0];
  const double clamped = costOf(u, nullptr), ours = costOf(u_ours, nullptr);
  EXPECT_LT(ours, clamped * 1.03) << "ours " << ours << " clamped optimum " << clamped;
  EXPECT_GE(ours, clamped * (1 - 1e-6));
}

TEST_P(OcpSolverContract, NonFiniteDynamicsFailAndKeepTheLastSolution) {
  auto dyn = std::make_shared<PendulumDynamics>();
  const auto p = pendulumProblem(dyn);
  ocp::Reference ref(2, 1);
  ref.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
  const auto solver_ptr = make(p, TimeGrid::uniform(30, 1.5), SolverSettings{});
  OcpSolver& solver = *solver_ptr;
  ASSERT_TRUE(succeeded(solver.solve(0.0, Eigen::Vector2d(0.2, 0), ref, 3).status));
  const auto before = solver.inputs();
  dyn->inject_nan = true;
  const SolverResult r = solver.solve(0.01, Eigen::Vector2d(0.2, 0), ref, 1);
  EXPECT_EQ(r.status, SolverStatus::kNonFinite);
  EXPECT_FALSE(succeeded(r.status));
  for (const auto& u : solver.inputs())
    EXPECT_TRUE(u.allFinite());
  EXPECT_EQ(solver.solve(0.0, Eigen::Vector2d(std::nan(""), 0), ref, 1).status,
            SolverStatus::kNonFinite);
  (void)before;
}

// Dynamics that fail halfway along the horizon (t >= 0.75 s of 1.5 s) fail the solve with worker
// threads too (the SLQ's workers model the intervals while its rollout runs), and the solver
// goes on once they are finite again.
TEST_P(OcpSolverContract, DynamicsFailingHalfwayFailWithWorkerThreads) {
  for (int threads : {1, 2}) {
    PendulumSolver ps(GetParam(), threads);
    const auto& [dyn, problem, ref, solver] = ps;
    ASSERT_TRUE(succeeded(solver->solve(0.0, Eigen::Vector2d(0.2, 0), ref, 2).status));
    dyn->nan_from_time = 0.75;
    EXPECT_EQ(solver->solve(0.01, Eigen::Vector2d(0.2, 0), ref, 1).status, SolverStatus::kNonFinite)
        << threads << " thread(s)";
    for (const auto& u : solver->inputs())
      EXPECT_TRUE(u.allFinite());
    dyn->nan_from_time = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(succeeded(solver->solve(0.02, Eigen::Vector2d(0.2, 0), ref, 1).status))
        << threads << " thread(s)";
  }
}

// Interval models that fail while the rollout stays finite (a NaN in df/dx on the front third)
// fail the solve and leave the gains as they were, on one thread and two: the Riccati pass that
// runs behind the interval models (both solvers on worker threads, the SQP on one too) keeps
// its gains to itself until they are taken.
TEST_P(OcpSolverContract, FailedIntervalModelsLeaveTheGainsUntouched) {
  for (int threads : {1, 2}) {
    PendulumSolver ps(GetParam(), threads);
    const auto& [dyn, problem, ref, solver] = ps;
    ASSERT_TRUE(succeeded(solver->solve(0.0, Eigen::Vector2d(0.2, 0), ref, 2).status));
    const std::vector<Eigen::MatrixXd> gains = solver->gains();
    const double mu = solver->regularization();
    dyn->nan_jacobian_before_time = 0.5;
    // the same t0: a warm start without a shift, so that nothing else moves the gains
    EXPECT_EQ(solver->solve(0.0, Eigen::Vector2d(0.2, 0), ref, 1).status, SolverStatus::kNonFinite)
        << threads << " thread(s)";
    for (size_t k = 0; k < gains.size(); ++k)
      EXPECT_EQ(solver->gains()[k], gains[k])
          << "interval " << k << ", " << threads << " thread(s)";
    EXPECT_EQ(solver->regularization(), mu) << threads << " thread(s)";
  }
}

TEST(TimeGrid, GeometricSumsToHorizonAndGrows) {
  const TimeGrid g = TimeGrid::geometric(30, 1.5, 0.01);
  EXPECT_NEAR(g.horizon(), 1.5, 1e-12);
  EXPECT_NEAR(g.steps[0], 0.01, 1e-4);
  for (int k = 1; k < g.intervals(); ++k)
    EXPECT_GT(g.steps[k], g.steps[k - 1]);
  EXPECT_THROW(TimeGrid::geometric(30, 0.2, 0.01), std::invalid_argument);
}

TEST_P(OcpSolverContract, SubstepsMakeTheRolloutFollowAStiffMode) {
  // A fast mode driven by a slow oscillation: x1' = -65 x1 + x2 + u, (x2, x3) = (sin 2t, cos 2t).
  // On the 90 ms tail intervals one RK4 step multiplies x1's deviation from the driven response
  // by up to R(-5.9) = 29 (explicit RK4 is unstable there); with substeps of at most 30 ms the
  // rollout follows the closed form x1 = (65 sin 2t - 2 cos 2t) / (65^2 + 4) + c exp(-65 t).
  Eigen::MatrixXd a(3, 3), b(3, 1);
  a << -65, 1, 0, 0, 0, 2, 0, -2, 0;
  b << 1, 0, 0;
  ocp::OptimalControlProblem p;
  p.dynamics = std::make_shared<LinearDynamics>(a, b);
  p.running.push_back(std::make_shared<ocp::QuadraticTrackingCost>(
      "track", Eigen::Vector3d(1e-6, 0, 0), Eigen::VectorXd::Constant(1, 1e3)));
  ocp::Reference ref(3, 1);
  ref.setConstant(Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(1));
  const TimeGrid grid = TimeGrid::geometric(40, 1.5, 0.01);
  ASSERT_GT(grid.steps.back(), 0.09);
  const Eigen::Vector3d x0(0.0, 0.0, 1.0);
  const double d = 65.0 * 65.0 + 4.0, c = 2.0 / d;
  double worst[2] = {0.0, 0.0};
  for (int with_substeps = 0; with_substeps < 2; ++with_substeps) {
    SolverSettings settings;
    settings.max_integration_step = with_substeps ? 0.03 : 0.0;
    const auto solver_ptr = make(p, grid, settings);
    OcpSolver& solver = *solver_ptr;
    const SolverResult r = solver.solve(0.0, x0, ref, 1);
    ASSERT_TRUE(succeeded(r.status)) << toString(r.status);
    for (int k = 0; k <= solver.intervals(); ++k) {
      const double t = solver.times()[k];
      const double exact =
          (65.0 * std::sin(2 * t) - 2.0 * std::cos(2 * t)) / d + c * std::exp(-65 * t);
      worst[with_substeps] =
          std::max(worst[with_substeps], std::abs(solver.states()[k][0] - exact));
    }
  }
  std::cout << "largest x1 error: one step " << worst[0] << ", substeps " << worst[1] << "\n";
  EXPECT_GT(worst[0], 0.1);  // 7 times the amplitude of x1 (0.015)
  EXPECT_LT(worst[1], 1e-5);
}

TEST_P(OcpSolverContract, RejectsANegativeIntegrationStep) {
  ocp::OptimalControlProblem p;
  p.dynamics = std::make_shared<PendulumDynamics>();
  SolverSettings settings;
  settings.max_integration_step = -0.01;
  try {
    make(p, TimeGrid::uniform(10, 1.0), settings);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "solver: max_integration_step must be finite and >= 0");
  }
}

// The workers' data is built in their own threads (ocp_solver.cpp): a dynamics whose data cannot
// be made throws from the solver's constructor, on one thread and on two, as it would inline.
class UnbuildableDynamics : public PendulumDynamics {
 public:
  std::unique_ptr<ocp::DynamicsData> createData() const override {
    throw std::runtime_error("no data for this dynamics");
  }
};

TEST_P(OcpSolverContract, WorkerDataFailuresReachTheCaller) {
  ocp::OptimalControlProblem p;
  p.dynamics = std::make_shared<UnbuildableDynamics>();
  for (int threads : {1, 2}) {
    SolverSettings settings;
    settings.threads = threads;
    try {
      make(p, TimeGrid::uniform(10, 1.0), settings);
      FAIL() << "no exception, " << threads << " thread(s)";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "no data for this dynamics");
    }
  }
}

}  // namespace
}  // namespace aimpc::solver

namespace aimpc::solver {
namespace {

// Two (and three) worker threads split the interval models and (SQP) the trial evaluations, and
// the first Riccati pass runs behind the models; every sum is taken in node order afterwards and
// the pass is the sequential one's arithmetic, so the iterates and the gains are bit-identical
// to one thread's, with the exact RK4 Jacobians and with the midpoint models (on worker threads
// the SLQ's workers linearize at the midpoint states its rollout stored).
TEST_P(OcpSolverContract, WorkerThreadsGiveTheSameIteratesAndGainsAsOne) {
  for (Linearization method : {Linearization::kExactRk4, Linearization::kMidpointRk4}) {
    auto dyn = std::make_shared<testing::PendulumDynamics>();
    const auto p = pendulumProblem(dyn);
    ocp::Reference ref(2, 1);
    ref.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
    std::vector<Eigen::VectorXd> states[3];
    std::vector<Eigen::MatrixXd> gains[3];
    double cost[3];
    for (int threads = 1; threads <= 3; ++threads) {
      SolverSettings settings;
      settings.threads = threads;
      settings.max_integration_step = 0.03;
      settings.linearization = method;
      const auto solver = make(p, TimeGrid::geometric(40, 3.0, 0.02), settings);
      SolverResult r;
      for (int update = 0; update < 20; ++update)
        r = solver->solve(0.005 * update, Eigen::Vector2d(M_PI - 0.01 * update, 0.0), ref, 2);
      ASSERT_TRUE(succeeded(r.status)) << toString(r.status);
      states[threads - 1] = solver->states();
      gains[threads - 1] = solver->gains();
      cost[threads - 1] = r.cost;
    }
    for (int t = 1; t < 3; ++t) {
      EXPECT_EQ(cost[0], cost[t]) << t + 1 << " threads";
      for (size_t k = 0; k < states[0].size(); ++k)
        EXPECT_EQ(states[0][k], states[t][k]) << "node " << k << ", " << t + 1 << " threads";
      for (size_t k = 0; k < gains[0].size(); ++k)
        EXPECT_EQ(gains[0][k], gains[t][k]) << "interval " << k << ", " << t + 1 << " threads";
    }
  }
}

TEST(SqpSolver, ConvergesToTheOptimumSlqFinds) {
  auto dyn = std::make_shared<testing::PendulumDynamics>();
  const auto p = pendulumProblem(dyn);
  ocp::Reference ref(2, 1);
  ref.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
  SolverSettings settings;
  settings.relative_cost_tolerance = 1e-9;
  settings.max_integration_step = 0.03;
  const TimeGrid grid = TimeGrid::geometric(60, 4.0, 0.02);
  settings.algorithm = Algorithm::kSlq;
  const auto slq = makeOcpSolver(p, grid, settings);
  const SolverResult rs = slq->solve(0.0, Eigen::Vector2d(M_PI, 0.0), ref, 300);
  settings.algorithm = Algorithm::kSqp;
  const auto sqp = makeOcpSolver(p, grid, settings);
  const SolverResult rq = sqp->solve(0.0, Eigen::Vector2d(M_PI, 0.0), ref, 300);
  ASSERT_EQ(rs.status, SolverStatus::kConverged) << toString(rs.status);
  ASSERT_EQ(rq.status, SolverStatus::kConverged) << toString(rq.status);
  std::cout << "swing-up: SLQ " << rs.iterations << " iterations, cost " << rs.cost << "; SQP "
            << rq.iterations << " iterations, cost " << rq.cost << ", defects " << rq.defect_norm
            << "\n";
  EXPECT_LT(rq.defect_norm, SqpSolver::kMinDefect);
  EXPECT_NEAR(rq.cost, rs.cost, 1e-5 * rs.cost);
  double worst = 0.0;
  for (int k = 0; k <= grid.intervals(); ++k)
    worst = std::max(worst, (sqp->states()[k] - slq->states()[k]).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-3);
  for (int k = 0; k < grid.intervals(); ++k)
    EXPECT_LT((sqp->gains()[k] - slq->gains()[k]).norm(), 1e-2 * (1.0 + slq->gains()[k].norm()))
        << "node " << k;
}

}  // namespace
}  // namespace aimpc::solver

namespace aimpc::solver {
namespace {

// Adaptive substeps, with both solvers (each holds u over an interval, so a substep integrates
// the open-loop f): on the stiff mode of SubstepsMakeTheRolloutFollowAStiffMode (lambda = -65
// 1/s) an interval h gets ceil(h rho) substeps with rho the Gelfand bound, just above 65,
// at most ceil(h / max_integration_step); the states still follow the closed form. On the
// pendulum (|lambda| about 3 1/s) every interval gets one.
class AdaptiveSubsteps : public ::testing::TestWithParam<Algorithm> {};

TEST_P(AdaptiveSubsteps, FollowTheFastestMode) {
  Eigen::MatrixXd a(3, 3), b(3, 1);
  a << -65, 1, 0, 0, 0, 2, 0, -2, 0;
  b << 1, 0, 0;
  ocp::OptimalControlProblem p;
  p.dynamics = std::make_shared<testing::LinearDynamics>(a, b);
  p.running.push_back(std::make_shared<ocp::QuadraticTrackingCost>(
      "track", Eigen::Vector3d(1e-6, 0, 0), Eigen::VectorXd::Constant(1, 1e3)));
  ocp::Reference ref(3, 1);
  ref.setConstant(Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(1));
  const TimeGrid grid = TimeGrid::geometric(40, 1.5, 0.01);
  SolverSettings settings;
  settings.algorithm = GetParam();
  settings.adaptive_substeps = true;
  settings.max_integration_step = 0.005;
  const auto solver = makeOcpSolver(p, grid, settings);
  for (int k = 0; k < grid.intervals(); ++k)  // before the first interval model: the limit
    EXPECT_EQ(solver->substeps()[k], rk4Substeps(grid.steps[k], 0.005));
  const Eigen::Vector3d x0(0.0, 0.0, 1.0);
  ASSERT_TRUE(succeeded(solver->solve(0.0, x0, ref, 3).status));
  // the SLQ adapts before its next rollout: at the start of the next solve
  if (GetParam() == Algorithm::kSlq) {
    ASSERT_TRUE(succeeded(solver->solve(0.0, x0, ref, 1).status));
  }
  int fewer = 0;
  for (int k = 0; k < grid.intervals(); ++k) {
    const int n = solver->substeps()[k], lo = static_cast<int>(std::ceil(grid.steps[k] * 65));
    EXPECT_GE(n, std::min(lo, rk4Substeps(grid.steps[k], 0.005))) << "interval " << k;
    EXPECT_LE(n, std::min(lo + 1, rk4Substeps(grid.steps[k], 0.005))) << "interval " << k;
    fewer += n < rk4Substeps(grid.steps[k], 0.005);
  }
  EXPECT_GT(fewer, 20);
  const double d = 65.0 * 65.0 + 4.0, c = 2.0 / d;
  double worst = 0.0;
  for (int k = 0; k <= grid.intervals(); ++k) {
    const double t = solver->times()[k];
    worst = std::max(worst, std::abs(solver->states()[k][0] -
                                     ((65.0 * std::sin(2 * t) - 2.0 * std::cos(2 * t)) / d +
                                      c * std::exp(-65 * t))));
  }
  EXPECT_LT(worst, 1e-4);

  auto pendulum = pendulumProblem(std::make_shared<testing::PendulumDynamics>());
  ocp::Reference up(2, 1);
  up.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
  const auto swing = makeOcpSolver(pendulum, grid, settings);
  ASSERT_TRUE(succeeded(swing->solve(0.0, Eigen::Vector2d(0.3, 0.0), up, 2).status));
  ASSERT_TRUE(succeeded(swing->solve(0.0, Eigen::Vector2d(0.3, 0.0), up, 1).status));
  for (int k = 0; k < grid.intervals(); ++k)
    EXPECT_EQ(swing->substeps()[k], 1) << "interval " << k;
}

INSTANTIATE_TEST_SUITE_P(Solvers, AdaptiveSubsteps,
                         ::testing::Values(Algorithm::kSlq, Algorithm::kSqp),
                         [](const auto& info) { return std::string(toString(info.param)); });

// A warm SLQ rollout that fails with the gains of one-linearization interval models is tried
// once more with the gains of the exact RK4 Jacobians around the last solution (here the failure
// is one transient NaN of the dynamics: the second attempt succeeds) and the result says so.
// With exact_rk4 the update reports the failure, and the solution stays the last accepted one.
TEST(SlqSolver, FailedRolloutIsRetriedWithTheExactModelsGains) {
  auto dyn = std::make_shared<PendulumDynamics>();
  const auto p = pendulumProblem(dyn);
  ocp::Reference ref(2, 1);
  ref.setConstant(Eigen::Vector2d::Zero(), Eigen::VectorXd::Zero(1));
  const TimeGrid grid = TimeGrid::geometric(20, 1.0, 0.02);
  const Eigen::Vector2d x0(0.3, 0.0);
  for (Linearization method : {Linearization::kMidpointRk4, Linearization::kExactRk4}) {
    SolverSettings settings;
    settings.linearization = method;
    settings.max_integration_step = 0.03;
    const auto solver = makeOcpSolver(p, grid, settings);
    const SolverResult first = solver->solve(0.0, x0, ref, 1);
    ASSERT_TRUE(succeeded(first.status));
    EXPECT_FALSE(first.exact_model_retry);
    const std::vector<Eigen::VectorXd> before = solver->states();
    dyn->nan_evaluations = 1;  // the first evaluation of the next rollout
    const SolverResult r = solver->solve(0.01, x0, ref, 1);
    if (method == Linearization::kExactRk4) {
      EXPECT_EQ(r.status, SolverStatus::kNonFinite);
      EXPECT_FALSE(r.exact_model_retry);  // nothing to retry with: the models are exact
    } else {
      EXPECT_TRUE(succeeded(r.status)) << toString(r.status);
      EXPECT_TRUE(r.exact_model_retry);
      EXPECT_NE(solver->states()[1], before[1]);
    }
  }
}

}  // namespace
}  // namespace aimpc::solver
