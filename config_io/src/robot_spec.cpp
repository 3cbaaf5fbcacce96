#include "aimpc/config/robot_spec.h"

#include <filesystem>

#include "aimpc/sim/mujoco_handle.h"

namespace aimpc::config {

std::string robotPath(const std::string& s) {
  const bool is_path = s.find('/') != std::string::npos ||
                       (s.size() > 5 && s.compare(s.size() - 5, 5, ".yaml") == 0);
  return is_path ? s : sim::modelsDirectory() + "/robots/" + s + ".yaml";
}

sim::RobotSpec readRobotSpec(const YamlNode& node, const std::string& file) {
  namespace fs = std::filesystem;
  const ErrorCollector errors(node);
  sim::RobotSpec r;
  r.file = file;
  r.name = node.string("name");
  const fs::path dir = fs::absolute(fs::path(file)).parent_path();
  const auto model = [&](const char* key) {
    const int before = node.errorCount();
    const fs::path p = (dir / node.string(key)).lexically_normal();
    std::error_code error;
    if (node.errorCount() == before && !fs::is_regular_file(p, error))
      node.reject(key, "no such file: " + p.string());
    return p.string();
  };
  r.truth_model = model("truth_model");
  r.planning_model = model("planning_model");
  r.grasp_frame = node.string("grasp_frame");
  r.gripper_body = node.string("gripper_body");
  r.base_body = node.stringOr("base_body", "");
  r.wrist_servo = node.stringOr("wrist_servo", "");
  r.initial_pose.clear();
  if (node.has("initial_pose")) {
    const YamlNode pose = node.child("initial_pose");
    for (const std::string& dof : pose.keys())
      r.initial_pose[dof] = pose.number(dof, inRange(-10.0, 10.0));
  }
  node.finish();
  errors.check();
  return r;
}

sim::RobotSpec loadRobotSpec(const std::string& name_or_file) {
  const std::string file = robotPath(name_or_file);
  const YamlDocument doc = loadYamlFile(file);
  return readRobotSpec(doc.root(), file);
}

}  // namespace aimpc::config
