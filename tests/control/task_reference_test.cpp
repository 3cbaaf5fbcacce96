// TaskReference (control/task_reference.h): each task's reference against its closed form: the
// drive's quintic reaches the goal at rest in move_time, the reach goes out and back, the push
// and lift follow the time-optimal rest-to-rest profile (duration d / v + v / a, bounded rate,
// rate = derivative of the position), the push's interaction task carries the profile's rate and
// acceleration along v, the knots are 0.05 s apart.
#include "aimpc/control/task_reference.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ballbot_fixture.h"

namespace aimpc::control {
namespace {

using testing::PlanningModel;

struct TaskWorld {
  PlanningModel p;
  TaskSettings s;
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(p.robot.nx());
  Eigen::Vector3d ee0{0.4, 0.0, 0.9};
  Eigen::Vector4d quat0{1.0, 0.0, 0.0, 0.0};
  // 0.5 m along (0.6, 0.8, 0) with 0.15 m/s and 0.3 m/s^2: trapezoidal, 3.83 s
  void push() {
    s.task = TaskType::kPush;
    s.push_distance = 0.5;
    s.push_max_velocity = 0.15;
    s.push_max_acceleration = 0.3;
    s.interaction_direction = Eigen::Vector3d(0.6, 0.8, 0.0);
  }
  int ix() const { return p.robot.omniwheels().dof_x; }
  int iy() const { return p.robot.omniwheels().dof_y; }
};

TEST(TaskReference, DriveReachesTheGoalAtRestInMoveTime) {
  TaskWorld u;
  u.s.task = TaskType::kDrive;
  u.s.goal = Eigen::Vector2d(1.0, -0.5);
  u.s.move_time = 4.0;
  u.x0[u.ix()] = 0.2;
  TaskReference ref(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  Eigen::VectorXd x(u.p.robot.nx());
  const int nv = u.p.robot.nv();
  ref.state(0.0, x);
  EXPECT_NEAR(x[u.ix()], 0.2, 1e-12);
  ref.state(2.0, x);  // the quintic's midpoint: half way, peak rate 15/8 distance / move_time
  EXPECT_NEAR(x[u.ix()], 0.6, 1e-12);
  EXPECT_NEAR(x[u.iy()], -0.25, 1e-12);
  EXPECT_NEAR(x[nv + u.ix()], 15.0 / 8.0 * 0.8 / 4.0, 1e-12);
  ref.state(4.0, x);
  EXPECT_NEAR(x[u.ix()], 1.0, 1e-12);
  EXPECT_NEAR(x[u.iy()], -0.5, 1e-12);
  EXPECT_NEAR(x[nv + u.ix()], 0.0, 1e-12);
  EXPECT_FALSE(ref.reaching(2.0));
}

TEST(TaskReference, ReachGoesOutAndBack) {
  TaskWorld u;
  u.s.task = TaskType::kReach;
  u.s.reach_offset = Eigen::Vector3d(0.3, 0.1, 0.0);
  u.s.reach_start = 1.0;
  u.s.reach_period = 6.0;
  TaskReference ref(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  EXPECT_LT((ref.eePosition(0.5) - u.ee0).norm(), 1e-12);
  EXPECT_LT((ref.eePosition(4.0) - (u.ee0 + u.s.reach_offset)).norm(), 1e-12);
  EXPECT_LT((ref.eePosition(2.5) - (u.ee0 + 0.5 * u.s.reach_offset)).norm(), 1e-12);
  EXPECT_LT((ref.eePosition(7.5) - u.ee0).norm(), 1e-12);
  EXPECT_TRUE(ref.reaching(3.0));
  EXPECT_FALSE(ref.reaching(7.5));
}

TEST(TaskReference, PushMovesGraspPointAndBallOnTheTimeOptimalProfile) {
  TaskWorld u;
  u.push();
  TaskReference ref(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  ref.rebaseBall(Eigen::Vector2d(0.1, 0.2));
  const double total = 0.5 / 0.15 + 0.15 / 0.3;  // trapezoidal: d / v + v / a
  const int nv = u.p.robot.nv();
  Eigen::VectorXd x(u.p.robot.nx()), xp(u.p.robot.nx()), xm(u.p.robot.nx());
  for (double t = -0.5; t < total + 1.0; t += 0.01) {
    ref.state(t, x);
    const Eigen::Vector3d shift = ref.eePosition(t) - u.ee0;
    // the ball moves with the grasp point, along v
    EXPECT_NEAR(x[u.ix()] - 0.1, shift.x(), 1e-12);
    EXPECT_NEAR(x[u.iy()] - 0.2, shift.y(), 1e-12);
    EXPECT_NEAR(shift.cross(u.s.interaction_direction).norm(), 0.0, 1e-12);
    const double rate = x.segment<2>(nv + u.ix()).norm();
    EXPECT_LE(rate, 0.15 + 1e-12);
    const double h = 1e-6;
    ref.state(t + h, xp);
    ref.state(t - h, xm);
    if (std::abs(t) > 2 * h) {
      EXPECT_NEAR(x[nv + u.ix()], (xp[u.ix()] - xm[u.ix()]) / (2 * h), 1e-6) << t;
    }
  }
  EXPECT_LT((ref.eePosition(total - 0.01) - u.ee0).norm(), 0.5 - 1e-6);
  EXPECT_NEAR((ref.eePosition(total) - u.ee0).norm(), 0.5, 1e-12);
  EXPECT_TRUE(ref.reaching(0.0));
}

TEST(TaskReference, PushInteractionTaskFollowsTheProfileAlongV) {
  TaskWorld u;
  u.push();
  TaskReference ref(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  const Eigen::Vector3d v = u.s.interaction_direction;
  // accelerating (t < 0.5 s), cruising, braking (total 3.83 s), done
  const double t[4] = {0.25, 2.0, 3.6, 5.0}, rate[4] = {0.075, 0.15, 0.3 * (3.8333333 - 3.6), 0};
  const double accel[4] = {0.3, 0.0, -0.3, 0.0};
  for (int i = 0; i < 4; ++i) {
    const interaction::InteractionTask it = ref.interactionTask(t[i]);
    EXPECT_EQ(it.direction, v);
    EXPECT_LT((it.p_d - ref.eePosition(t[i])).norm(), 1e-15);
    EXPECT_NEAR(it.x_d, v.dot(it.p_d), 1e-15);
    EXPECT_NEAR(it.xdot_d, rate[i], 1e-6) << t[i];
    EXPECT_LT((it.pdot_d - rate[i] * v).norm(), 1e-6) << t[i];
    EXPECT_NEAR(it.xddot_d, accel[i], 1e-6) << t[i];
    EXPECT_NEAR(it.x0, v.dot(u.ee0), 1e-15);
  }
}

// The mode machine's hold starts when the motion is done: at the profile's closed-form duration
// for the push (d / v + v / a), at the end of the out-and-back for the reach.
TEST(TaskReference, MotionIsDoneAtTheEndOfTheTasksProfile) {
  TaskWorld u;
  u.push();
  const TaskReference push(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  const double total = 0.5 / 0.15 + 0.15 / 0.3;
  EXPECT_FALSE(push.motionDone(total - 1e-3));
  EXPECT_TRUE(push.motionDone(total + 1e-3));
  u.s.task = TaskType::kReach;
  u.s.reach_start = 1.0;
  u.s.reach_period = 6.0;
  const TaskReference reach(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  EXPECT_FALSE(reach.motionDone(6.99));
  EXPECT_TRUE(reach.motionDone(7.0));
}

// freeze(t) (the controller's stop mode) holds every reference where it was at t, while the
// unfrozen reference goes on moving.
TEST(TaskReference, FreezeHoldsEveryReferenceAtTheFreezeTime) {
  TaskWorld u;
  u.push();
  TaskReference moving(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  TaskReference frozen(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  frozen.freeze(1.0);
  Eigen::VectorXd x1(u.p.robot.nx()), x3(u.p.robot.nx());
  EXPECT_EQ(frozen.eePosition(3.0), moving.eePosition(1.0));
  EXPECT_GT((moving.eePosition(3.0) - moving.eePosition(1.0)).norm(), 0.2);
  frozen.state(3.0, x3);
  moving.state(1.0, x1);
  EXPECT_EQ(x3, x1);
  EXPECT_GT(std::abs(x1[u.ix()] - u.x0[u.ix()]), 0.0) << "the ball had moved by t = 1 s";
}

TEST(TaskReference, LiftRisesFromLiftStartAndHolds) {
  TaskWorld u;
  u.s.task = TaskType::kLift;
  u.s.lift_height = 0.3;
  u.s.lift_start = 1.0;
  u.s.lift_max_velocity = 0.1;
  u.s.lift_max_acceleration = 0.2;
  TaskReference ref(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  const double total = 0.3 / 0.1 + 0.1 / 0.2;
  EXPECT_LT((ref.eePosition(1.0) - u.ee0).norm(), 1e-12);
  EXPECT_NEAR(ref.eePosition(1.0 + total / 2).z() - u.ee0.z(), 0.15, 1e-12);
  EXPECT_NEAR(ref.eePosition(1.0 + total).z() - u.ee0.z(), 0.3, 1e-12);
  EXPECT_NEAR(ref.eePosition(20.0).z() - u.ee0.z(), 0.3, 1e-12);
  ref.rebaseEndEffector(Eigen::Vector3d(0.5, 0.1, 0.8));
  EXPECT_LT((ref.eePosition(20.0) - Eigen::Vector3d(0.5, 0.1, 1.1)).norm(), 1e-12);
}

TEST(TaskReference, FillWritesKnotsEveryFiftyMilliseconds) {
  TaskWorld u;
  u.s.task = TaskType::kLift;
  TaskReference ref(u.s, u.p.robot, u.x0, u.ee0, u.quat0, nullptr);
  ocp::Reference r(u.p.robot.nx(), u.p.robot.nu(), 128);
  ref.fill(10.0, 2.0, 1.6, r);  // task time 8 s: the lift is done
  Eigen::VectorXd x(u.p.robot.nx());
  r.state(10.8, x);
  EXPECT_LT(x.norm(), 1e-12);  // x0 with the base upright
  EXPECT_EQ(r.size(), 33);     // ceil(1.6 / 0.05) + 1
  EXPECT_NEAR(r.position(10.8).z(), u.ee0.z() + u.s.lift_height, 1e-12);
  EXPECT_LT((r.quaternion(10.8) - u.quat0).norm(), 1e-12);
  ref.fill(3.0, 2.0, 1.6, r);  // task time 1 s: the lift starts
  EXPECT_NEAR(r.position(3.0).z(), u.ee0.z(), 1e-12);
  EXPECT_GT(r.position(3.6).z(), u.ee0.z() + 0.01);
}

}  // namespace
}  // namespace aimpc::control
