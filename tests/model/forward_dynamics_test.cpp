// Forward dynamics and its exact derivatives (the flow f(x, u) of paper eq. 3) against the
// inverse-dynamics identity and central finite differences, on random ballbot trees.
#include "aimpc/model/forward_dynamics.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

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

// A prismatic dof along a coordinate axis of a frame with the world's orientation has s = e_k
// at every q (DofTraits::unit_subspace): the articulated-body pass reads a column and an entry
// instead of its products. The same robot with that dof's frame turned by 90 deg about z (and
// its axis and child turned back; all exact in floating point) takes the general products on
// the same s: qdd agrees bit for bit, and so do the derivatives' A, B.
TEST(ForwardDynamics, UnitSubspaceShortcutGivesTheGeneralPassValues) {
  RobotDescription unit = randomRobot(11, 4, true);  // ball_x, ball_y: prismatic at R = I
  RobotDescription general = unit;
  Eigen::Matrix3d rz;
  rz << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  general.dofs[0].placement_rotation = rz;
  general.dofs[0].axis = Eigen::Vector3d(0, -1, 0);  // rz (0, -1, 0) = (1, 0, 0)
  general.dofs[1].placement_rotation = rz.transpose();
  const RobotModel mu(unit), mg(general);
  EXPECT_EQ(mu.traits(0).unit_subspace, 3);
  EXPECT_EQ(mu.traits(1).unit_subspace, 4);
  EXPECT_EQ(mg.traits(0).unit_subspace, -1);  // its frame is turned
  EXPECT_EQ(mg.traits(1).unit_subspace, -1);  // under a turned frame
  for (int i = 2; i < mu.nv(); ++i)
    EXPECT_EQ(mu.traits(i).unit_subspace, -1) << i;  // revolute, or under a revolute
  RobotData du(mu), dg(mg);
  const int nx = mu.nx(), nu = mu.nu();
  Eigen::MatrixXd au(nx, nx), bu(nx, nu), ag(nx, nx), bg(nx, nu);
  for (unsigned k = 0; k < 5; ++k) {
    const Sample s = sample(mu, 300 + k);
    ASSERT_TRUE(forwardDynamics(mu, du, s.q, s.v, s.u));
    ASSERT_TRUE(forwardDynamics(mg, dg, s.q, s.v, s.u));
    ASSERT_EQ(du.motion_subspace[0], dg.motion_subspace[0]);  // the same s, two paths
    EXPECT_EQ(du.qdd, dg.qdd) << k;
    Eigen::VectorXd x(nx);
    x << s.q, s.v;
    ASSERT_TRUE(stateSpaceJacobians(mu, du, x, s.u, au, bu));
    ASSERT_TRUE(stateSpaceJacobians(mg, dg, x, s.u, ag, bg));
    EXPECT_EQ(au, ag) << k;
    EXPECT_EQ(bu, bg) << k;
  }
}

// A gantry of three prismatic dofs along x, y, z takes the unit-subspace shortcut at every dof,
// whose pivots read a single entry of IA: a NaN or inf in q, v or u still makes the pass fail.
TEST(ForwardDynamics, NonFiniteInputFailsOnTheUnitSubspaceShortcut) {
  RobotDescription desc;
  for (int i = 0; i < 3; ++i) {
    DofDescription d;
    d.name = "slide_" + std::to_string(i);
    d.type = JointType::kPrismatic;
    d.parent = i - 1;
    d.axis = Eigen::Vector3d::Unit(i);
    d.mass = 1.0 + i;
    d.com = Eigen::Vector3d(0.1, -0.2, 0.3);
    d.inertia_com = 0.01 * Eigen::Matrix3d::Identity();
    desc.dofs.push_back(d);
    desc.inputs.push_back({"f_" + std::to_string(i), InputKind::kJoint, i, 1.0, 10.0});
  }
  const RobotModel model(desc);
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(model.traits(i).unit_subspace, 3 + i);
  RobotData data(model);
  const Eigen::Vector3d q(0.1, -0.2, 0.3), v(0.5, 0.1, -0.4), u(1.0, 2.0, -3.0);
  ASSERT_TRUE(forwardDynamics(model, data, q, v, u));
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d qb = q, vb = v, ub = u;
      qb[i] = bad;
      EXPECT_FALSE(forwardDynamics(model, data, qb, v, u)) << "q " << i << " " << bad;
      vb[i] = bad;
      EXPECT_FALSE(forwardDynamics(model, data, q, vb, u)) << "v " << i << " " << bad;
      ub[i] = bad;
      EXPECT_FALSE(forwardDynamics(model, data, q, v, ub)) << "u " << i << " " << bad;
    }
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
