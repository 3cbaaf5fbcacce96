// The door-opening task of the paper (section IV.B): references for the MPC and the interaction
// controller from the door EKF (door_ekf.h) and the time-optimal door-angle profile
// (time_optimal_profile.h), re-planned every control tick from the EKF's estimated angle and rate
// (bounded: ProfileReplanner::stepToward, time constant replan_time_constant).
//   theta_d(t):  the profile from the closed door (0 rad) to `target`, |thetadot_d| <= max_rate,
//                |thetaddot_d| <= max_acceleration;
//   gripper:     p_d = [c^ + r^ u(theta_d), z0] on the ESTIMATED arc (hinge c^, radius r^),
//                pdot_d = r^ thetadot_d t(theta_d), pddot_d = r^ (thetaddot_d t - thetadot_d^2 u);
//   v:           the arc tangent t(theta_d) (unit, world, z = 0), the manipulation direction;
//   task frame:  interaction::taskFrameAlong(t) = [t, z x t, z] (tangential, radial, vertical);
//   ball:        (option ball_arc) the handle's arc shifted by the ball-to-grasp offset at the
//                grasp, b_d = p_d,xy - offset0, so that the base follows the door through the
//                frame (the paper's heavy door); otherwise the ball holds its start.
// u(theta) is the leaf direction hinge -> handle, t = du/dtheta (door_ekf.h). Units: m, rad, s.
// No MuJoCo, no allocation after construction.
#pragma once

#include <Eigen/Core>

#include "aimpc/tasks/door_ekf.h"
#include "aimpc/tasks/time_optimal_profile.h"

namespace aimpc::tasks {

struct DoorTaskSettings {
  double target = 70.0 * 3.14159265358979323846 / 180.0;  // [rad], > 0
  double max_rate = 0.25;                                 // [rad/s], > 0
  double max_acceleration = 0.25;                         // [rad/s^2], > 0
  double nominal_radius = 0.75;                           // the EKF's prior radius [m]
  int hinge_side = +1;                                    // +1 hinge left of the opening dir.
  Eigen::Vector2d opening_direction = Eigen::Vector2d::UnitX();  // world xy at theta = 0
  // the EKF's yaw prior (DoorEkf::Prior): direction_from_motion [m] (0 = opening_direction is
  // the door's normal), yaw_std [rad]
  double direction_from_motion = 0.0;
  double yaw_std = 1e-6;
  bool ball_arc = true;
  // [s], >= 0: every tick the profile re-plans from its reference pulled toward the EKF's angle
  // and rate with this time constant (ProfileReplanner::stepToward); 0 = from the previous
  // reference only, one fixed time plan.
  double replan_time_constant = 1.0;
  DoorEkf::Settings ekf;
};

class DoorTask {
 public:
  // Throws std::invalid_argument naming a bad setting.
  explicit DoorTask(const DoorTaskSettings& settings);

  // The grasp: the measured grasp point [m, world] and ball position [m, world xy]. Resets the
  // EKF (prior from the grasp) and the profile (at rest at 0).
  void start(const Eigen::Vector3d& grasp, const Eigen::Vector2d& ball);
  // One control tick of dt [s] with the measured grasp point: EKF step, then the profile steps
  // and re-plans. False when the measurement was skipped (non-finite) or dt is invalid; the
  // references stay usable.
  bool update(double dt, const Eigen::Vector3d& grasp_measured);

  // The door-angle reference `ahead` [s] from now along the current plan (0 = now).
  void angleAhead(double ahead, double& theta, double& rate, double& acceleration) const;
  double desiredAngle() const { return replanner_.position(); }        // [rad]
  double remainingTime() const { return replanner_.remainingTime(); }  // [s]
  double estimatedAngle() const { return ekf_.angle(); }               // [rad]

  // References at a door angle theta [rad] with its rate [rad/s] and acceleration [rad/s^2].
  Eigen::Vector3d gripperPosition(double theta) const;
  Eigen::Vector3d gripperVelocity(double theta, double rate) const;
  Eigen::Vector3d gripperAcceleration(double theta, double rate, double acceleration) const;
  Eigen::Vector2d ballPosition(double theta) const;
  Eigen::Vector2d ballVelocity(double theta, double rate) const;
  Eigen::Vector3d direction(double theta) const;  // v = t(theta), unit

  const DoorEkf& ekf() const { return ekf_; }
  const DoorTaskSettings& settings() const { return settings_; }
  bool started() const { return started_; }

 private:
  DoorTaskSettings settings_;
  DoorEkf ekf_;
  ProfileReplanner replanner_;
  double height_ = 0.0;
  Eigen::Vector2d ball_offset_ = Eigen::Vector2d::Zero(), ball_start_ = Eigen::Vector2d::Zero();
  bool started_ = false;
};

}  // namespace aimpc::tasks
