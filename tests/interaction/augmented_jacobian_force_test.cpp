// Augmented-Jacobian EE force (paper section IV.A, eqs. 18-19): exact recovery of a known EE
// force from tau_ext = J^T f whatever the base residuals, on random Jacobians and on the
// ballbot's grasp Jacobian; the sign convention (force ON the robot; lifting gives f_s > 0
// after the caller's negation); rejection of singular arm blocks, bad sizes and non-finite input.
// Redundant arms (more than 3 arm dofs, e.g. the fixed-base 4-joint arm with n_base = 0): exact
// recovery of a known EE force, the least-squares solution against independent solvers, and the
// same singularity check on the arm block.
#include "aimpc/interaction/augmented_jacobian_force.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/kinematics.h"
#include "allocation_counter.h"
#include "ballbot_fixture.h"

namespace aimpc::interaction {
namespace {

constexpr int kBase = 5, kDofs = 8;

// A random 3 x 8 Jacobian whose arm block has singular values in [0.2, ~2].
Eigen::MatrixXd randomJacobian(std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::MatrixXd j(3, kDofs);
  for (;;) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < kDofs; ++c)
        j(r, c) = uni(rng);
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(j.rightCols<3>());
    if (svd.singularValues()[2] > 0.2) return j;
  }
}

TEST(AugmentedJacobianForce, RecoversForceFromArmResidualsOnly) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::MatrixXd j = randomJacobian(rng);
    const Eigen::Vector3d f(20.0 * uni(rng), 20.0 * uni(rng), 20.0 * uni(rng));
    Eigen::VectorXd tau = j.transpose() * f;
    Eigen::Vector3d lambda;
    ASSERT_TRUE(augmentedJacobianForce(j, tau, kBase, lambda));
    EXPECT_LT((lambda - f).cwiseAbs().maxCoeff(), 1e-10)
        << lambda.transpose() << " vs " << f.transpose();
    // whatever else acts on the base (model error, ball friction, ...) changes nothing
    for (int i = 0; i < kBase; ++i)
      tau[i] += 100.0 * uni(rng);
    Eigen::Vector3d lambda_perturbed;
    ASSERT_TRUE(augmentedJacobianForce(j, tau, kBase, lambda_perturbed));
    EXPECT_EQ(lambda_perturbed, lambda);
    // ... while the arm residuals do
    tau[kBase + 1] += 1.0;
    ASSERT_TRUE(augmentedJacobianForce(j, tau, kBase, lambda_perturbed));
    EXPECT_GT((lambda_perturbed - lambda).norm(), 1e-3);
  }
}

// The full system [tau_base; lambda] = J_aug^-T tau_ext with the explicit n x n J_aug.
TEST(AugmentedJacobianForce, MatchesTheFullAugmentedSystem) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd j = randomJacobian(rng);
    Eigen::MatrixXd j_aug = Eigen::MatrixXd::Zero(kDofs, kDofs);
    j_aug.topLeftCorner(kBase, kBase).setIdentity();
    j_aug.bottomRows(3) = j;
    Eigen::VectorXd tau(kDofs);
    for (int i = 0; i < kDofs; ++i)
      tau[i] = 10.0 * uni(rng);
    const Eigen::VectorXd full = j_aug.transpose().fullPivLu().solve(tau);
    Eigen::Vector3d lambda;
    ASSERT_TRUE(augmentedJacobianForce(j, tau, kBase, lambda));
    EXPECT_LT((lambda - full.tail<3>()).cwiseAbs().maxCoeff(), 1e-10);
  }
}

// The ballbot's grasp-point Jacobian at random planning states (5 base dofs + 3 arm joints).
TEST(AugmentedJacobianForce, RecoversForceOnTheBallbotGraspJacobian) {
  testing::PlanningModel p;
  testing::RandomState random(17);
  const int grasp = p.robot.frameIndex("grasp");
  ASSERT_GE(grasp, 0);
  ASSERT_EQ(p.robot.nv(), kDofs);
  Eigen::MatrixXd jp(3, kDofs), jr(3, kDofs);
  int tested = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random.q(p.robot);
    model::forwardKinematics(p.robot, p.data, q);
    model::frameJacobians(p.robot, p.data, grasp, jp, jr);
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(jp.rightCols<3>());
    const Eigen::Vector3d f(5.0, -3.0, -19.62);
    Eigen::VectorXd tau = jp.transpose() * f;
    Eigen::Vector3d lambda;
    const bool ok = augmentedJacobianForce(jp, tau, kBase, lambda);
    EXPECT_EQ(ok, svd.singularValues()[2] >= 1e-3);
    if (!ok) continue;
    ++tested;
    EXPECT_LT((lambda - f).cwiseAbs().maxCoeff(), 1e-9 / svd.singularValues()[2]);
  }
  EXPECT_GT(tested, 15);
}

// DESIGN.md section 7: a 2 kg payload hangs from the EE. Gravity pulls the EE down: the force ON
// the robot is (0, 0, -m g), tau_ext = J^T (0, 0, -m g), and augmentedJacobianForce returns that
// force; the robot applies the opposite one, so along v = +z the filter's lambda is +m g (f_s > 0).
TEST(AugmentedJacobianForce, SignConventionForLifting) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd j = randomJacobian(rng);
  const Eigen::Vector3d weight_on_robot(0.0, 0.0, -2.0 * 9.81);
  Eigen::Vector3d lambda;
  ASSERT_TRUE(augmentedJacobianForce(j, j.transpose() * weight_on_robot, kBase, lambda));
  EXPECT_LT((lambda - weight_on_robot).norm(), 1e-10);
  const Eigen::Vector3d v = Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(v.dot(-lambda), 19.62, 1e-9);
}

TEST(AugmentedJacobianForce, RejectsSingularArmBlock) {
  std::mt19937 rng(8);
  Eigen::MatrixXd j = randomJacobian(rng);
  const Eigen::Vector3d sentinel(7.0, 7.0, 7.0);
  Eigen::Vector3d lambda = sentinel;
  // rank-2 arm block: third arm column = a combination of the other two
  j.col(kBase + 2) = 0.3 * j.col(kBase) - 1.2 * j.col(kBase + 1);
  EXPECT_FALSE(augmentedJacobianForce(j, Eigen::VectorXd::Ones(kDofs), kBase, lambda));
  // near-singular: smallest singular value ~1e-4 < 1e-3
  Eigen::MatrixXd j_near = j;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(j.rightCols<3>(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d s = svd.singularValues();
  s[2] = 1e-4;
  j_near.rightCols<3>() = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
  EXPECT_FALSE(augmentedJacobianForce(j_near, Eigen::VectorXd::Ones(kDofs), kBase, lambda));
  EXPECT_EQ(lambda, sentinel);
  // ... but accepted with a lower threshold
  EXPECT_TRUE(augmentedJacobianForce(j_near, Eigen::VectorXd::Ones(kDofs), kBase, lambda, 1e-5));
  // a singular base block does not matter
  Eigen::MatrixXd j_base = randomJacobian(rng);
  j_base.leftCols(kBase).setZero();
  EXPECT_TRUE(augmentedJacobianForce(j_base, Eigen::VectorXd::Ones(kDofs), kBase, lambda));
}

TEST(AugmentedJacobianForce, RejectsWrongSizesAndNonFiniteInput) {
  std::mt19937 rng(9);
  const Eigen::MatrixXd j = randomJacobian(rng);
  const Eigen::VectorXd tau = Eigen::VectorXd::Ones(kDofs);
  const Eigen::Vector3d sentinel(7.0, 7.0, 7.0);
  Eigen::Vector3d lambda = sentinel;
  EXPECT_FALSE(augmentedJacobianForce(j, Eigen::VectorXd::Ones(kDofs - 1), kBase, lambda));
  EXPECT_FALSE(augmentedJacobianForce(j, Eigen::VectorXd::Ones(kDofs + 1), kBase, lambda));
  EXPECT_FALSE(augmentedJacobianForce(j, tau, kBase + 1, lambda));  // 2 arm dofs
  EXPECT_FALSE(augmentedJacobianForce(j, tau, -1, lambda));
  EXPECT_FALSE(augmentedJacobianForce(Eigen::MatrixXd(j.topRows(2)), tau, kBase, lambda));
  EXPECT_FALSE(augmentedJacobianForce(Eigen::MatrixXd::Ones(6, kDofs), tau, kBase, lambda));
  Eigen::MatrixXd j_bad = j;
  j_bad(1, kBase) = std::nan("");
  EXPECT_FALSE(augmentedJacobianForce(j_bad, tau, kBase, lambda));
  j_bad = j;
  j_bad(0, 0) = INFINITY;  // in the base block, still rejected: the input is invalid
  EXPECT_FALSE(augmentedJacobianForce(j_bad, tau, kBase, lambda));
  Eigen::VectorXd tau_bad = tau;
  tau_bad[0] = std::nan("");
  EXPECT_FALSE(augmentedJacobianForce(j, tau_bad, kBase, lambda));
  EXPECT_FALSE(augmentedJacobianForce(j, tau, kBase, lambda, std::nan("")));
  EXPECT_FALSE(augmentedJacobianForce(j, tau, kBase, lambda, -1.0));
  EXPECT_EQ(lambda, sentinel);
  // arm-only robot (n_base = 0) is fine
  EXPECT_TRUE(augmentedJacobianForce(Eigen::MatrixXd(j.rightCols<3>()), tau.tail<3>(), 0, lambda));
  // 4 arm dofs (a redundant arm) are accepted too: least squares
  EXPECT_TRUE(augmentedJacobianForce(j, tau, kBase - 1, lambda));
}

// ---- redundant arms: n - n_base > 3 ----

// A random 3 x n Jacobian whose arm block (the last n_arm columns) has sigma_min > 0.2.
Eigen::MatrixXd randomRedundantJacobian(std::mt19937& rng, int n_base, int n_arm) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::MatrixXd j(3, n_base + n_arm);
  for (;;) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < j.cols(); ++c)
        j(r, c) = uni(rng);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j.rightCols(n_arm));
    if (svd.singularValues()[2] > 0.2) return j;
  }
}

struct RedundantCase {
  int n_base, n_arm;
};
constexpr RedundantCase kRedundantCases[] = {{0, 4}, {0, 7}, {5, 4}, {2, 6}};

TEST(AugmentedJacobianForce, RecoversKnownForceOnARedundantArm) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (const RedundantCase c : kRedundantCases) {
    for (int trial = 0; trial < 30; ++trial) {
      const Eigen::MatrixXd j = randomRedundantJacobian(rng, c.n_base, c.n_arm);
      const Eigen::Vector3d f(20.0 * uni(rng), 20.0 * uni(rng), 20.0 * uni(rng));
      Eigen::VectorXd tau = j.transpose() * f;
      Eigen::Vector3d lambda;
      ASSERT_TRUE(augmentedJacobianForce(j, tau, c.n_base, lambda));
      EXPECT_LT((lambda - f).cwiseAbs().maxCoeff(), 1e-10)
          << "n_base " << c.n_base << " n_arm " << c.n_arm << ": " << lambda.transpose() << " vs "
          << f.transpose();
      // the base residuals still change nothing
      for (int i = 0; i < c.n_base; ++i)
        tau[i] += 100.0 * uni(rng);
      Eigen::Vector3d lambda_perturbed;
      ASSERT_TRUE(augmentedJacobianForce(j, tau, c.n_base, lambda_perturbed));
      EXPECT_EQ(lambda_perturbed, lambda);
    }
  }
}

// tau_arm not in the range of J_arm^T: the result is the least-squares solution of
// J_arm^T lambda = tau_arm, compared with Eigen's SVD and complete orthogonal decomposition, and
// the residual is orthogonal to the range of J_arm^T (normal equations J_arm r = 0).
TEST(AugmentedJacobianForce, LeastSquaresSolutionOnARedundantArm) {
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (const RedundantCase c : kRedundantCases) {
    const int n = c.n_base + c.n_arm;
    for (int trial = 0; trial < 30; ++trial) {
      const Eigen::MatrixXd j = randomRedundantJacobian(rng, c.n_base, c.n_arm);
      Eigen::VectorXd tau(n);
      for (int i = 0; i < n; ++i)
        tau[i] = 10.0 * uni(rng);
      const Eigen::MatrixXd a = j.rightCols(c.n_arm).transpose();  // n_arm x 3
      const Eigen::VectorXd b = tau.tail(c.n_arm);
      const Eigen::Vector3d by_svd =
          a.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b);
      const Eigen::Vector3d by_cod = a.completeOrthogonalDecomposition().solve(b);
      Eigen::Vector3d lambda;
      ASSERT_TRUE(augmentedJacobianForce(j, tau, c.n_base, lambda));
      EXPECT_LT((lambda - by_svd).cwiseAbs().maxCoeff(), 1e-10)
          << lambda.transpose() << " vs " << by_svd.transpose();
      EXPECT_LT((lambda - by_cod).cwiseAbs().maxCoeff(), 1e-10);
      const Eigen::VectorXd residual = a * lambda - b;
      EXPECT_GT(residual.norm(), 1e-3);  // really overdetermined: no exact solution
      EXPECT_LT((a.transpose() * residual).norm(), 1e-10);
      // any other lambda leaves a larger residual
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d other = lambda;
        other[k] += 1e-3;
        EXPECT_GT((a * other - b).norm(), residual.norm());
      }
    }
  }
}

// A redundant arm whose extra column is zero (whatever its residual) gives the square solution of
// the other three arm columns.
TEST(AugmentedJacobianForce, ZeroExtraColumnGivesTheSquareSolution) {
  std::mt19937 rng(33);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd j3 = randomJacobian(rng);
    Eigen::VectorXd tau3(kDofs);
    for (int i = 0; i < kDofs; ++i)
      tau3[i] = 10.0 * uni(rng);
    // insert a zero column (with any residual) in front of the arm block: 4 arm dofs
    Eigen::MatrixXd j4(3, kDofs + 1);
    j4 << j3.leftCols(kBase), Eigen::Vector3d::Zero(), j3.rightCols<3>();
    Eigen::VectorXd tau4(kDofs + 1);
    tau4 << tau3.head(kBase), 5.0 * uni(rng), tau3.tail<3>();
    Eigen::Vector3d lambda3, lambda4;
    ASSERT_TRUE(augmentedJacobianForce(j3, tau3, kBase, lambda3));
    ASSERT_TRUE(augmentedJacobianForce(j4, tau4, kBase, lambda4));
    EXPECT_LT((lambda4 - lambda3).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + lambda3.norm()));
  }
}

TEST(AugmentedJacobianForce, RejectsSingularRedundantArmBlock) {
  std::mt19937 rng(34);
  const int n_arm = 4, n = n_arm;
  const Eigen::Vector3d sentinel(7.0, 7.0, 7.0);
  Eigen::Vector3d lambda = sentinel;
  const Eigen::VectorXd tau = Eigen::VectorXd::Ones(n);
  // rank 2: every column in the same plane (a planar arm: no force along the plane normal)
  Eigen::MatrixXd j = randomRedundantJacobian(rng, 0, n_arm);
  j.row(2) = 0.5 * j.row(0) - 2.0 * j.row(1);
  EXPECT_FALSE(augmentedJacobianForce(j, tau, 0, lambda));
  // near-singular: sigma_min 1e-4 < 1e-3, accepted with a threshold of 1e-5
  Eigen::MatrixXd j_near = randomRedundantJacobian(rng, 0, n_arm);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j_near, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::Vector3d s = svd.singularValues();
  s[2] = 1e-4;
  j_near = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
  EXPECT_FALSE(augmentedJacobianForce(j_near, tau, 0, lambda));
  EXPECT_EQ(lambda, sentinel);
  ASSERT_TRUE(augmentedJacobianForce(j_near, tau, 0, lambda, 1e-5));
  const Eigen::Vector3d expected =
      j_near.transpose().jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(tau);
  EXPECT_LT((lambda - expected).norm(), 1e-6 * expected.norm());
  // just above the threshold is accepted, just below rejected (sigma_min from the Gram matrix)
  s[2] = 2e-3;
  const Eigen::MatrixXd j_edge = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
  EXPECT_TRUE(augmentedJacobianForce(j_edge, tau, 0, lambda, 1.99e-3));
  EXPECT_FALSE(augmentedJacobianForce(j_edge, tau, 0, lambda, 2.01e-3));
  // a singular base block does not matter
  Eigen::MatrixXd j_base = randomRedundantJacobian(rng, kBase, n_arm);
  j_base.leftCols(kBase).setZero();
  EXPECT_TRUE(augmentedJacobianForce(j_base, Eigen::VectorXd::Ones(kBase + n_arm), kBase, lambda));
}

TEST(AugmentedJacobianForce, RejectsFewerThanThreeArmDofs) {
  std::mt19937 rng(35);
  const Eigen::MatrixXd j = randomRedundantJacobian(rng, 0, 6);
  const Eigen::VectorXd tau = Eigen::VectorXd::Ones(6);
  const Eigen::Vector3d sentinel(7.0, 7.0, 7.0);
  Eigen::Vector3d lambda = sentinel;
  for (int n_base : {4, 5, 6, 7})  // 2, 1, 0 and -1 arm dofs
    EXPECT_FALSE(augmentedJacobianForce(j, tau, n_base, lambda)) << "n_base " << n_base;
  EXPECT_FALSE(augmentedJacobianForce(Eigen::MatrixXd(j.leftCols(2)), tau.head(2), 0, lambda));
  EXPECT_FALSE(augmentedJacobianForce(Eigen::MatrixXd(3, 0), Eigen::VectorXd(0), 0, lambda));
  EXPECT_EQ(lambda, sentinel);
  for (int n_base : {0, 1, 2, 3})  // 6, 5, 4 and 3 arm dofs
    EXPECT_TRUE(augmentedJacobianForce(j, tau, n_base, lambda)) << "n_base " << n_base;
}

TEST(AugmentedJacobianForce, RedundantArmDoesNotAllocate) {
  std::mt19937 rng(36);
  const Eigen::MatrixXd j = randomRedundantJacobian(rng, 0, 4);
  const Eigen::VectorXd tau = Eigen::VectorXd::Ones(4);
  const Eigen::MatrixXd j_big = randomRedundantJacobian(rng, 5, 20);
  const Eigen::VectorXd tau_big = Eigen::VectorXd::Ones(25);
  Eigen::Vector3d lambda;
  testing::AllocationScope scope;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(augmentedJacobianForce(j, tau, 0, lambda));
    ASSERT_TRUE(augmentedJacobianForce(j_big, tau_big, 5, lambda));
  }
  EXPECT_EQ(scope.count(), 0u);
}

TEST(AugmentedJacobianForce, DoesNotAllocate) {
  std::mt19937 rng(10);
  const Eigen::MatrixXd j = randomJacobian(rng);
  const Eigen::VectorXd tau = Eigen::VectorXd::Ones(kDofs);
  Eigen::Vector3d lambda;
  testing::AllocationScope scope;
  for (int i = 0; i < 100; ++i)
    ASSERT_TRUE(augmentedJacobianForce(j, tau, kBase, lambda));
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace aimpc::interaction
