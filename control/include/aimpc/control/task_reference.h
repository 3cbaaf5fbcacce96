// The reference of the controller's task (task_settings.h) for the MPC: the planning state x_ref
// (size nx; base upright, ball and arm as below) and the grasp-point position [m, world], as
// functions of the task time t [s] (0 = end of the settle phase), sampled into ocp::Reference
// knots every 0.05 s.
//   balance: x0 held;
//   drive:   the ball from x0 to `goal` on a quintic rest-to-rest blend in move_time;
//   reach:   the grasp point out by reach_offset and back on quintics, from reach_start;
//   push:    grasp point and ball move push_distance along interaction_direction on the
//            time-optimal rest-to-rest profile (tasks/time_optimal_profile.h);
//   door:    door angle from tasks::DoorTask's profile, the gripper on the estimated arc and the
//            ball on its own arc (DoorTask::ballPosition), from the grasp on; before it (with
//            door_handle_height) the grasp point rises or sinks to the handle's height on a
//            quintic in door_approach_time, the ball held;
//   lift:    the grasp point rises lift_height from lift_start on the time-optimal profile.
// The grasp-point reference starts where the measured grasp point is at the task start
// (rebaseEndEffector), the push's and door's ball reference where the ball is (rebaseBall).
// A robot without omniwheels (a fixed-base arm) keeps its start state as the state reference;
// its grasp-point reference moves as above. freeze(t) holds every reference at task time t (the
// controller's stop mode).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "aimpc/control/task_settings.h"
#include "aimpc/interaction/interaction_controller.h"
#include "aimpc/model/robot_model.h"
#include "aimpc/ocp/reference.h"
#include "aimpc/tasks/door_task.h"
#include "aimpc/tasks/time_optimal_profile.h"

namespace aimpc::control {

class TaskReference {
 public:
  // s, m and door (null unless the task is a door) must outlive the reference. x0: the planning
  // state at t = 0; ee0, ee_quat0: grasp-point position and orientation (w, x, y, z) at x0.
  TaskReference(const TaskSettings& s, const model::RobotModel& m, const Eigen::VectorXd& x0,
                const Eigen::Vector3d& ee0, const Eigen::Vector4d& ee_quat0,
                const tasks::DoorTask* door);

  // Door-angle reference [rad, rad/s, rad/s^2] at task time t (>= now, along the current plan).
  void doorAngle(double t, double& th, double& thd, double& thdd) const;
  // The task time of the current tick (the door plan starts there).
  void setNow(double task_time) { now_ = task_time; }

  void state(double t, Eigen::Ref<Eigen::VectorXd> x) const;
  Eigen::Vector3d eePosition(double t) const;
  const Eigen::Vector4d& eeQuaternion() const { return quat0_; }
  void rebaseEndEffector(const Eigen::Vector3d& ee) { ee0_ = ee; }
  void rebaseBall(const Eigen::Vector2d& ball);
  // Whether the grasp-point tracking error counts at task time t (reach: while it moves; push,
  // door, lift: the whole task).
  bool reaching(double t) const;
  // Whether the task's motion has ended at task time t (balance: at once; door: the profile
  // reached the target).
  bool motionDone(double t) const;
  // Holds every reference at task time t from now on.
  void freeze(double t) { frozen_ = t; }

  // What an interaction controller tracks at task time t: the desired grasp point p_d, its
  // velocity and, along the manipulation direction v, x_d, xdot_d, xddot_d; x0 = v^T (grasp point
  // at the task start); the scenario's guide. Push, lift: v = interaction_direction, rates by
  // central differences (1 ms) of the grasp-point reference. Door: v = the estimated arc's
  // tangent at the reference angle, the task frame [tangential, radial, vertical], exact rates.
  interaction::InteractionTask interactionTask(double t) const;

  // Knots every 0.05 s over absolute [t, t + span] into ref; the task time is t - offset.
  // Allocates only on the first call (or when span grows).
  void fill(double t, double offset, double span, ocp::Reference& ref);

 private:
  const TaskSettings& s_;
  const model::RobotModel& m_;
  Eigen::VectorXd x0_;
  Eigen::Vector3d ee0_;
  Eigen::Vector4d quat0_;
  const tasks::DoorTask* door_;
  std::optional<tasks::TimeOptimalProfile> lift_, push_;
  double now_ = 0.0;
  double frozen_ = std::numeric_limits<double>::infinity();
  std::vector<double> times_;
  std::vector<Eigen::VectorXd> states_, inputs_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Vector4d> quats_;
};

}  // namespace aimpc::control
