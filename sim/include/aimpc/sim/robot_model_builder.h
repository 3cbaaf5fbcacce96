// Builds the core's RobotModel from the planning mjModel (models/planning/ballbot.xml), so that
// the rigid-body description has one source: the MJCF. Joints must be hinges or slides; bodies
// without joints are merged into the frame they move with; inertias are transformed exactly.
// The omniwheel map comes from the model's custom numerics aimpc_ball_radius, aimpc_ball_inertia,
// aimpc_wheel_radius, aimpc_wheel_zenith, aimpc_wheel_azimuth and the joints ball_x, ball_y,
// base_yaw, base_pitch, base_roll (checked: axes, ZYX order, slide armature = I_b / R_b^2).
// Actuators: "wheel_<i>" (gear 0 placeholders) become wheel inputs, joint motors joint inputs,
// each with its symmetric ctrlrange as limit. Any mismatch throws MujocoError naming it.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "aimpc/model/robot_model.h"

namespace aimpc::sim {

struct RobotModelOptions {
  std::vector<std::string> frames{"grasp"};  // sites exported as frames, by name
};

model::RobotModel buildRobotModel(const mjModel* m, const RobotModelOptions& options = {});

// Reads a custom numeric of `size` values; throws naming it when missing or of another size.
std::vector<double> customNumeric(const mjModel* m, const std::string& name, int size);

}  // namespace aimpc::sim
