// The interval models of interval_model.h against the exact Jacobians of composite RK4
// (rk4.h): kNodeRk4 is exact for linear dynamics and second order in h on a nonlinear one, its
// end state is RK4's; the Gelfand stiffness bound lies above the spectral radius and close to it.
#include "aimpc/solver/interval_model.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include <Eigen/Eigenvalues>

#include "test_dynamics.h"

namespace aimpc::solver {
namespace {

using testing::LinearDynamics;
using testing::PendulumDynamics;

struct Jacobians {
  Eigen::MatrixXd ad, bd;
  Eigen::VectorXd end;
};

Jacobians model(const ocp::Dynamics& f, Linearization method, const Eigen::VectorXd& x,
                const Eigen::VectorXd& u, double h, int substeps) {
  auto data = f.createData();
  IntervalWorkspace w(f.nx(), f.nu());
  Jacobians j{Eigen::MatrixXd(f.nx(), f.nx()), Eigen::MatrixXd(f.nx(), f.nu()),
              Eigen::VectorXd(f.nx())};
  EXPECT_TRUE(linearizeInterval(f, *data, method, 0.0, x, u, h, substeps, w, &j.end, j.ad, j.bd));
  return j;
}

// kNodeRk4 and kMidpointRk4 against kExactRk4 on linear dynamics, with 1, 2 and 3 substeps of
// an interval of 0.2 s; the end state is composite RK4's, bit for bit.
void expectNodeRk4IsExact(const ocp::Dynamics& f, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& u) {
  for (int substeps : {1, 2, 3}) {
    const Jacobians exact = model(f, Linearization::kExactRk4, x, u, 0.2, substeps);
    for (Linearization method : {Linearization::kNodeRk4, Linearization::kMidpointRk4}) {
      const Jacobians node = model(f, method, x, u, 0.2, substeps);
      EXPECT_LT((node.ad - exact.ad).cwiseAbs().maxCoeff(), 1e-13) << substeps;
      EXPECT_LT((node.bd - exact.bd).cwiseAbs().maxCoeff(), 1e-13) << substeps;
      EXPECT_EQ(node.end, exact.end) << substeps;
    }
  }
}

TEST(IntervalModel, NodeRk4IsExactForLinearDynamics) {
  Eigen::MatrixXd a(3, 3), b(3, 2);
  a << -2, 1, 0, 0.5, -1, 3, -1, 0, -4;
  b << 1, 0, 0, 1, 0.5, -0.5;
  const LinearDynamics f(a, b);
  const Eigen::Vector3d x(0.3, -0.2, 0.1);
  const Eigen::Vector2d u(0.5, -1.0);
  expectNodeRk4IsExact(f, x, u);
}

// The second-order form x = [q; v], qdot = v (A = [0 I; K D], B = [0; B_v]) takes the blocked
// products; they give RK4's Jacobians as the dense ones do.
TEST(IntervalModel, NodeRk4IsExactForSecondOrderLinearDynamics) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4), b = Eigen::MatrixXd::Zero(4, 2);
  a.topRightCorner(2, 2).setIdentity();
  a.bottomRows(2) << -30, 4, -2, 0.5, 6, -12, 1, -3;
  b.bottomRows(2) << 1, 0.5, -0.5, 2;
  EXPECT_TRUE(isSecondOrder(a));
  Eigen::MatrixXd general = a;
  general(0, 0) = 1e-3;
  EXPECT_FALSE(isSecondOrder(general));
  general = a;
  general(1, 3) = 0.999;
  EXPECT_FALSE(isSecondOrder(general));
  EXPECT_FALSE(isSecondOrder(Eigen::MatrixXd::Zero(3, 3)));
  const LinearDynamics f(a, b);
  const Eigen::Vector4d x(0.3, -0.2, 0.1, 0.5);
  const Eigen::Vector2d u(0.5, -1.0);
  expectNodeRk4IsExact(f, x, u);
}

TEST(IntervalModel, NodeRk4IsSecondOrderOnANonlinearPendulum) {
  const PendulumDynamics f;
  const Eigen::Vector2d x(2.0, 1.5);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.7);
  double error[2];
  for (int i = 0; i < 2; ++i) {
    const double h = i == 0 ? 0.04 : 0.02;
    const Jacobians exact = model(f, Linearization::kExactRk4, x, u, h, 1);
    const Jacobians node = model(f, Linearization::kNodeRk4, x, u, h, 1);
    EXPECT_EQ(node.end, exact.end);
    error[i] = (node.ad - exact.ad).cwiseAbs().maxCoeff();
    EXPECT_GT(error[i], 0.0);           // the pendulum's A changes across the stages
    EXPECT_LT(error[i], 10.0 * h * h);  // about 7 h^2 here
  }
  const double order = std::log2(error[0] / error[1]);
  EXPECT_GT(order, 1.7) << error[0] << " " << error[1];
  EXPECT_LT(order, 2.3) << error[0] << " " << error[1];
}

// The midpoint linearization is third order in h where the start node's is second: halving h
// divides its Jacobian error by 8; the end state stays RK4's, with 1 and 2 substeps, and the
// Jacobians are the same when the end state is not asked for.
TEST(IntervalModel, MidpointRk4IsThirdOrderOnANonlinearPendulum) {
  const PendulumDynamics f;
  const Eigen::Vector2d x(2.0, 1.5);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.7);
  for (int substeps : {1, 2}) {
    double error[2], node_error[2];
    for (int i = 0; i < 2; ++i) {
      const double h = i == 0 ? 0.04 : 0.02;
      const Jacobians exact = model(f, Linearization::kExactRk4, x, u, h, substeps);
      const Jacobians mid = model(f, Linearization::kMidpointRk4, x, u, h, substeps);
      const Jacobians node = model(f, Linearization::kNodeRk4, x, u, h, substeps);
      EXPECT_EQ(mid.end, exact.end);
      {  // without the end state it stops at the midpoint, with the same Jacobians
        auto data = f.createData();
        IntervalWorkspace w(f.nx(), f.nu());
        Eigen::MatrixXd ad(2, 2), bd(2, 1);
        ASSERT_TRUE(linearizeInterval(f, *data, Linearization::kMidpointRk4, 0.0, x, u, h, substeps,
                                      w, nullptr, ad, bd));
        EXPECT_EQ(ad, mid.ad);
        EXPECT_EQ(bd, mid.bd);
      }
      error[i] = (mid.ad - exact.ad).cwiseAbs().maxCoeff();
      node_error[i] = (node.ad - exact.ad).cwiseAbs().maxCoeff();
      EXPECT_GT(error[i], 0.0);
      EXPECT_LT(error[i], 0.1 * node_error[i]) << substeps << " " << h;
    }
    const double order = std::log2(error[0] / error[1]);
    EXPECT_GT(order, 2.7) << substeps << ": " << error[0] << " " << error[1];
    EXPECT_LT(order, 3.3) << substeps << ": " << error[0] << " " << error[1];
  }
}

// Where a substep's midpoint Jacobian is stiff (rho h_substep > kMidpointStiffness: the
// pendulum's rho is about 2 1/s, here over 6 s), kMidpointRk4 takes the exact RK4 Jacobians.
TEST(IntervalModel, MidpointRk4TakesTheExactJacobiansWhereStiff) {
  const PendulumDynamics f;
  const Eigen::Vector2d x(2.0, 1.5);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.7);
  for (int substeps : {1, 2}) {
    const Jacobians exact = model(f, Linearization::kExactRk4, x, u, 6.0, substeps);
    const Jacobians mid = model(f, Linearization::kMidpointRk4, x, u, 6.0, substeps);
    EXPECT_EQ(mid.ad, exact.ad) << substeps;
    EXPECT_EQ(mid.bd, exact.bd) << substeps;
    EXPECT_EQ(mid.end, exact.end) << substeps;
  }
  const Jacobians exact = model(f, Linearization::kExactRk4, x, u, 6.0, 16);  // 375 ms substeps
  const Jacobians mid = model(f, Linearization::kMidpointRk4, x, u, 6.0, 16);
  EXPECT_GT((mid.ad - exact.ad).cwiseAbs().maxCoeff(), 0.0);  // the midpoint model again
}

// A substepped interval's midpoint model is the product of its substeps' own: each substep is
// linearized at its midpoint (not the whole interval at the interval's), ad = Phi_2 Phi_1 and
// bd = Phi_2 Gamma_1 + Gamma_2, computed here from two one-substep intervals chained by hand.
TEST(IntervalModel, MidpointRk4LinearizesEverySubstepAtItsMidpoint) {
  const PendulumDynamics f;
  const Eigen::Vector2d x(2.0, 1.5);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.7);
  const double h = 0.4, hs = 0.2;
  const Jacobians whole = model(f, Linearization::kMidpointRk4, x, u, h, 2);
  const Jacobians first = model(f, Linearization::kMidpointRk4, x, u, hs, 1);
  const auto data = f.createData();
  IntervalWorkspace w(2, 1);
  Eigen::VectorXd end(2);
  Eigen::MatrixXd ad2(2, 2), bd2(2, 1);
  ASSERT_TRUE(linearizeInterval(f, *data, Linearization::kMidpointRk4, hs, first.end, u, hs, 1, w,
                                &end, ad2, bd2));
  EXPECT_EQ(whole.end, end);
  EXPECT_LT((whole.ad - ad2 * first.ad).norm(), 1e-14);
  EXPECT_LT((whole.bd - (ad2 * first.bd + bd2)).norm(), 1e-14);
}

TEST(IntervalModel, StiffnessBoundLiesJustAboveTheSpectralRadius) {
  IntervalWorkspace w(3, 1);
  Eigen::MatrixXd diagonal = Eigen::Vector3d(-65.0, 2.0, -0.5).asDiagonal();
  EXPECT_NEAR(spectralRadiusBound(diagonal, w), 65.0, 1e-9);
  Eigen::MatrixXd a(3, 3);  // non-normal: a Jordan-like coupling
  a << -10, 5, 0, 0, -8, 2, 1, 0, -3;
  const double rho = a.eigenvalues().cwiseAbs().maxCoeff();
  const double bound = spectralRadiusBound(a, w);
  EXPECT_GE(bound, rho);
  EXPECT_LT(bound, 1.3 * rho) << rho;
  // `enough` stops the squarings at the first bound below it: |A^2|^(1/2), then |A^4|^(1/4)
  const Eigen::MatrixXd a2 = a * a, a4 = a2 * a2;
  const double b2 = std::sqrt(a2.cwiseAbs().colwise().sum().maxCoeff());
  const double b4 = std::pow(a4.cwiseAbs().colwise().sum().maxCoeff(), 0.25);
  EXPECT_NEAR(spectralRadiusBound(a, w, 1e9), b2, 1e-12 * b2);
  EXPECT_NEAR(spectralRadiusBound(a, w, 0.5 * (b2 + b4)), b4, 1e-12 * b4);
  EXPECT_GE(b2, b4);
  EXPECT_GE(b4, bound);
  EXPECT_GT(b2, 1.05 * bound);  // the squarings tighten it here
}

// The power-series form with its bound against Horner's form and spectralRadiusBound: the same
// Jacobians to rounding and the same bound at each number of squarings, for a dense A and for
// the second-order form [0 I; A_q A_v] with B = [0; B_v] (the blocked products); at the
// compile-time sizes of fixed_sizes.h (16 x 6, 10 x 3, 8 x 4) and a dynamic one (6 x 2).
TEST(IntervalModel, PowerSeriesJacobiansCarryTheStiffnessBound) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 3.0);
  for (const auto& [nx, nu] :
       {std::pair{6, 2}, std::pair{16, 6}, std::pair{10, 3}, std::pair{8, 4}})
    for (bool second_order : {false, true}) {
      const int nv = nx / 2;
      Eigen::MatrixXd a(nx, nx), b(nx, nu);
      for (int i = 0; i < nx * nx; ++i)
        a.data()[i] = normal(rng);
      for (int i = 0; i < nx * nu; ++i)
        b.data()[i] = normal(rng);
      if (second_order) {
        a.topRows(nv).setZero();
        a.topRightCorner(nv, nv).setIdentity();
        b.topRows(nv).setZero();
      }
      IntervalWorkspace w(nx, nu);
      Eigen::MatrixXd ad(nx, nx), bd(nx, nu), ad_ref(nx, nx), bd_ref(nx, nu);
      const double hs = 0.05;
      ASSERT_TRUE(rk4JacobiansOfLinear(a, b, hs, 1, w, ad_ref, bd_ref));
      const double full = spectralRadiusBound(a, w, 0.0);
      const Eigen::MatrixXd a2 = a * a;
      const double b2 = std::sqrt(a2.cwiseAbs().colwise().sum().maxCoeff());
      for (double enough : {1e9, 0.5 * (b2 + full), 0.0}) {
        const double rho = rk4JacobiansOfLinearWithBound(a, b, hs, w, enough, ad, bd);
        EXPECT_NEAR(rho, spectralRadiusBound(a, w, enough), 1e-12 * rho) << enough;
        EXPECT_LT((ad - ad_ref).norm(), 1e-13 * ad_ref.norm()) << nx << " " << second_order;
        EXPECT_LT((bd - bd_ref).norm(), 1e-13 * bd_ref.norm()) << nx << " " << second_order;
      }
      EXPECT_NEAR(rk4JacobiansOfLinearWithBound(a, b, hs, w, 0.0, ad, bd), full, 1e-12 * full);
    }
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(2, 2), b = Eigen::MatrixXd::Ones(2, 1);
  a(0, 0) = std::numeric_limits<double>::infinity();
  IntervalWorkspace w(2, 1);
  Eigen::MatrixXd ad(2, 2), bd(2, 1);
  EXPECT_TRUE(std::isnan(rk4JacobiansOfLinearWithBound(a, b, 0.1, w, 0.0, ad, bd)));
}

}  // namespace
}  // namespace aimpc::solver
