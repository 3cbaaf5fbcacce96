#include "aimpc/sim/sim_profile.h"

#include <stdexcept>

namespace aimpc::sim {

SimProfile simProfile(const std::string& name) {
  SimProfile p;
  p.name = name;
  if (name == "sim") return p;
  if (name != "hardware")
    throw std::invalid_argument("profile must be 'sim' or 'hardware', got '" + name + "'");
  p.base_mass_scale = 1.05;
  p.base_com_offset = Eigen::Vector3d(0.01, 0.0, 0.0);
  p.encoder_noise = 2e-4;
  p.encoder_rate_noise = 0.01;
  p.imu_angle_noise = 1e-3;
  p.imu_rate_noise = 5e-3;
  p.wheel_angle_noise = 6.8e-3;  // -> 5.0e-4 m ball position (sim_profile.h)
  p.wheel_rate_noise = 0.068;    // -> 5.0e-3 m/s ball velocity
  p.torque_noise = 0.05;
  p.torque_bias = 0.1;
  p.actuation_latency_ticks = 1;
  return p;
}

SimProfile applyOverrides(SimProfile p, const SimProfileOverrides& o) {
  bool any = false;
  const auto set = [&any](auto& field, const auto& value) {
    if (value) {
      field = *value;
      any = true;
    }
  };
  set(p.base_mass_scale, o.base_mass_scale);
  set(p.base_com_offset, o.base_com_offset);
  set(p.encoder_noise, o.encoder_noise);
  set(p.encoder_rate_noise, o.encoder_rate_noise);
  set(p.imu_angle_noise, o.imu_angle_noise);
  set(p.imu_rate_noise, o.imu_rate_noise);
  set(p.wheel_angle_noise, o.wheel_angle_noise);
  set(p.wheel_rate_noise, o.wheel_rate_noise);
  set(p.torque_noise, o.torque_noise);
  set(p.torque_bias, o.torque_bias);
  set(p.actuation_latency_ticks, o.actuation_latency_ticks);
  if (any) p.name += "+scenario";
  return p;
}

}  // namespace aimpc::sim
