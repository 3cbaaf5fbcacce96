// Robot-environment dynamics (paper eqs. 7-8): the forward dynamics satisfies the augmented
// inverse-dynamics identity, reduces to the robot alone for a zero environment, and its exact
// derivatives equal central finite differences on random ballbot trees and environments.
#include "aimpc/model/environment_dynamics.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "aimpc/model/actuation.h"
#include "aimpc/model/forward_dynamics.h"
#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/inverse_dynamics.h"
#include "aimpc/model/kinematics.h"
#include "finite_difference.h"
#include "random_robot.h"

namespace aimpc::model {
namespace {

using testing::centralDifference;
using testing::randomRobot;
using testing::relativeError;

struct Case {
  RobotModel model;
  EnvironmentParameters env;
  Eigen::VectorXd q, v, u;
};

Case makeCase(unsigned seed) {
  Case c{RobotModel(randomRobot(seed, 3 + seed % 3, true)), {}, {}, {}, {}};
  std::mt19937 rng(seed + 1000);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  c.env.frame = c.model.frameIndex("tip");
  c.env.mass = 2.0 + uni(rng);
  c.env.damping = 5.0 + 3 * uni(rng);
  c.env.stiffness = 30.0 + 20 * uni(rng);
  c.env.static_force = 4 * uni(rng);
  c.env.equilibrium = 0.3 * uni(rng);
  c.env.direction = Eigen::Vector3d(uni(rng), uni(rng), uni(rng)).normalized();
  c.env.virtual_force = Eigen::Vector3d(uni(rng), uni(rng), uni(rng)) * 5;
  c.env.guide_mass = seed % 2 ? 0.0 : 20.0 + 10 * uni(rng);  // with and without inertia
  c.env.guide_stiffness = 200.0 + 100 * uni(rng);
  c.env.guide_damping = 20.0 + 10 * uni(rng);
  c.env.guide_anchor = Eigen::Vector3d(uni(rng), uni(rng), uni(rng)) * 0.5;
  const int nv = c.model.nv(), nu = c.model.nu();
  c.q.resize(nv);
  c.v.resize(nv);
  c.u.resize(nu);
  for (int i = 0; i < nv; ++i)
    c.q[i] = 0.5 * uni(rng), c.v[i] = 1.5 * uni(rng);
  for (int k = 0; k < nu; ++k)
    c.u[k] = 5 * uni(rng);
  return c;
}

// Checks d (environmentForwardDynamics' result for c) against the augmented identity
// ID(q, v, qdd) + J^T (f_ee + lambda v + f_g) = S^T u, with lambda and f_g from the frame's
// acceleration J qdd + Jdot v computed here by the kinematics; returns |f_g| [N].
double expectAugmentedIdentity(const Case& c, const RobotData& d, const std::string& what) {
  RobotData s(c.model);
  const int nv = c.model.nv();
  forwardKinematics(c.model, s, c.q, c.v);
  Eigen::MatrixXd jp(3, nv), jr(3, nv);
  frameJacobians(c.model, s, c.env.frame, jp, jr);
  const Eigen::Vector3d p = framePose(c.model, s, c.env.frame).translation;
  const Eigen::Vector3d a_p = jp * d.qdd + frameBiasAcceleration(c.model, s, c.env.frame).linear;
  const Eigen::Vector3d& dir = c.env.direction;
  const double lambda = c.env.mass * dir.dot(a_p) + c.env.damping * dir.dot(jp * c.v) +
                        c.env.stiffness * (dir.dot(p) - c.env.equilibrium) + c.env.static_force;
  EXPECT_NEAR(d.env_lambda, lambda, 1e-9) << what;
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - dir * dir.transpose();
  const Eigen::Vector3d guide =
      across * (c.env.guide_mass * a_p + c.env.guide_stiffness * (p - c.env.guide_anchor) +
                c.env.guide_damping * jp * c.v);
  EXPECT_LT((d.env_guide_force - guide).norm(), 1e-9) << what;
  Eigen::VectorXd lhs = inverseDynamics(c.model, s, c.q, c.v, d.qdd);
  lhs += jp.transpose() * (c.env.virtual_force + lambda * dir + guide);
  actuationForce(c.model, s, c.q, c.u, false);
  EXPECT_LT((lhs - s.actuation_force).norm(), 1e-9) << what;
  return guide.norm();
}

TEST(EnvironmentDynamics, SatisfiesAugmentedInverseDynamicsIdentity) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Case c = makeCase(seed);
    RobotData d(c.model);
    ASSERT_TRUE(environmentForwardDynamics(c.model, d, c.env, c.q, c.v, c.u));
    EXPECT_GT(expectAugmentedIdentity(c, d, "seed " + std::to_string(seed)), 1.0);  // the guide
  }
}

TEST(EnvironmentDynamics, ZeroEnvironmentIsTheRobotAlone) {
  Case c = makeCase(3);
  c.env.mass = c.env.damping = c.env.stiffness = c.env.static_force = 0.0;
  c.env.guide_mass = c.env.guide_stiffness = c.env.guide_damping = 0.0;
  c.env.virtual_force.setZero();
  RobotData a(c.model), b(c.model);
  ASSERT_TRUE(environmentForwardDynamics(c.model, a, c.env, c.q, c.v, c.u));
  ASSERT_TRUE(forwardDynamics(c.model, b, c.q, c.v, c.u));
  EXPECT_EQ(a.qdd, b.qdd);  // the same articulated-body pass with a zero load
}

// The derivatives start from the forward dynamics' pass: their qdd and lambda are its own bit for
// bit (the one-thread SLQ rollout takes its states from the interval models' stages).
TEST(EnvironmentDynamics, DerivativesTakeTheForwardDynamicsValuesBitForBit) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Case c = makeCase(seed);
    RobotData f(c.model), d(c.model);
    ASSERT_TRUE(environmentForwardDynamics(c.model, f, c.env, c.q, c.v, c.u));
    ASSERT_TRUE(environmentForwardDynamicsDerivatives(c.model, d, c.env, c.q, c.v, c.u));
    EXPECT_EQ(f.qdd, d.qdd) << seed;
    EXPECT_EQ(f.env_lambda, d.env_lambda) << seed;
    EXPECT_EQ(f.env_guide_force, d.env_guide_force) << seed;
  }
}

// The environment's frame on a dof without inertia, inside the tree (its first child starts
// that dof's articulated sums; the load joins them after): the augmented identity holds.
TEST(EnvironmentDynamics, FrameOnADofWithoutInertia) {
  RobotDescription desc = randomRobot(5, 4, true);
  desc.dofs[5].mass = 0.0;  // the first arm dof: a child of the base, parent of the others
  desc.dofs[5].inertia_com.setZero();
  for (size_t i = 6; i < desc.dofs.size(); ++i)
    desc.dofs[i].parent = 5;
  desc.frames.push_back(
      {"on_massless", 5, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.1, 0.2, 0.3)});
  Case c = makeCase(2);
  c.model = RobotModel(desc);
  c.env.frame = c.model.frameIndex("on_massless");
  ASSERT_FALSE(c.model.traits(5).has_inertia);
  ASSERT_TRUE(c.model.traits(5).children_start_sums);
  c.q.resize(c.model.nv());
  c.v.resize(c.model.nv());
  c.u.resize(c.model.nu());
  for (int i = 0; i < c.model.nv(); ++i)
    c.q[i] = 0.1 * i - 0.3, c.v[i] = 0.2 * i - 0.5;
  for (int k = 0; k < c.model.nu(); ++k)
    c.u[k] = k - 2.0;
  RobotData d(c.model);
  ASSERT_TRUE(environmentForwardDynamics(c.model, d, c.env, c.q, c.v, c.u));
  expectAugmentedIdentity(c, d, "frame on a dof without inertia");
}

// An environment frame fixed in the world (parent dof -1): the robot does not move it, so the
// environment exerts no force through J = 0 and lambda is its spring, static force and
// nothing of m, b; the derivatives are the robot's alone.
TEST(EnvironmentDynamics, FrameOnTheWorld) {
  Case c = makeCase(3);
  RobotDescription desc = randomRobot(3, 3 + 3 % 3, true);
  desc.frames.push_back({"world", -1, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.3, 0.1, 0.9)});
  c.model = RobotModel(desc);
  c.env.frame = c.model.frameIndex("world");
  RobotData d(c.model), r(c.model);
  ASSERT_TRUE(environmentForwardDynamics(c.model, d, c.env, c.q, c.v, c.u));
  expectAugmentedIdentity(c, d, "frame on the world");
  const double x = c.env.direction.dot(Eigen::Vector3d(0.3, 0.1, 0.9));
  EXPECT_NEAR(d.env_lambda, c.env.stiffness * (x - c.env.equilibrium) + c.env.static_force, 1e-12);
  ASSERT_TRUE(environmentForwardDynamicsDerivatives(c.model, d, c.env, c.q, c.v, c.u));
  ASSERT_TRUE(forwardDynamicsDerivatives(c.model, r, c.q, c.v, c.u));
  EXPECT_LT(relativeError(d.dqdd_dq(), r.dqdd_dq()), 1e-12);
  EXPECT_LT(relativeError(d.dqdd_dv(), r.dqdd_dv()), 1e-12);
  EXPECT_LT(relativeError(d.dqdd_du(), r.dqdd_du()), 1e-12);
}

TEST(EnvironmentDynamics, DerivativesMatchFiniteDifferences) {
  for (unsigned seed = 1; seed <= 15; ++seed) {
    const Case c = makeCase(seed);
    RobotData d(c.model), s(c.model);
    ASSERT_TRUE(environmentForwardDynamicsDerivatives(c.model, d, c.env, c.q, c.v, c.u));
    const auto fq = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      environmentForwardDynamics(c.model, s, c.env, x, c.v, c.u);
      return s.qdd;
    };
    const auto fv = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      environmentForwardDynamics(c.model, s, c.env, c.q, x, c.u);
      return s.qdd;
    };
    const auto fu = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      environmentForwardDynamics(c.model, s, c.env, c.q, c.v, x);
      return s.qdd;
    };
    EXPECT_LT(relativeError(d.dqdd_dq(), centralDifference(fq, c.q)), 1e-6) << "seed " << seed;
    EXPECT_LT(relativeError(d.dqdd_dv(), centralDifference(fv, c.v)), 1e-6) << "seed " << seed;
    EXPECT_LT(relativeError(d.dqdd_du(), centralDifference(fu, c.u)), 1e-6) << "seed " << seed;
  }
}

TEST(EnvironmentDynamics, RejectsNegativeMassAndNonUnitDirection) {
  Case c = makeCase(2);
  RobotData d(c.model);
  c.env.mass = -1.0;
  EXPECT_FALSE(environmentForwardDynamics(c.model, d, c.env, c.q, c.v, c.u));
  c.env.mass = 1.0;
  c.env.direction *= 2.0;
  EXPECT_FALSE(environmentForwardDynamics(c.model, d, c.env, c.q, c.v, c.u));
  c.env.direction.normalize();
  c.env.guide_damping = -1.0;
  EXPECT_FALSE(environmentForwardDynamics(c.model, d, c.env, c.q, c.v, c.u));
}

TEST(EnvironmentParameters, PackAndUnpackRoundTripEveryField) {
  EnvironmentParameters e;
  e.frame = 3;
  e.mass = 1.5;
  e.damping = 12.0;
  e.stiffness = 300.0;
  e.static_force = -4.0;
  e.equilibrium = 0.25;
  e.direction = Eigen::Vector3d(0.6, 0.0, 0.8);
  e.virtual_force = Eigen::Vector3d(1, -2, 3);
  e.guide_mass = 50;
  e.guide_stiffness = 2000;
  e.guide_damping = 400;
  e.guide_anchor = Eigen::Vector3d(0.7, -0.1, 0.9);
  Eigen::VectorXd packed = Eigen::VectorXd::Constant(kPackedEnvironmentSize, std::nan(""));
  packEnvironmentParameters(e, packed);
  ASSERT_TRUE(packed.allFinite());  // every slot written
  EnvironmentParameters back;
  back.frame = 7;
  unpackEnvironmentParameters(packed, back);
  EXPECT_EQ(back.frame, 7);
  EXPECT_EQ(back.mass, e.mass);
  EXPECT_EQ(back.damping, e.damping);
  EXPECT_EQ(back.stiffness, e.stiffness);
  EXPECT_EQ(back.static_force, e.static_force);
  EXPECT_EQ(back.equilibrium, e.equilibrium);
  EXPECT_EQ(back.direction, e.direction);
  EXPECT_EQ(back.virtual_force, e.virtual_force);
  EXPECT_EQ(back.guide_mass, e.guide_mass);
  EXPECT_EQ(back.guide_stiffness, e.guide_stiffness);
  EXPECT_EQ(back.guide_damping, e.guide_damping);
  EXPECT_EQ(back.guide_anchor, e.guide_anchor);
}

}  // namespace
}  // namespace aimpc::model
