// Reads a robot description file (sim::RobotSpec, sim/robot_spec.h) from strict YAML. The keys,
// with units, are documented in models/robots/ballbot.yaml; model paths are relative to the
// file's folder.
#pragma once

#include <string>

#include "aimpc/config/yaml_config.h"
#include "aimpc/sim/robot_spec.h"

namespace aimpc::config {

// `file`: the path the node was loaded from (resolves the model paths). Calls node.finish().
sim::RobotSpec readRobotSpec(const YamlNode& node, const std::string& file);
// NAME -> <models>/robots/NAME.yaml; anything with a '/' or ending in .yaml is a path.
std::string robotPath(const std::string& name_or_file);
// loadYamlFile(robotPath(name_or_file)) and readRobotSpec.
sim::RobotSpec loadRobotSpec(const std::string& name_or_file);

}  // namespace aimpc::config
