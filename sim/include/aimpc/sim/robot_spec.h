// A robot description file (issue 10: "bring your own robot"): the YAML beside a robot's MJCF
// pair that names what the code needs to find in it, read by config::readRobotSpec
// (models/robots/*.yaml; models/robots/ballbot.yaml documents every key). The defaults are the
// shipped ballbot's.
#pragma once

#include <map>
#include <string>

namespace aimpc::sim {

struct RobotSpec {
  std::string name = "ballbot";
  std::string file;            // the description file it was read from ("" = defaults)
  std::string truth_model;     // absolute path of the truth (simulation) MJCF
  std::string planning_model;  // absolute path of the planning MJCF (the controller's model)
  // The grasp point: a site of the truth model and the frame of the planning model (same name),
  // on the truth body `gripper_body` (where grasps connect and payloads are added).
  std::string grasp_frame = "grasp";
  std::string gripper_body = "gripper";
  // Truth body whose mass and COM the profile's mismatch changes ("" = none).
  std::string base_body = "base";
  // Truth position actuator held at 0 (a joint the planning model treats as rigid; "" = none).
  std::string wrist_servo = "wrist_servo";
  // Initial pose: planning dof name -> value [rad or m]; a scenario's `initial:` overrides it.
  std::map<std::string, double> initial_pose{
      {"shoulder_yaw", 0.0}, {"shoulder_pitch", 0.3}, {"elbow", 0.6}};
};

}  // namespace aimpc::sim
