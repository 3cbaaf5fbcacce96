// Forward dynamics and its exact derivatives (the flow f(x, u) of paper eq. 3) against the
// inverse-dynamics identity and central finite differences, on random ballbot trees.
#include "aimpc/model/forward_dynamics.h"

#include <gtest/gtest.h>

#include "aimpc/model/actuation.h"
#include "aimpc/model/inverse_dynamics.h"
#include "finite_difference.h"
#include "random_robot.h"

namespace aimpc::model {
namespace {

using testing::centralDifference;
using testing::randomRobot;
using testing::relativeError;

struct Sample {
  Eigen::VectorXd q, v, u;
};

Sample sample(const RobotModel& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Sample s{Eigen::VectorXd(model.nv()), Eigen::VectorXd(model.nv()), Eigen::VectorXd(model.nu())};
  for (int i = 0; i < model.nv(); ++i)
    s.q[i] = 0.5 * uni(rng), s.v[i] = 2 * uni(rng);
  for (int k = 0; k < model.nu(); ++k)
    s.u[k] = model.input(k).limit * uni(rng);
  return s;
}

TEST(ForwardDynamics, SatisfiesInverseDynamicsIdentity) {
  const RobotModel model(randomRobot(5, 4, true));
  RobotData data(model), scratch(model);
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Sample s = sample(model, seed);
    ASSERT_TRUE(forwardDynamics(model, data, s.q, s.v, s.u));
    const Eigen::VectorXd tau = inverseDynamics(model, scratch, s.q, s.v, data.qdd);
    actuationForce(model, scratch, s.q, s.u, false);
    EXPECT_LT((tau - scratch.actuation_force).norm(), 1e-9);
  }
}

// forwardDynamics is the articulated-body algorithm; the derivatives take qdd from the same pass,
// so both agree bit for bit (the one-thread SLQ rollout relies on it) on branched trees.
TEST(ForwardDynamics, ArticulatedBodyQddIsTheDerivativesQddBitForBit) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const RobotModel model(randomRobot(seed, 2 + seed % 5, seed % 2 == 0));
    RobotData fd(model), fdd(model);
    const Sample s = sample(model, 200 + seed);
    ASSERT_TRUE(forwardDynamics(model, fd, s.q, s.v, s.u));
    ASSERT_TRUE(forwardDynamicsDerivatives(model, fdd, s.q, s.v, s.u));
    EXPECT_EQ(fd.qdd, fdd.qdd) << seed;
  }
}

// Dofs without inertia inside the tree (their first child starts their articulated sums, the
// others add to them; DofTraits::starts_parent_sums), several children among them: the
// inverse-dynamics identity holds, and the derivatives' qdd is the pass's bit for bit.
TEST(ForwardDynamics, MasslessInnerDofsWithSeveralChildren) {
  int massless_with_children = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    RobotDescription desc = randomRobot(seed, 7, seed % 2 == 0);
    std::vector<int> children(desc.dofs.size(), 0);
    for (const DofDescription& d : desc.dofs)
      if (d.parent >= 0) ++children[d.parent];
    std::mt19937 rng(77 * seed);
    const size_t first = seed % 2 == 0 ? 5 : 0;  // the ballbot's own dofs keep their masses
    for (size_t i = first; i < desc.dofs.size(); ++i)
      if (children[i] > 0 && rng() % 2 == 0) {
        desc.dofs[i].mass = 0.0;
        desc.dofs[i].inertia_com.setZero();
        if (children[i] > 1) ++massless_with_children;
      }
    const RobotModel model(desc);
    RobotData fd(model), fdd(model), scratch(model);
    for (unsigned k = 0; k < 3; ++k) {
      const Sample s = sample(model, 100 * seed + k);
      ASSERT_TRUE(forwardDynamics(model, fd, s.q, s.v, s.u)) << seed;
      const Eigen::VectorXd tau = inverseDynamics(model, scratch, s.q, s.v, fd.qdd);
      actuationForce(model, scratch, s.q, s.u, false);
      EXPECT_LT((tau - scratch.actuation_force).norm(), 1e-8 * (1.0 + tau.norm())) << seed;
      ASSERT_TRUE(forwardDynamicsDerivatives(model, fdd, s.q, s.v, s.u));
      EXPECT_EQ(fd.qdd, fdd.qdd) << seed;
    }
  }
  EXPECT_GE(massless_with_children, 5);  // the case this test is for does occur
}

// A massless, armature-free leaf joint makes M singular: an articulated pivot D_i = 0.
TEST(ForwardDynamics, SingularMassMatrixFailsWithNonFiniteQdd) {
  RobotDescription desc = randomRobot(4, 3, false);
  desc.dofs.back().mass = 0.0;
  desc.dofs.back().inertia_com.setZero();
  desc.dofs.back().armature = 0.0;
  const RobotModel model(desc);
  RobotData data(model);
  const Sample s = sample(model, 9);
  EXPECT_FALSE(forwardDynamics(model, data, s.q, s.v, s.u));
  EXPECT_FALSE(data.qdd.allFinite());
  EXPECT_FALSE(forwardDynamicsDerivatives(model, data, s.q, s.v, s.u));
}

TEST(ForwardDynamics, DerivativesMatchFiniteDifferences) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const RobotModel model(randomRobot(seed, 3 + seed % 4, true));
    RobotData data(model), scratch(model);
    const Sample s = sample(model, 50 + seed);
    ASSERT_TRUE(forwardDynamicsDerivatives(model, data, s.q, s.v, s.u));
    const auto fq = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      forwardDynamics(model, scratch, x, s.v, s.u);
      return scratch.qdd;
    };
    const auto fv = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      forwardDynamics(model, scratch, s.q, x, s.u);
      return scratch.qdd;
    };
    const auto fu = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      forwardDynamics(model, scratch, s.q, s.v, x);
      return scratch.qdd;
    };
    EXPECT_LT(relativeError(data.dqdd_dq(), centralDifference(fq, s.q)), 1e-6) << "seed " << seed;
    EXPECT_LT(relativeError(data.dqdd_dv(), centralDifference(fv, s.v)), 1e-6) << "seed " << seed;
    EXPECT_LT(relativeError(data.dqdd_du(), centralDifference(fu, s.u)), 1e-6) << "seed " << seed;
  }
}

TEST(ForwardDynamics, StateSpaceJacobiansHaveKinematicBlocks) {
  const RobotModel model(randomRobot(9, 3, true));
  RobotData data(model);
  const Sample s = sample(model, 9);
  const int nv = model.nv(), nx = model.nx();
  Eigen::VectorXd x(nx);
  x << s.q, s.v;
  Eigen::MatrixXd a(nx, nx), b(nx, model.nu());
  ASSERT_TRUE(stateSpaceJacobians(model, data, x, s.u, a, b));
  EXPECT_EQ(a.topLeftCorner(nv, nv), Eigen::MatrixXd::Zero(nv, nv));
  EXPECT_EQ(a.topRightCorner(nv, nv), Eigen::MatrixXd::Identity(nv, nv));
  EXPECT_EQ(b.topRows(nv), Eigen::MatrixXd::Zero(nv, model.nu()));
  EXPECT_EQ(a.bottomLeftCorner(nv, nv), Eigen::MatrixXd(data.dqdd_dq()));
  EXPECT_EQ(b.bottomRows(nv), Eigen::MatrixXd(data.dqdd_du()));
}

}  // namespace
}  // namespace aimpc::model
