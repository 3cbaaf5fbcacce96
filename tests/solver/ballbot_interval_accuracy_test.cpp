// The accuracy of the shipped integration on the ballbot (planning model, 16 states): at seeded
// random states the Gelfand stiffness bound lies above the spectral radius of df/dx and within a
// factor 2 of it, and the tail interval of the shipped grid (63 ms) integrated with the substeps
// the adaptive rule gives (ceil(h rho), solver/ocp_solver.h; one here) stays close to a
// 512-substep reference in its end state and its exact RK4 Jacobians; twice the substeps (the
// fixed 30 ms of max_integration_step) are fourth-order better. The states (tilts and arm angles
// to 0.1 rad, velocities to 0.5 rad/s, 10 % of the torque limits without gravity compensation)
// accelerate harder than the plan's near-equilibrium ones: the errors are upper figures.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "aimpc/ocp/robot_dynamics.h"
#include "aimpc/solver/interval_model.h"
#include "ballbot_fixture.h"

namespace aimpc::solver {
namespace {

TEST(BallbotInterval, AdaptiveSubstepsKeepTheTailIntervalAccurate) {
  testing::PlanningModel pm;
  const ocp::RobotDynamics f(pm.robot);
  auto data = f.createData();
  const int nx = f.nx(), nu = f.nu();
  IntervalWorkspace w(nx, nu);
  testing::RandomState rs(21);
  const double h = 0.0628;  // the last interval of config/mpc.yaml's grid
  double worst_state[2] = {0.0, 0.0}, worst_jacobian[2] = {0.0, 0.0};
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd x(nx);
    x << 0.25 * rs.q(pm.robot), 0.25 * rs.v(pm.robot);
    const Eigen::VectorXd u = 0.1 * rs.u(pm.robot);
    Eigen::VectorXd xdot(nx);
    Eigen::MatrixXd a(nx, nx), b(nx, nu);
    ASSERT_TRUE(f.linearize(*data, 0.0, x, u, xdot, a, b));
    const double radius = a.eigenvalues().cwiseAbs().maxCoeff();
    const double rho = spectralRadiusBound(a, w);
    EXPECT_GE(rho, radius) << s;
    EXPECT_LT(rho, 2.0 * radius) << s;
    const int n = substepsForStiffness(rho, h, 512);
    EXPECT_EQ(n, 1) << s;  // the ballbot's modes are slow: about 12 1/s here
    Eigen::VectorXd end(nx), ref_end(nx);
    Eigen::MatrixXd ad(nx, nx), bd(nx, nu), ref_ad(nx, nx), ref_bd(nx, nu);
    ASSERT_TRUE(linearizeInterval(f, *data, Linearization::kExactRk4, 0.0, x, u, h, 512, w,
                                  &ref_end, ref_ad, ref_bd));
    for (int i = 0; i < 2; ++i) {
      ASSERT_TRUE(linearizeInterval(f, *data, Linearization::kExactRk4, 0.0, x, u, h, n << i, w,
                                    &end, ad, bd));
      worst_state[i] = std::max(worst_state[i], (end - ref_end).norm() / (ref_end - x).norm());
      worst_jacobian[i] = std::max(worst_jacobian[i], (ad - ref_ad).norm() / ref_ad.norm());
    }
  }
  EXPECT_LT(worst_state[0], 1e-2);                  // 5.1e-3 on these states
  EXPECT_LT(worst_jacobian[0], 2e-2);               // 9.5e-3
  EXPECT_GT(worst_state[0], 8.0 * worst_state[1]);  // RK4: 16 times per halving
  EXPECT_GT(worst_jacobian[0], 8.0 * worst_jacobian[1]);
  std::printf("worst relative error, %s: end state %.1e / %.1e, Jacobian %.1e / %.1e\n",
              "adaptive / twice the substeps", worst_state[0], worst_state[1], worst_jacobian[0],
              worst_jacobian[1]);
}

// The one-derivative interval models against the exact RK4 Jacobians of the same interval, at
// the same (hard-accelerating: |A| up to 800 1/s, rho about 11.5 1/s) states: on the first and
// the last interval of the shipped grid (20 and 63 ms, one substep) the midpoint linearization
// is several times closer than the start node's in ad, closer in bd, and gives the same end
// state; its error grows as h^3 (2.1e-2 to 2.6e-1 in ad). On a 500 ms interval these states
// are stiff for one linearization (rho h > kMidpointStiffness) and kMidpointRk4 takes the exact
// Jacobians.
TEST(BallbotInterval, MidpointLinearizationIsCloserThanTheStartNodes) {
  testing::PlanningModel pm;
  const ocp::RobotDynamics f(pm.robot);
  auto data = f.createData();
  const int nx = f.nx(), nu = f.nu();
  IntervalWorkspace w(nx, nu);
  testing::RandomState rs(22);
  for (double h : {0.02, 0.0628, 0.5}) {
    double mid_a = 0.0, mid_b = 0.0, node_a = 0.0, node_b = 0.0;
    const auto relative = [](const Eigen::MatrixXd& m, const Eigen::MatrixXd& ref) {
      return (m - ref).norm() / ref.norm();
    };
    for (int s = 0; s < 20; ++s) {
      Eigen::VectorXd x(nx);
      x << 0.25 * rs.q(pm.robot), 0.25 * rs.v(pm.robot);
      const Eigen::VectorXd u = 0.1 * rs.u(pm.robot);
      Eigen::VectorXd end(nx), mid_end(nx);
      Eigen::MatrixXd exact_ad(nx, nx), exact_bd(nx, nu), ad(nx, nx), bd(nx, nu);
      ASSERT_TRUE(linearizeInterval(f, *data, Linearization::kExactRk4, 0.0, x, u, h, 1, w, &end,
                                    exact_ad, exact_bd));
      ASSERT_TRUE(linearizeInterval(f, *data, Linearization::kMidpointRk4, 0.0, x, u, h, 1, w,
                                    &mid_end, ad, bd));
      EXPECT_EQ(mid_end, end) << s;
      mid_a = std::max(mid_a, relative(ad, exact_ad));
      mid_b = std::max(mid_b, relative(bd, exact_bd));
      ASSERT_TRUE(
          linearizeInterval(f, *data, Linearization::kNodeRk4, 0.0, x, u, h, 1, w, &end, ad, bd));
      node_a = std::max(node_a, relative(ad, exact_ad));
      node_b = std::max(node_b, relative(bd, exact_bd));
    }
    std::printf(
        "h %.4f s, worst relative difference from exact RK4: midpoint ad %.1e, bd %.1e; "
        "start node ad %.1e, bd %.1e\n",
        h, mid_a, mid_b, node_a, node_b);
    if (h < 0.05) {
      EXPECT_GT(mid_a, 0.0);
      EXPECT_LT(mid_a, 0.25 * node_a);  // 2.1e-2 against 2.7e-1
      EXPECT_LT(mid_b, 0.5 * node_b);   // 3.2e-3 against 1.6e-2
    } else if (h < 0.1) {
      EXPECT_GT(mid_a, 0.0);
      EXPECT_LT(mid_a, 0.25 * node_a);  // 2.6e-1 against 2.1
      EXPECT_LT(mid_b, 0.8 * node_b);   // 1.1e-1 against 1.6e-1
    } else {
      EXPECT_EQ(mid_a, 0.0);
      EXPECT_EQ(mid_b, 0.0);
      EXPECT_GT(node_a, 0.1);
    }
  }
}

}  // namespace
}  // namespace aimpc::solver
