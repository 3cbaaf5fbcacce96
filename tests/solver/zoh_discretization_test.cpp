// zohDiscretize (solver/zoh_discretization.h) against closed forms (a scalar mode, an
// undamped oscillator), a fine RK4 integration of a random linear system, its own composition
// (two steps of h = one of 2h), a stiff mode far beyond RK4's stability limit, and no allocation.
#include "aimpc/solver/zoh_discretization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "allocation_counter.h"

namespace aimpc::solver {
namespace {

TEST(ZohDiscretization, ScalarModeMatchesTheClosedForm) {
  ZohWorkspace w(1, 1);
  Eigen::MatrixXd ad(1, 1), bd(1, 1);
  for (const double a : {-50.0, -2.0, 0.0, 0.7, 3.0})
    for (const double h : {1e-4, 0.01, 0.3, 1.0}) {
      ASSERT_TRUE(zohDiscretize(Eigen::MatrixXd::Constant(1, 1, a),
                                Eigen::MatrixXd::Constant(1, 1, 2.0), h, w, ad, bd));
      const double e = std::exp(a * h);
      const double integral = a == 0.0 ? h : (e - 1.0) / a;
      EXPECT_NEAR(ad(0, 0), e, 1e-8 * std::max(1.0, e)) << a << " " << h;
      EXPECT_NEAR(bd(0, 0), 2.0 * integral, 1e-8 * std::max(1.0, std::abs(integral)))
          << a << " " << h;
    }
}

TEST(ZohDiscretization, OscillatorMatchesTheClosedForm) {
  const double omega = 7.0, h = 0.4;  // omega h = 2.8 rad: several squarings
  Eigen::MatrixXd a(2, 2), b(2, 1), ad(2, 2), bd(2, 1);
  a << 0.0, 1.0, -omega * omega, 0.0;
  b << 0.0, 1.0;
  ZohWorkspace w(2, 1);
  ASSERT_TRUE(zohDiscretize(a, b, h, w, ad, bd));
  const double c = std::cos(omega * h), s = std::sin(omega * h);
  Eigen::MatrixXd ad_ref(2, 2), bd_ref(2, 1);
  ad_ref << c, s / omega, -omega * s, c;
  bd_ref << (1.0 - c) / (omega * omega), s / omega;
  EXPECT_LT((ad - ad_ref).norm(), 1e-10);
  EXPECT_LT((bd - bd_ref).norm(), 1e-10);
}

// A fine RK4 integration of xdot = A x + B u, u held, from the unit vectors: the columns of
// [A_d B_d].
TEST(ZohDiscretization, RandomSystemMatchesAFineIntegration) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = 8, m = 3;
  Eigen::MatrixXd a(n, n), b(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      a(i, j) = 3.0 * g(rng);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      b(i, j) = g(rng);
  const double h = 0.25;
  ZohWorkspace w(n, m);
  Eigen::MatrixXd ad(n, n), bd(n, m);
  ASSERT_TRUE(zohDiscretize(a, b, h, w, ad, bd));
  const auto flow = [&](const Eigen::VectorXd& x0, const Eigen::VectorXd& u) {
    const int steps = 20000;
    const double dt = h / steps;
    Eigen::VectorXd x = x0;
    const auto f = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd { return a * y + b * u; };
    for (int i = 0; i < steps; ++i) {
      const Eigen::VectorXd k1 = f(x), k2 = f(x + dt / 2 * k1), k3 = f(x + dt / 2 * k2),
                            k4 = f(x + dt * k3);
      x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return x;
  };
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd col = flow(Eigen::VectorXd::Unit(n, j), Eigen::VectorXd::Zero(m));
    EXPECT_LT((ad.col(j) - col).norm(), 1e-8 * std::max(1.0, col.norm())) << j;
  }
  for (int j = 0; j < m; ++j) {
    const Eigen::VectorXd col = flow(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Unit(m, j));
    EXPECT_LT((bd.col(j) - col).norm(), 1e-8 * std::max(1.0, col.norm())) << j;
  }
}

TEST(ZohDiscretization, TwoStepsOfHAreOneOfTwoH) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = 6, m = 2;
  Eigen::MatrixXd a(n, n), b(n, m);
  for (int i = 0; i < n * n; ++i)
    a(i) = 5.0 * g(rng);
  for (int i = 0; i < n * m; ++i)
    b(i) = g(rng);
  ZohWorkspace w(n, m);
  Eigen::MatrixXd a1(n, n), b1(n, m), a2(n, n), b2(n, m);
  ASSERT_TRUE(zohDiscretize(a, b, 0.05, w, a1, b1));
  ASSERT_TRUE(zohDiscretize(a, b, 0.1, w, a2, b2));
  EXPECT_LT((a1 * a1 - a2).norm(), 1e-9 * a2.norm());
  EXPECT_LT((a1 * b1 + b1 - b2).norm(), 1e-9 * b2.norm());
}

// A damping of 100 N s/m on 0.5 kg over a 0.1 s interval: lambda h = -20, far beyond RK4's
// 2.785; the discrete mode is e^{-20}, not an explosion.
TEST(ZohDiscretization, StiffModeStaysStable) {
  Eigen::MatrixXd a(2, 2), b(2, 1), ad(2, 2), bd(2, 1);
  a << 0.0, 1.0, 0.0, -200.0;
  b << 0.0, 2.0;
  ZohWorkspace w(2, 1);
  ASSERT_TRUE(zohDiscretize(a, b, 0.1, w, ad, bd));
  EXPECT_NEAR(ad(1, 1), std::exp(-20.0), 1e-12);
  EXPECT_NEAR(ad(0, 1), (1.0 - std::exp(-20.0)) / 200.0, 1e-12);
  EXPECT_NEAR(bd(1, 0), 2.0 * (1.0 - std::exp(-20.0)) / 200.0, 1e-12);
}

TEST(ZohDiscretization, RejectsBadInputAndDoesNotAllocate) {
  ZohWorkspace w(3, 2);
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(3, 3), b = Eigen::MatrixXd::Ones(3, 2);
  Eigen::MatrixXd ad(3, 3), bd(3, 2);
  EXPECT_FALSE(zohDiscretize(a, b, -0.1, w, ad, bd));
  EXPECT_FALSE(zohDiscretize(a, b, std::nan(""), w, ad, bd));
  a(1, 1) = std::nan("");
  EXPECT_FALSE(zohDiscretize(a, b, 0.1, w, ad, bd));
  a(1, 1) = 40.0;
  ASSERT_TRUE(zohDiscretize(a, b, 0.1, w, ad, bd));  // warm-up
  const testing::AllocationScope scope;
  ASSERT_TRUE(zohDiscretize(a, b, 0.3, w, ad, bd));
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace aimpc::solver
