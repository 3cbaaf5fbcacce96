// Reads a scenario's `faults:` section (sim/fault_injector.h) from strict YAML: a list of maps,
// each with `kind`, `start` [s] (task time, >= 0) and `duration` [s] (> 0), and by kind:
//   sensor kinds (dropout_hold, dropout, nan, inf, spike, frozen, bias, noise): `channel`
//     (arm_encoders | wheel_encoders | imu | torque_sensors | force_sensor) and, for spike, bias
//     and noise, `magnitude` (the channel's unit: rad, rad/s, N m, N; noise: its std, >= 0);
//   push: `target` (base | gripper) and `force` [N, world] (3 numbers, each within +-2000);
//   weak_motor: `input` (an input name or all) and `scale` in [0, 1]; dead_motor: `input`;
//   saturation: `input` and `limit` [N m] >= 0;
//   mpc_stall, mpc_failure: nothing more.
// Keys that do not belong to the kind are unknown keys.
#pragma once

#include <vector>

#include "aimpc/config/yaml_config.h"
#include "aimpc/sim/fault_injector.h"

namespace aimpc::config {

// The list at `key` of `node` (absent: none).
std::vector<sim::Fault> readFaults(const YamlNode& node, std::string_view key = "faults");

}  // namespace aimpc::config
