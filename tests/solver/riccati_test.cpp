// The Riccati recursion of riccati.h against the dense KKT solution of the same LQ problem with
// defects (multiple shooting), on the shipped problem sizes (16 x 6, 10 x 3, 8 x 4) and a small
// one (5 x 2); the Levenberg-Marquardt schedule on an indefinite Q_uu; a non-finite Q_uu; the
// step-by-step pass the SQP runs behind its interval models.
#include "aimpc/solver/riccati.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>

#include "equality_qp.h"

namespace aimpc::solver {
namespace {

struct LqProblem {
  std::vector<Eigen::MatrixXd> a, b;
  std::vector<Eigen::VectorXd> c;
  std::vector<ocp::QuadraticApproximation> q;
  ocp::QuadraticApproximation qf;
  Eigen::VectorXd dx0;
};

Eigen::MatrixXd spd(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < m.size(); ++i)
    m.data()[i] = g(rng);
  return m * m.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

// The gains l_k (nu) and K_k (nu x nx) of n intervals, zeroed.
struct Gains {
  Gains(int nx, int nu, int n)
      : l(n, Eigen::VectorXd::Zero(nu)), k(n, Eigen::MatrixXd::Zero(nu, nx)) {}
  std::vector<Eigen::VectorXd> l;
  std::vector<Eigen::MatrixXd> k;
};

LqProblem randomProblem(int nx, int nu, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  const auto random = [&](int r, int c) {
    Eigen::MatrixXd m(r, c);
    for (int i = 0; i < m.size(); ++i)
      m.data()[i] = g(rng);
    return m;
  };
  LqProblem p;
  for (int k = 0; k < n; ++k) {
    p.a.push_back(Eigen::MatrixXd::Identity(nx, nx) + 0.1 * random(nx, nx));
    p.b.push_back(0.1 * random(nx, nu));
    p.c.push_back(0.01 * random(nx, 1));
    ocp::QuadraticApproximation qk(nx, nu);
    // a convex stage cost in (dx, du) with a cross term
    const Eigen::MatrixXd h = spd(nx + nu, rng);
    qk.dxx = h.topLeftCorner(nx, nx);
    qk.duu = h.bottomRightCorner(nu, nu);
    qk.dux = h.bottomLeftCorner(nu, nx);
    qk.dx = random(nx, 1);
    qk.du = random(nu, 1);
    p.q.push_back(qk);
  }
  p.qf.resize(nx, nu);
  p.qf.dxx = spd(nx, rng);
  p.qf.dx = random(nx, 1);
  p.dx0 = random(nx, 1);
  return p;
}

// The KKT system of min sum 1/2 z^T H z + g^T z s.t. dx_0 = dx0, dx_{k+1} = A dx + B du + c.
void kktSolution(const LqProblem& p, std::vector<Eigen::VectorXd>& dx,
                 std::vector<Eigen::VectorXd>& du) {
  const int n = static_cast<int>(p.a.size()), nx = static_cast<int>(p.dx0.size()),
            nu = static_cast<int>(p.b[0].cols());
  const int nz = (n + 1) * nx + n * nu, nc = (n + 1) * nx;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(nz, nz), c = Eigen::MatrixXd::Zero(nc, nz);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(nz), d = Eigen::VectorXd::Zero(nc);
  const auto ix = [&](int k) { return k * nx; };
  const auto iu = [&](int k) { return (n + 1) * nx + k * nu; };
  for (int k = 0; k < n; ++k) {
    h.block(ix(k), ix(k), nx, nx) = p.q[k].dxx;
    h.block(iu(k), iu(k), nu, nu) = p.q[k].duu;
    h.block(iu(k), ix(k), nu, nx) = p.q[k].dux;
    h.block(ix(k), iu(k), nx, nu) = p.q[k].dux.transpose();
    g.segment(ix(k), nx) = p.q[k].dx;
    g.segment(iu(k), nu) = p.q[k].du;
  }
  h.block(ix(n), ix(n), nx, nx) = p.qf.dxx;
  g.segment(ix(n), nx) = p.qf.dx;
  c.block(0, 0, nx, nx).setIdentity();
  d.head(nx) = p.dx0;
  for (int k = 0; k < n; ++k) {
    const int row = (k + 1) * nx;
    c.block(row, ix(k + 1), nx, nx).setIdentity();
    c.block(row, ix(k), nx, nx) = -p.a[k];
    c.block(row, iu(k), nx, nu) = -p.b[k];
    d.segment(row, nx) = p.c[k];
  }
  const Eigen::VectorXd z = testing::solveEqualityQp(h, g, c, d);
  dx.resize(n + 1);
  du.resize(n);
  for (int k = 0; k <= n; ++k)
    dx[k] = z.segment(ix(k), nx);
  for (int k = 0; k < n; ++k)
    du[k] = z.segment(iu(k), nu);
}

class RiccatiSizes : public ::testing::TestWithParam<std::pair<int, int>> {};
INSTANTIATE_TEST_SUITE_P(Sizes, RiccatiSizes,
                         ::testing::Values(std::pair{16, 6}, std::pair{10, 3}, std::pair{8, 4},
                                           std::pair{5, 2}),
                         [](const auto& info) {
                           return std::to_string(info.param.first) + "x" +
                                  std::to_string(info.param.second);
                         });

TEST_P(RiccatiSizes, MatchesTheDenseKktSolutionWithDefects) {
  const auto [nx, nu] = GetParam();
  const int n = 6;
  const LqProblem p = randomProblem(nx, nu, n, 7u + nx);
  RiccatiRecursion riccati(nx, nu);
  Gains g(nx, nu, n);
  std::vector<Eigen::VectorXd> dx(n + 1, Eigen::VectorXd(nx)), du(n, Eigen::VectorXd(nu));
  double mu = 0.0, expected = 0.0;
  ASSERT_EQ(riccati.backward(p.a, p.b, p.q, p.qf, &p.c, Regularization{0.0, 1e8, 10.0}, mu, g.l,
                             g.k, expected),
            RiccatiOutcome::kOk);
  dx[0] = p.dx0;
  RiccatiRecursion::forward(p.a, p.b, &p.c, g.l, g.k, dx, du);
  std::vector<Eigen::VectorXd> dx_ref, du_ref;
  kktSolution(p, dx_ref, du_ref);
  for (int i = 0; i <= n; ++i)
    EXPECT_LT((dx[i] - dx_ref[i]).cwiseAbs().maxCoeff(), 1e-9) << "dx " << i;
  for (int i = 0; i < n; ++i)
    EXPECT_LT((du[i] - du_ref[i]).cwiseAbs().maxCoeff(), 1e-9) << "du " << i;
  EXPECT_LT(expected, 0.0);
}

// Qf_xx enters through its symmetric part (the fixed-size steps read S as symmetric), and the
// gains need not be sized beforehand: a pass with Qf_xx + an antisymmetric part and empty l, K
// gives the gains of Qf_xx itself.
TEST_P(RiccatiSizes, TerminalHessianEntersSymmetrizedAndGainsAreSized) {
  const auto [nx, nu] = GetParam();
  const int n = 3;
  const LqProblem p = randomProblem(nx, nu, n, 11u + nx);
  LqProblem skewed = p;
  const Eigen::MatrixXd r = Eigen::MatrixXd::Random(nx, nx);
  skewed.qf.dxx += r - r.transpose();
  RiccatiRecursion riccati(nx, nu);
  Gains g(nx, nu, n);
  std::vector<Eigen::VectorXd> l(n);
  std::vector<Eigen::MatrixXd> k(n);
  double mu = 0.0, expected = 0.0, expected_skewed = 0.0;
  const Regularization reg{0.0, 1e8, 10.0};
  ASSERT_EQ(riccati.backward(p.a, p.b, p.q, p.qf, &p.c, reg, mu, g.l, g.k, expected),
            RiccatiOutcome::kOk);
  mu = 0.0;
  ASSERT_EQ(riccati.backward(skewed.a, skewed.b, skewed.q, skewed.qf, &skewed.c, reg, mu, l, k,
                             expected_skewed),
            RiccatiOutcome::kOk);
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(k[i].rows(), nu);
    ASSERT_EQ(k[i].cols(), nx);
    EXPECT_LT((k[i] - g.k[i]).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + g.k[i].norm())) << i;
    EXPECT_LT((l[i] - g.l[i]).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + g.l[i].norm())) << i;
  }
  EXPECT_NEAR(expected_skewed, expected, 1e-12 * std::abs(expected));
}

// Q_uu indefinite at the last stage: mu grows by the factor until the pass goes through, then
// shrinks once; beyond max the outcome says so.
TEST(Riccati, RaisesTheRegularizationUntilQuuIsPositiveDefinite) {
  LqProblem p = randomProblem(16, 6, 3, 3u);
  p.q[2].duu = -2.0 * Eigen::MatrixXd::Identity(6, 6);
  p.q[2].dux.setZero();
  for (auto& bk : p.b)
    bk.setZero();  // Q_uu = q.duu + mu I exactly
  RiccatiRecursion riccati(16, 6);
  Gains g(16, 6, 3);
  double mu = 1e-6, expected = 0.0;
  ASSERT_EQ(
      riccati.backward(p.a, p.b, p.q, p.qf, nullptr, Regularization{}, mu, g.l, g.k, expected),
      RiccatiOutcome::kOk);
  EXPECT_DOUBLE_EQ(mu, 10.0 / 10.0);  // 1e-6 -> ... -> 10 (first > 2), then / 10
  mu = 1e-6;
  EXPECT_EQ(riccati.backward(p.a, p.b, p.q, p.qf, nullptr, Regularization{1e-8, 1.0, 10.0}, mu, g.l,
                             g.k, expected),
            RiccatiOutcome::kRegularizationLimit);
}

// A NaN in Q_uu (a cost that went non-finite) is not an indefinite Q_uu: the pass stops at once
// as non-finite, mu unchanged, instead of raising mu up to its maximum.
TEST(Riccati, NonFiniteQuuIsNonFiniteNotARegularizationFailure) {
  LqProblem p = randomProblem(10, 3, 4, 5u);
  p.q[1].duu(1, 1) = std::numeric_limits<double>::quiet_NaN();
  RiccatiRecursion riccati(10, 3);
  Gains g(10, 3, 4);
  double mu = 1e-6, expected = 0.0;
  EXPECT_EQ(
      riccati.backward(p.a, p.b, p.q, p.qf, nullptr, Regularization{}, mu, g.l, g.k, expected),
      RiccatiOutcome::kNonFinite);
  EXPECT_EQ(mu, 1e-6);
}

// start() and step() are the pass backward() makes: the same gains, bit for bit.
TEST(Riccati, StepByStepIsTheBackwardPass) {
  const LqProblem p = randomProblem(16, 6, 5, 7u);
  RiccatiRecursion whole(16, 6), steps(16, 6);
  Gains g(16, 6, 5), gs(16, 6, 5);
  double mu = 1e-6, expected = 0.0;
  ASSERT_EQ(whole.backward(p.a, p.b, p.q, p.qf, &p.c, Regularization{}, mu, g.l, g.k, expected),
            RiccatiOutcome::kOk);
  steps.start(p.qf);
  for (int i = 4; i >= 0; --i) {
    bool non_finite = true;
    ASSERT_TRUE(steps.step(p.a[i], p.b[i], p.q[i], &p.c[i], 1e-6, gs.l[i], gs.k[i], non_finite));
    EXPECT_FALSE(non_finite);
  }
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(gs.l[i], g.l[i]) << i;
    EXPECT_EQ(gs.k[i], g.k[i]) << i;
  }
  EXPECT_EQ(steps.expected(), expected);
}

}  // namespace
}  // namespace aimpc::solver
