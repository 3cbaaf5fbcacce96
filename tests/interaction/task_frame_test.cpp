// The task frame of the PD gains (task_frame.h): a rotation with v first, radial horizontal,
// vertical = z for a horizontal v, the door's [t, z x t, z], a lift's vertical v, bad input.
#include "aimpc/interaction/task_frame.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace aimpc::interaction {
namespace {

void expectRotation(const Eigen::Matrix3d& r) {
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

TEST(TaskFrame, HorizontalDirectionGivesTangentRadialAndWorldVertical) {
  for (double yaw : {0.0, 0.4, 2.0, -2.9}) {
    const Eigen::Vector3d t(std::cos(yaw), std::sin(yaw), 0.0);
    Eigen::Matrix3d r;
    ASSERT_TRUE(taskFrameAlong(3.0 * t, r));  // any length
    expectRotation(r);
    EXPECT_LT((r.col(kTangential) - t).norm(), 1e-12);
    // z x t by hand: (-t_y, t_x, 0)
    EXPECT_LT((r.col(kRadial) - Eigen::Vector3d(-t.y(), t.x(), 0.0)).norm(), 1e-12);
    EXPECT_LT((r.col(kVertical) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  }
}

TEST(TaskFrame, TiltedAndVerticalDirections) {
  Eigen::Matrix3d r;
  const Eigen::Vector3d tilted = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  ASSERT_TRUE(taskFrameAlong(tilted, r));
  expectRotation(r);
  EXPECT_LT((r.col(kRadial) - Eigen::Vector3d::UnitY()).norm(), 1e-12);  // still horizontal
  ASSERT_TRUE(taskFrameAlong(Eigen::Vector3d::UnitZ(), r));                // a lift
  expectRotation(r);
  EXPECT_LT((r.col(kTangential) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((r.col(kRadial) + Eigen::Vector3d::UnitY()).norm(), 1e-12);  // x cross z = -y
}

TEST(TaskFrame, RejectsZeroAndNonFiniteDirections) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Constant(7.0);
  EXPECT_FALSE(taskFrameAlong(Eigen::Vector3d::Zero(), r));
  EXPECT_FALSE(
      taskFrameAlong(Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0), r));
  EXPECT_EQ(r, Eigen::Matrix3d::Constant(7.0));
}

}  // namespace
}  // namespace aimpc::interaction
