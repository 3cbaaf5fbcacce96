// The simulator's sensors (issue 10): control::SensorReadings from the MuJoCo truth, the only
// thing the robot-side controller sees. For a truth model like models/truth/ballbot.xml (free
// ball "ball_free", base on the ball joint "base_ball", planning model with omniwheels):
//   IMU:            orientation = the base body's world orientation R_WB (what mj_kinematics
//                   puts in xquat), angular velocity = the base's angular velocity in the base
//                   frame omega_B^B [rad/s];
//   wheel encoders: rates synthesized from the TRUE ball angular velocity omega_ball (world; the
//                   free joint's, so any slip or spin shows) and the base's by the omniwheel
//                   formula phidot_i = (R_b / r_w) w_i . (R_WB^T omega_ball - omega_B^B)
//                   [rad/s] (w_i = model::RobotModel::wheelAxes() columns), angles = their
//                   trapezoidal integral over the steps since reset() [rad];
//   arm encoders:   the truth joints named as the planning model's non-base dofs
//                   (control::nonBaseJointDofs order) [rad, rad/s];
//   torques:        the applied inputs (planning input order, size nu) [N m].
// For a planning model without omniwheels only the joint encoders (every planning dof, by name)
// and the torques are filled; the wheel and IMU fields stay at their defaults.
// Everything is computed from qpos/qvel, so it is the current state also right after mj_step
// (whose xquat/cvel belong to the state before the step), and agrees with BallbotTruthState.
//
// Noise (SimProfile; zero-mean Gaussian from a std::mt19937_64 seeded with `seed`, so the
// readings are deterministic per seed; a zero standard deviation draws nothing): joint angles
// encoder_noise, joint rates encoder_rate_noise; IMU orientation R_WB exp(eta^) with
// eta ~ N(0, imu_angle_noise^2 I_3) in the base frame, IMU rate imu_rate_noise per axis; wheel
// angles wheel_angle_noise (white on the reported angle, the integral itself is exact), wheel
// rates wheel_rate_noise; torques as the former MeasurementModel::measureTorques: tau + bias +
// noise, the bias torque_bias with a fixed random sign per input (the generator's first draws,
// one std::uniform_int_distribution<int>(0, 1) per input at construction: the signs the former
// MeasurementModel drew for the same seed), the noise torque_noise. The wrist wrench is not sensed
// (has_wrist_wrench false). No allocation in sense() once `out` has the right sizes
// (makeReadings()).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "aimpc/control/sensor_readings.h"
#include "aimpc/model/robot_model.h"
#include "aimpc/sim/sim_profile.h"

namespace aimpc::sim {

class SensorModel {
 public:
  // Finds the truth joints (by name; throws MujocoError naming a missing or mistyped one). The
  // planning model must outlive the sensor model; `truth` is only read here.
  SensorModel(const mjModel* truth, const model::RobotModel& planning, const SimProfile& profile,
              unsigned seed);

  // Readings sized for the planning model (joints = control::nonBaseJointDofs, inputs = nu).
  control::SensorReadings makeReadings() const;

  // Starts the wheel encoders at the truth state `d`: wheel angles 0, the current wheel rates as
  // the start of the first trapezoid. Does not touch the noise generator.
  void reset(const mjData* d);
  // The readings of the truth state in `d` (call after every mj_step, or after mj_forward):
  // `dt` [s] is the time since the previous sense()/reset() (integrates the wheel angles),
  // `tau_applied` (size nu) the inputs applied in that step (the measured torques). `out` is
  // resized only when its sizes are wrong; out.time = d->time. Throws std::invalid_argument
  // when tau_applied has the wrong size.
  void sense(const mjModel* m, const mjData* d, double dt,
             const Eigen::Ref<const Eigen::VectorXd>& tau_applied, control::SensorReadings& out);

  // Noise-free truth, as of the last sense()/reset(): wheel angles [rad] and rates [rad/s].
  const Eigen::Vector3d& trueWheelAngle() const { return wheel_angle_; }
  const Eigen::Vector3d& trueWheelRate() const { return wheel_rate_; }
  // The torque bias per input [N m] (+-torque_bias).
  const Eigen::VectorXd& torqueBias() const { return bias_; }

 private:
  // Base orientation R_WB, base angular velocity omega_B^B and wheel rates of the state in d.
  void baseAndWheels(const mjData* d, Eigen::Quaterniond& q_wb, Eigen::Vector3d& omega_b,
                     Eigen::Vector3d& wheel_rate) const;
  double gauss(double sigma) { return sigma > 0.0 ? sigma * normal_(rng_) : 0.0; }

  const model::RobotModel& planning_;
  SimProfile profile_;
  bool ballbot_ = false;
  int ball_qpos_ = -1, ball_dof_ = -1, base_qpos_ = -1, base_dof_ = -1;
  Eigen::Quaterniond base_body_quat_ = Eigen::Quaterniond::Identity();  // base in the ball body
  Eigen::Matrix3d wheel_map_ = Eigen::Matrix3d::Zero();                 // (R_b / r_w) W^T
  // reading k <- truth joint (qpos, dof) address
  std::vector<int> joint_qpos_, joint_dof_;
  Eigen::Vector3d wheel_angle_ = Eigen::Vector3d::Zero(), wheel_rate_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd bias_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace aimpc::sim
