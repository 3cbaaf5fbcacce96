// What a robot's sensors give the controller each control tick (issue 10), the only input of
// control::WholeBodyController::update. A real ballbot, a simulator (sim/sensor_model.h) or a
// Python loop fills it; nothing in it is the truth state.
//
// Sizes follow the robot: `joint_*` has one entry per joint dof of the planning model that is
// not a base dof (the ballbot's arm: shoulder yaw, shoulder pitch, elbow; the fixed-base arm: its
// 4 joints), in the planning model's dof order; `joint_torque` one entry per input (nu: the
// ballbot's 3 wheel torques then its 3 arm torques). The wheel and IMU fields are read only for a
// robot with omniwheels (model::RobotModel::hasOmniwheels()).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aimpc::control {

struct SensorReadings {
  double time = 0.0;  // [s] when the readings were sampled (the controller's clock)
  // Joint encoders of the non-base joints (arm): angle [rad] and rate [rad/s].
  Eigen::VectorXd joint_position, joint_velocity;
  // Omniwheel encoders: wheel angle [rad], accumulated since power-on (any offset: only
  // differences are used), and wheel rate [rad/s]; positive as the wheel torque's sign
  // (model::OmniwheelDescription: phidot_i = (R_b / r_w) w_i . (R_WB^T omega_ball - omega_B^B)).
  Eigen::Vector3d wheel_angle = Eigen::Vector3d::Zero();
  Eigen::Vector3d wheel_rate = Eigen::Vector3d::Zero();
  // IMU on the base: orientation of the base frame in the world frame (R_WB, gravity-aligned:
  // world z up), and the base angular velocity in the base frame [rad/s].
  Eigen::Quaterniond imu_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d imu_angular_velocity = Eigen::Vector3d::Zero();
  // Measured actuator torques [N m] (wheel torques, joint torques), one per input.
  Eigen::VectorXd joint_torque;
  // Optional wrist force/torque sensor: the wrench the environment applies ON the robot at the
  // grasp frame, in the world frame: [force (N); torque (N m)].
  bool has_wrist_wrench = false;
  Eigen::Matrix<double, 6, 1> wrist_wrench = Eigen::Matrix<double, 6, 1>::Zero();
};

// Readings sized for a robot with `joints` non-base joints and `inputs` actuators, all zero.
inline SensorReadings makeSensorReadings(int joints, int inputs) {
  SensorReadings r;
  r.joint_position = Eigen::VectorXd::Zero(joints);
  r.joint_velocity = Eigen::VectorXd::Zero(joints);
  r.joint_torque = Eigen::VectorXd::Zero(inputs);
  return r;
}

}  // namespace aimpc::control
