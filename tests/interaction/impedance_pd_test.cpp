// Impedance law (paper eq. 8, DESIGN.md eq. 6): closed forms in the world and in a door frame
// (compliant radially, stiff tangentially), invariance under a rotation of the whole scene, and
// rejection of bad gains, non-finite input and non-rotation task frames.
#include "aimpc/interaction/impedance_pd.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "allocation_counter.h"

namespace aimpc::interaction {
namespace {

// Door frame (task_frame.h) with tangent t = (cos theta, sin theta, 0): columns tangential,
// radial = z x t, vertical (world frame).
Eigen::Matrix3d doorFrame(double theta) {
  Eigen::Matrix3d r;
  r.col(0) << std::cos(theta), std::sin(theta), 0.0;
  r.col(1) << -std::sin(theta), std::cos(theta), 0.0;
  r.col(2) << 0.0, 0.0, 1.0;
  return r;
}

const Eigen::Vector3d kDoorStiffness(800.0, 50.0, 400.0);  // tangential stiff, radial compliant
const Eigen::Vector3d kDoorDamping(60.0, 5.0, 40.0);

TEST(ImpedancePd, ClosedFormInWorldAxes) {
  const ImpedancePd pd(Eigen::Vector3d(100.0, 200.0, 300.0), Eigen::Vector3d(10.0, 20.0, 30.0));
  const Eigen::Vector3d x_d(0.5, -0.2, 1.0), x(0.4, -0.1, 1.3);        // e = (0.1, -0.1, -0.3)
  const Eigen::Vector3d xdot_d(0.2, 0.0, -0.1), xdot(-0.3, 0.5, 0.1);  // edot = (0.5, -0.5, -0.2)
  Eigen::Vector3d f;
  ASSERT_TRUE(pd.force(x_d, xdot_d, x, xdot, Eigen::Matrix3d::Identity(), f));
  const Eigen::Vector3d expected(100.0 * 0.1 + 10.0 * 0.5, 200.0 * -0.1 + 20.0 * -0.5,
                                 300.0 * -0.3 + 30.0 * -0.2);
  EXPECT_LT((f - expected).cwiseAbs().maxCoeff(), 1e-12) << f.transpose();
  // zero error, zero force
  ASSERT_TRUE(pd.force(x, xdot, x, xdot, Eigen::Matrix3d::Identity(), f));
  EXPECT_EQ(f, Eigen::Vector3d::Zero());
}

TEST(ImpedancePd, DoorFrameStiffTangentiallyCompliantRadially) {
  const ImpedancePd pd(kDoorStiffness, kDoorDamping);
  const double theta = 0.6;  // [rad], a non-symmetric rotation: R != R^T
  const Eigen::Matrix3d r = doorFrame(theta);
  const Eigen::Vector3d tangential = r.col(0), radial = r.col(1);
  const Eigen::Vector3d x(0.7, -0.3, 1.0), zero = Eigen::Vector3d::Zero();
  Eigen::Vector3d f;

  // 1 cm behind the reference radially: 0.5 N, radially
  ASSERT_TRUE(pd.force(x + 0.01 * radial, zero, x, zero, r, f));
  EXPECT_LT((f - 0.5 * radial).norm(), 1e-12) << f.transpose();
  // 1 cm behind tangentially: 8 N, tangentially
  ASSERT_TRUE(pd.force(x + 0.01 * tangential, zero, x, zero, r, f));
  EXPECT_LT((f - 8.0 * tangential).norm(), 1e-12) << f.transpose();
  // a velocity error of 0.1 m/s along each axis: D_T / 10 along it
  ASSERT_TRUE(pd.force(x, 0.1 * (radial + tangential), x, zero, r, f));
  EXPECT_LT((f - 0.5 * radial - 6.0 * tangential).norm(), 1e-12) << f.transpose();
  // a world-x error: f = R diag(K_T) R^T e, the full (non-diagonal) world stiffness
  const Eigen::Vector3d e(0.02, 0.0, 0.0);
  ASSERT_TRUE(pd.force(x + e, zero, x, zero, r, f));
  const Eigen::Matrix3d k_world = r * kDoorStiffness.asDiagonal() * r.transpose();
  EXPECT_LT((f - k_world * e).norm(), 1e-12);
  EXPECT_GT(std::abs(f.y()), 1.0);  // the stiff tangential axis pulls sideways
}

TEST(ImpedancePd, InvariantUnderRotationOfTheScene) {
  const ImpedancePd pd(kDoorStiffness, kDoorDamping);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  auto vec = [&] { return Eigen::Vector3d(uni(rng), uni(rng), uni(rng)); };
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d x_d = vec(), xdot_d = vec(), x = vec(), xdot = vec();
    const Eigen::Matrix3d r = doorFrame(1.5 * uni(rng));
    const Eigen::Matrix3d q =
        Eigen::Quaterniond(uni(rng), uni(rng), uni(rng), uni(rng)).normalized().toRotationMatrix();
    Eigen::Vector3d f, f_rotated;
    ASSERT_TRUE(pd.force(x_d, xdot_d, x, xdot, r, f));
    ASSERT_TRUE(pd.force(q * x_d, q * xdot_d, q * x, q * xdot, q * r, f_rotated));
    EXPECT_LT((f_rotated - q * f).norm(), 1e-12 * (1.0 + f.norm()));
    // in task coordinates, the law is the diagonal one whatever the frame
    const Eigen::Vector3d f_task = r.transpose() * f;
    const Eigen::Vector3d expected = kDoorStiffness.cwiseProduct(r.transpose() * (x_d - x)) +
                                     kDoorDamping.cwiseProduct(r.transpose() * (xdot_d - xdot));
    EXPECT_LT((f_task - expected).norm(), 1e-12 * (1.0 + f.norm()));
  }
}

TEST(ImpedancePd, RejectsBadGains) {
  const Eigen::Vector3d ok(1.0, 2.0, 3.0);
  auto message = [](const Eigen::Vector3d& k, const Eigen::Vector3d& d) -> std::string {
    try {
      ImpedancePd pd(k, d);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(Eigen::Vector3d(1.0, -1.0, 3.0), ok).find("stiffness[1]"), std::string::npos);
  EXPECT_NE(message(ok, Eigen::Vector3d(std::nan(""), 0.0, 0.0)).find("damping[0]"),
            std::string::npos);
  EXPECT_NE(message(ok, Eigen::Vector3d(0.0, 0.0, INFINITY)).find("damping[2]"), std::string::npos);
  EXPECT_EQ(message(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), "");  // zero gains: fine
}

TEST(ImpedancePd, RejectsNonFiniteInputAndNonRotations) {
  const ImpedancePd pd(kDoorStiffness, kDoorDamping);
  const Eigen::Vector3d x(0.1, 0.2, 0.3), zero = Eigen::Vector3d::Zero();
  const Eigen::Matrix3d r = doorFrame(0.4);
  const Eigen::Vector3d sentinel(-7.0, -7.0, -7.0);
  Eigen::Vector3d f = sentinel;
  Eigen::Vector3d bad = x;
  bad[1] = std::nan("");
  EXPECT_FALSE(pd.force(bad, zero, x, zero, r, f));
  EXPECT_FALSE(pd.force(x, bad, x, zero, r, f));
  EXPECT_FALSE(pd.force(x, zero, bad, zero, r, f));
  EXPECT_FALSE(pd.force(x, zero, x, Eigen::Vector3d(0.0, INFINITY, 0.0), r, f));
  Eigen::Matrix3d r_bad = r;
  r_bad(0, 0) = std::nan("");
  EXPECT_FALSE(pd.force(x, zero, zero, zero, r_bad, f));
  EXPECT_FALSE(pd.force(x, zero, zero, zero, 1.01 * r, f));          // scaled
  EXPECT_FALSE(pd.force(x, zero, zero, zero, r + 1e-5 * r * r, f));  // not orthonormal
  Eigen::Matrix3d shear = Eigen::Matrix3d::Identity();
  shear(0, 1) = 1e-4;  // det 1, not orthonormal
  EXPECT_FALSE(pd.force(x, zero, zero, zero, r * shear, f));
  Eigen::Matrix3d reflection = r;
  reflection.col(2) *= -1.0;  // orthonormal, det -1
  EXPECT_FALSE(pd.force(x, zero, zero, zero, reflection, f));
  EXPECT_EQ(f, sentinel);  // untouched on failure
  // within the 1e-6 tolerance: accepted
  EXPECT_TRUE(pd.force(x, zero, zero, zero, (1.0 + 1e-8) * r, f));
}

TEST(ImpedancePd, ForceDoesNotAllocate) {
  const ImpedancePd pd(kDoorStiffness, kDoorDamping);
  const Eigen::Vector3d x(0.1, 0.2, 0.3), zero = Eigen::Vector3d::Zero();
  const Eigen::Matrix3d r = doorFrame(0.4);
  Eigen::Vector3d f;
  testing::AllocationScope scope;
  for (int i = 0; i < 100; ++i)
    ASSERT_TRUE(pd.force(x, zero, zero, zero, r, f));
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace aimpc::interaction
