// dtau/dq and dtau/dv of inverse dynamics against central finite differences, and dtau/da = M,
// on seeded random branching trees (with and without a ballbot base).
#include "aimpc/model/inverse_dynamics_derivatives.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "aimpc/model/inverse_dynamics.h"
#include "aimpc/model/mass_matrix.h"
#include "finite_difference.h"
#include "random_robot.h"

namespace aimpc::model {
namespace {

using testing::centralDifference;
using testing::randomRobot;
using testing::relativeError;

class InverseDynamicsDerivatives : public ::testing::TestWithParam<bool> {};

TEST_P(InverseDynamicsDerivatives, MatchFiniteDifferences) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RobotModel model(randomRobot(seed, 6, GetParam()));
    RobotData data(model);
    const int nv = model.nv();
    std::mt19937 rng(100 + seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    Eigen::VectorXd q(nv), v(nv), a(nv);
    for (int i = 0; i < nv; ++i)
      q[i] = uni(rng), v[i] = 2 * uni(rng), a[i] = 3 * uni(rng);

    inverseDynamicsDerivatives(model, data, q, v, a);
    const Eigen::MatrixXd dq = data.dtau_dq, dv = data.dtau_dv, m = data.mass_matrix;
    const Eigen::VectorXd tau = data.tau;
    RobotData scratch(model);
    const auto id_q = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      return inverseDynamics(model, scratch, x, v, a);
    };
    const auto id_v = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      return inverseDynamics(model, scratch, q, x, a);
    };
    const auto id_a = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      return inverseDynamics(model, scratch, q, v, x);
    };
    EXPECT_LT(relativeError(dq, centralDifference(id_q, q)), 1e-6) << "seed " << seed;
    EXPECT_LT(relativeError(dv, centralDifference(id_v, v)), 1e-6) << "seed " << seed;
    EXPECT_LT(relativeError(m, centralDifference(id_a, a)), 1e-6) << "seed " << seed;
    EXPECT_LT((tau - inverseDynamics(model, scratch, q, v, a)).norm(), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Trees, InverseDynamicsDerivatives, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Ballbot" : "FixedBase"; });

// tau = M a + n: the composite-inertia mass matrix agrees with the Newton-Euler recursion.
TEST(InverseDynamics, EqualsMassMatrixTimesAccelerationPlusBias) {
  const RobotModel model(randomRobot(7, 7, true));
  RobotData data(model);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const int nv = model.nv();
  Eigen::VectorXd q(nv), v(nv), a(nv);
  for (int i = 0; i < nv; ++i)
    q[i] = uni(rng), v[i] = uni(rng), a[i] = uni(rng);
  const Eigen::MatrixXd m = massMatrix(model, data, q);
  const Eigen::VectorXd n = biasForces(model, data, q, v);
  const Eigen::VectorXd tau = inverseDynamics(model, data, q, v, a);
  EXPECT_LT((tau - (m * a + n)).norm(), 1e-10);
  EXPECT_LT((m - m.transpose()).norm(), 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff(), 0.0);
}

// Closed form: a planar pendulum (point mass m at length l plus I_c about its COM, hinge axis
// y, gravity -z): tau = (I_c + m l^2) qdd + m g l sin(q) with the mass hanging along -z.
TEST(InverseDynamics, PendulumClosedForm) {
  RobotDescription d;
  DofDescription j;
  j.name = "hinge";
  j.axis = Eigen::Vector3d::UnitY();
  j.mass = 1.7;
  j.com = Eigen::Vector3d(0, 0, -0.6);
  j.inertia_com = Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal();
  d.dofs.push_back(j);
  const RobotModel model(d);
  RobotData data(model);
  const double q = 0.7, v = -1.3, a = 2.1, g = 9.81;
  Eigen::VectorXd qv(1), vv(1), av(1);
  qv << q;
  vv << v;
  av << a;
  const double expected = (0.02 + 1.7 * 0.36) * a + 1.7 * g * 0.6 * std::sin(q);
  EXPECT_NEAR(inverseDynamics(model, data, qv, vv, av)[0], expected, 1e-12);
}

}  // namespace
}  // namespace aimpc::model
