// Simulation profiles (issue 4; the paper's Gazebo "sim" and physical "hardware" cases):
// what the controller's measurements and actuators get wrong. `sim` is perfect. `hardware` is
// the hardware-like case; its values are our estimates of a real ballbot's sensors (est.):
//   base_mass_scale 1.05, base_com_offset (0.01, 0, 0) m  -- the truth base is 5 % heavier and
//       its COM 1 cm further forward than the planning model believes;
//   encoder_noise 2e-4 rad, encoder_rate_noise 0.01 rad/s  (arm joint encoders);
//   imu_angle_noise 1e-3 rad, imu_rate_noise 5e-3 rad/s    (base orientation and rates);
//   odometry_position_noise 5e-4 m, odometry_velocity_noise 5e-3 m/s (ball from wheel odometry);
//   torque_noise 0.05 N m, torque_bias 0.1 N m              (measured actuator torques);
//   actuation_latency_ticks 1                               (commands act one tick late).
// Noise is zero-mean Gaussian (standard deviations as given), drawn from the run's seeded
// generator; the bias has one fixed random sign per actuator.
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
  double odometry_position_noise = 0.0, odometry_velocity_noise = 0.0;
  double torque_noise = 0.0, torque_bias = 0.0;
  int actuation_latency_ticks = 0;
};

// A scenario's changes to the selected profile (its `profile:` section): every set field
// replaces the profile's value (same units as SimProfile); unset fields keep it.
struct SimProfileOverrides {
  std::optional<double> base_mass_scale;
  std::optional<Eigen::Vector3d> base_com_offset;
  std::optional<double> encoder_noise, encoder_rate_noise, imu_angle_noise, imu_rate_noise;
  std::optional<double> odometry_position_noise, odometry_velocity_noise;
  std::optional<double> torque_noise, torque_bias;
  std::optional<int> actuation_latency_ticks;
};

// "sim" or "hardware"; throws std::invalid_argument naming the profile otherwise.
SimProfile simProfile(const std::string& name);
// The profile with the overrides applied (its name gains "+scenario" when any is set).
SimProfile applyOverrides(SimProfile profile, const SimProfileOverrides& overrides);

}  // namespace aimpc::sim
