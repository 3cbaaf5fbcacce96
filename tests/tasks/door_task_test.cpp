// DoorTask: the references lie on the estimated arc and are consistent with each other (velocity
// and acceleration equal finite differences of the position along the profile), the task frame
// is a rotation with v first, the ball arc keeps the grasp offset, and the angle reference is
// the time-optimal profile to the target.
#include "aimpc/tasks/door_task.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace aimpc::tasks {
namespace {

DoorTask started(double replan_time_constant = 1.0) {
  DoorTaskSettings s;
  s.target = 70.0 * M_PI / 180.0;
  s.replan_time_constant = replan_time_constant;
  DoorTask task(s);
  task.start(Eigen::Vector3d(0.4, 0.0, 1.16), Eigen::Vector2d(0.07, 0.0));
  return task;
}

TEST(DoorTask, ReferencesStartAtTheGraspAndFollowTheArc) {
  const DoorTask task = started();
  EXPECT_LT((task.gripperPosition(0.0) - Eigen::Vector3d(0.4, 0.0, 1.16)).norm(), 1e-12);
  // hinge on the left at the nominal radius: handle(theta) = c + r [sin, -cos]
  const double th = 0.6;
  const Eigen::Vector3d expected(0.4 + 0.75 * std::sin(th), 0.75 - 0.75 * std::cos(th), 1.16);
  EXPECT_LT((task.gripperPosition(th) - expected).norm(), 1e-12);
  EXPECT_LT((task.ballPosition(th) - (expected.head<2>() - Eigen::Vector2d(0.33, 0.0))).norm(),
            1e-12);
}

TEST(DoorTask, VelocityAndAccelerationAreDerivativesOfThePosition) {
  const DoorTask task = started();
  const double th = 0.5, rate = 0.2, acc = 0.1, h = 1e-5;
  // theta(t) = th + rate t + acc t^2 / 2 around t = 0
  const auto p = [&](double t) { return task.gripperPosition(th + rate * t + 0.5 * acc * t * t); };
  const Eigen::Vector3d v_fd = (p(h) - p(-h)) / (2 * h);
  const Eigen::Vector3d a_fd = (p(h) - 2 * p(0) + p(-h)) / (h * h);
  EXPECT_LT((task.gripperVelocity(th, rate) - v_fd).norm(), 1e-8);
  EXPECT_LT((task.gripperAcceleration(th, rate, acc) - a_fd).norm(), 1e-4);
  EXPECT_LT((task.ballVelocity(th, rate) - v_fd.head<2>()).norm(), 1e-8);
}

TEST(DoorTask, ClosedDoorOpensAlongItsNormal) {
  const DoorTask task = started();
  EXPECT_NEAR(task.direction(0.0).x(), 1.0, 1e-12);         // the closed door opens along +x
  EXPECT_NEAR(task.direction(0.5 * M_PI).y(), 1.0, 1e-12);  // toward the hinge at 90 deg
}

TEST(DoorTask, AngleReferenceIsTheTimeOptimalProfile) {
  DoorTask task = started(0.0);  // one fixed plan
  const auto plan = TimeOptimalProfile::plan(0.0, 0.0, 70.0 * M_PI / 180.0, 0.25, 0.25);
  ASSERT_TRUE(plan.has_value());
  const Eigen::Vector3d grasp(0.4, 0.0, 1.16);
  double t = 0.0;
  for (int k = 0; k < 3000; ++k) {
    double th, v, a;
    plan->sample(t, th, v, a);
    task.update(0.002, task.gripperPosition(th));  // the door follows its reference exactly
    t += 0.002;
    plan->sample(t, th, v, a);
    ASSERT_NEAR(task.desiredAngle(), th, 1e-9) << t;
  }
  EXPECT_NEAR(task.desiredAngle(), 70.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(task.estimatedAngle(), task.desiredAngle(), 0.01);
  EXPECT_FALSE(task.update(0.002, Eigen::Vector3d(NAN, 0.0, 1.0)));  // skipped, no crash
}

TEST(DoorTask, ReferenceWaitsForADoorThatLags) {
  // paper IV.B: the profile re-plans from the door measurement. A door that moves at 60 % of
  // the reference's rate pulls the reference back (the fixed plan would run away) and the
  // remaining time grows.
  DoorTask pulled = started(), fixed = started(0.0);
  double door = 0.0;
  for (int k = 0; k < 2000; ++k) {
    double th, rate, acc;
    pulled.angleAhead(0.0, th, rate, acc);
    door += 0.6 * rate * 0.002;
    ASSERT_TRUE(pulled.update(0.002, pulled.gripperPosition(door)));
    fixed.update(0.002, fixed.gripperPosition(0.6 * fixed.desiredAngle()));
  }
  const double lag_pulled = pulled.desiredAngle() - pulled.estimatedAngle();
  const double lag_fixed = fixed.desiredAngle() - fixed.estimatedAngle();
  EXPECT_GT(lag_pulled, 0.0);  // still ahead: the door is driven on
  EXPECT_LT(lag_pulled, 0.5 * lag_fixed) << lag_pulled << " vs " << lag_fixed;
  EXPECT_GT(pulled.remainingTime(), fixed.remainingTime() + 0.5);
  EXPECT_NEAR(pulled.estimatedAngle(), door, 0.01);
  DoorTaskSettings bad;
  bad.replan_time_constant = -1.0;
  EXPECT_THROW(DoorTask{bad}, std::invalid_argument);
}

TEST(DoorTask, RejectsBadSettings) {
  DoorTaskSettings s;
  s.nominal_radius = -1.0;
  EXPECT_THROW(DoorTask{s}, std::invalid_argument);
  s = DoorTaskSettings{};
  s.max_rate = 0.0;
  EXPECT_THROW(DoorTask{s}, std::invalid_argument);
}

}  // namespace
}  // namespace aimpc::tasks
