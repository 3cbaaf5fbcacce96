// The planning state x = (q, qdot) from the sensor readings (issue 10; DESIGN.md section 4), as
// the real robot must compute it:
//   arm joints:     the encoders, as read;
//   base yaw, pitch, roll and their rates (ballbot): ZYX Euler angles of the IMU orientation
//                   (model::eulerZyxFromRotation, the convention of the planning model and of
//                   sim::BallbotTruthState), and the Euler rates from the IMU's body angular
//                   velocity through the inverse of the ZYX kinematic map,
//                   [yawdot, pitchdot, rolldot] = E_B(pitch, roll)^-1 omega_B^B
//                   (model::eulerZyxTerms). The yaw is kept continuous: the first estimate after
//                   reset() is in (-pi, pi], each later one within pi of the previous one (no
//                   2 pi jumps when the robot turns past +-pi; equal to the truth's atan2 yaw
//                   while |yaw| < pi);
//   ball x, y and their rates (ballbot): the omniwheel kinematics inverted under rolling without
//                   slip or spin. Each wheel turns at phidot = (R_b / r_w) W^T (R_WB^T omega_ball -
//                   omega_B^B) (W = wheel axes, model::RobotModel::wheelAxes()), so
//                   omega_ball = R_WB W^-T ((r_w / R_b) phidot + W^T omega_B^B)
//                              = R_WB W^-T (r_w / R_b) phidot + omega_B^W
//                   and the ball centre moves at (xdot, ydot) = R_b (omega_ball_y, -omega_ball_x)
//                   (only the horizontal components: a spin about the vertical is ignored).
//                   The position integrates the same map over each tick from the wheel-angle
//                   increments and the IMU orientations of the tick's two ends:
//                     Delta omega = (R_k + R_{k-1}) / 2 W^-T (r_w / R_b) (phi_k - phi_{k-1})
//                                   + log(R_k R_{k-1}^T)   (world-frame base rotation increment)
//                   so neither the encoder nor the IMU angle noise accumulates (their sums
//                   telescope), no time step is needed, and the gyro is not integrated.
// Frames: world z up (gravity-aligned); R_WB the base orientation; omega_B^B in the base frame.
// Units: m, rad, m/s, rad/s. Sizes: x has nx = 2 nv entries, q = x.head(nv), qdot = x.tail(nv).
// The start position of the ball is given (reset); the estimator only integrates from there.
// No allocation after construction. Non-finite readings (of the fields used: joint encoders and,
// with omniwheels, the wheel encoders and the IMU; a zero IMU quaternion counts as non-finite)
// and joint vectors of the wrong size leave the estimate unchanged and make update() return
// false. Nothing throws after construction.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "aimpc/control/sensor_readings.h"
#include "aimpc/model/robot_model.h"

namespace aimpc::control {

class StateEstimator {
 public:
  // The model must outlive the estimator.
  explicit StateEstimator(const model::RobotModel& model);

  // Starts the estimate: ball position (x, y) [m, world] (ignored without omniwheels) and the
  // first readings (wheel angles and IMU orientation taken as the reference for later
  // increments); state() is then the estimate at these readings. Unusable readings (see above)
  // leave the estimator not started (update() returns false until a good reset).
  void reset(const Eigen::Vector2d& ball_position, const SensorReadings& readings);
  // One tick: x (size nx) from the readings. False (x unchanged) on non-finite readings or when
  // reset() was not called.
  bool update(const SensorReadings& readings);

  const Eigen::VectorXd& state() const { return x_; }
  // Planning dof index of non-base joint i (the order of SensorReadings::joint_*).
  const std::vector<int>& jointDofs() const { return joint_dofs_; }

 private:
  // The estimate from `r` into x_ (position integrated from the last accepted readings when
  // `integrate`); false, x_ and the odometry memory untouched, when r is unusable.
  bool estimate(const SensorReadings& r, bool integrate);

  const model::RobotModel& model_;
  std::vector<int> joint_dofs_;
  Eigen::VectorXd x_;
  bool started_ = false;
  // ballbot odometry
  Eigen::Matrix3d wheel_to_ball_ = Eigen::Matrix3d::Zero();  // W^-T r_w / R_b [1]
  Eigen::Vector3d last_wheel_angle_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d last_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector2d ball_position_ = Eigen::Vector2d::Zero();  // [m], world
};

// The planning model's non-base joint dofs (those that are not ball x, y or base yaw, pitch,
// roll; all dofs without omniwheels), in dof order: the order of SensorReadings::joint_*.
std::vector<int> nonBaseJointDofs(const model::RobotModel& model);

}  // namespace aimpc::control
