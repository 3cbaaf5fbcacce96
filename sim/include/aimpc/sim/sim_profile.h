// Simulation profiles (issue 4; the paper's Gazebo "sim" and physical "hardware" cases):
// what the controller's measurements and actuators get wrong. `sim` is perfect. `hardware` is
// the hardware-like case; its values are our estimates of a real ballbot's sensors (est.):
//   base_mass_scale 1.05, base_com_offset (0.01, 0, 0) m  -- the truth base is 5 % heavier and
//       its COM 1 cm further forward than the planning model believes;
//   encoder_noise 2e-4 rad, encoder_rate_noise 0.01 rad/s  (arm joint encoders);
//   imu_angle_noise 1e-3 rad, imu_rate_noise 5e-3 rad/s    (base orientation and rates);
//   wheel_angle_noise 6.8e-3 rad, wheel_rate_noise 0.068 rad/s (omniwheel encoders, read by
//       SensorModel; white noise on the reported angle, so it does not accumulate: about
//       5e-4 m and 5e-3 m/s at the estimated ball, see below);
//   torque_noise 0.05 N m, torque_bias 0.1 N m              (measured actuator torques);
//   actuation_latency_ticks 1                               (commands act one tick late).
// Noise is zero-mean Gaussian (standard deviations as given), drawn from the run's seeded
// generator; the bias has one fixed random sign per actuator. The IMU angle noise is a random
// rotation R_noise = exp(eta^), eta ~ N(0, imu_angle_noise^2 I_3) in the base frame.
//
// Wheel-encoder values: the estimator (control::StateEstimator) inverts
// omega_ball = R_WB W^-T ((r_w / R_b) phidot + W^T omega_B^B) and (xdot, ydot) =
// R_b (omega_ball_y, -omega_ball_x). Independent noise sigma on each of the 3 wheels gives
// cov(omega_ball) = (r_w / R_b)^2 sigma^2 R_WB (W W^T)^-1 R_WB^T. For three wheels 120 deg apart,
// w_i = [-cos a cos b_i, -cos a sin b_i, sin a], W W^T = diag(3/2 cos^2 a, 3/2 cos^2 a,
// 3 sin^2 a) (diag(3/4, 3/4, 3/2) at a = 45 deg): its horizontal block is isotropic (any yaw;
// a base tilt theta mixes in the smaller vertical variance: at most -theta^2 / 2 relative).
// Per horizontal axis the ball-centre noise is therefore
//   sigma_xy = R_b (r_w / R_b) sqrt(2/3) / cos(a) sigma = 1.1547 r_w sigma = 0.0739 m/rad sigma
// (R_b cancels; r_w = 0.064 m, a = 45 deg). For a ball noise of 5e-4 m and 5e-3 m/s:
// wheel_angle_noise = 5e-4 / 0.0739 = 6.8e-3 rad, wheel_rate_noise = 5e-3 / 0.0739 = 0.068 rad/s
// (0.39 deg and 3.9 deg/s: a low-resolution encoder with a differentiated rate). The angle noise
// is white on the reported (accumulated) angle, so the estimated position is off by
// 0.0739 m/rad (e_now - e_reset): bounded, not a random walk.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace aimpc::sim {

struct SimProfile {
  std::string name = "sim";
  double base_mass_scale = 1.0;
  Eigen::Vector3d base_com_offset = Eigen::Vector3d::Zero();  // [m], base frame
  double encoder_noise = 0.0, encoder_rate_noise = 0.0;
  double imu_angle_noise = 0.0, imu_rate_noise = 0.0;
  double wheel_angle_noise = 0.0, wheel_rate_noise = 0.0;  // [rad], [rad/s]
  double torque_noise = 0.0, torque_bias = 0.0;
  int actuation_latency_ticks = 0;
};

// A scenario's changes to the selected profile (its `profile:` section): every set field
// replaces the profile's value (same units as SimProfile); unset fields keep it.
struct SimProfileOverrides {
  std::optional<double> base_mass_scale;
  std::optional<Eigen::Vector3d> base_com_offset;
  std::optional<double> encoder_noise, encoder_rate_noise, imu_angle_noise, imu_rate_noise;
  std::optional<double> wheel_angle_noise, wheel_rate_noise;
  std::optional<double> torque_noise, torque_bias;
  std::optional<int> actuation_latency_ticks;
};

// "sim" or "hardware"; throws std::invalid_argument naming the profile otherwise.
SimProfile simProfile(const std::string& name);
// The profile with the overrides applied (its name gains "+scenario" when any is set).
SimProfile applyOverrides(SimProfile profile, const SimProfileOverrides& overrides);

}  // namespace aimpc::sim
