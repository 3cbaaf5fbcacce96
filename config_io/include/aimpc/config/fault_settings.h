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
// Also the `safety:` section: the supervisor's limits (control/safety_supervisor.h), each key
// optional with its default: enabled, max_policy_age [s], max_failed_updates, max_bad_reading_time
// [s], max_tilt_deg [deg], max_tilt_rate_deg_s [deg/s], max_force [N], force_time [s],
// max_force_peak [N], force_peak_time [s], max_saturation_time [s], max_gated_time [s],
// max_tracking_error [m], tracking_time [s].
#pragma once

#include <vector>

#include "aimpc/config/yaml_config.h"
#include "aimpc/sim/fault_injector.h"

namespace aimpc::config {

// The list at `key` of `node` (absent: none).
std::vector<sim::Fault> readFaults(const YamlNode& node, std::string_view key = "faults");
// The map at `key` of `node` (absent: the defaults).
control::SafetySettings readSafety(const YamlNode& node, std::string_view key = "safety");

}  // namespace aimpc::config
