// Reads an interaction controller (interaction/interaction_controller.h) from its strict YAML
// file (config/controllers/{pd,miac,mrac}.yaml document every key with its unit).
#pragma once

#include <memory>

#include "aimpc/config/yaml_config.h"
#include "aimpc/interaction/interaction_controller.h"

namespace aimpc::config {

// control_period [s]: the filter's sample time. Calls node.finish().
std::unique_ptr<interaction::InteractionController> readController(const YamlNode& node,
                                                                   double control_period);
// pd | miac | mrac -> <config>/controllers/NAME.yaml; anything else is a path.
std::string controllerPath(const std::string& name_or_file);
// loadYamlFile(controllerPath(name_or_file)) and readController.
std::shared_ptr<interaction::InteractionController> loadController(const std::string& name_or_file,
                                                                   double control_period);

}  // namespace aimpc::config
