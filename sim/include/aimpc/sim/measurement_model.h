// Turns the truth state into what the controller measures (sim_profile.h): the planning state
// x = (q, v) from joint encoders (arm), an IMU (base ZYX angles and their rates) and wheel
// odometry (ball position and velocity), and the measured actuator torques, each with the
// profile's Gaussian noise and bias from a seeded generator (deterministic per seed).
#pragma once

#include <random>

#include "aimpc/model/robot_model.h"
#include "aimpc/sim/sim_profile.h"

namespace aimpc::sim {

class MeasurementModel {
 public:
  MeasurementModel(const model::RobotModel& planning, const SimProfile& profile, unsigned seed);
  // x_measured = x_true + noise (no allocation).
  void measureState(const Eigen::Ref<const Eigen::VectorXd>& x_true,
                    Eigen::Ref<Eigen::VectorXd> x_measured);
  // tau_measured = tau_applied + bias + noise.
  void measureTorques(const Eigen::Ref<const Eigen::VectorXd>& tau_applied,
                      Eigen::Ref<Eigen::VectorXd> tau_measured);
  const Eigen::VectorXd& torqueBias() const { return bias_; }

 private:
  Eigen::VectorXd position_sigma_, velocity_sigma_, bias_;
  double torque_sigma_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace aimpc::sim
