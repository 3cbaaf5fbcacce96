// Reads a closed-loop scenario (sim::Scenario) from strict YAML; the keys, with units, are
// documented in config/scenarios/*.yaml. Sections of other tasks are unknown keys.
#pragma once

#include "aimpc/config/yaml_config.h"
#include "aimpc/sim/scenario.h"

namespace aimpc::config {

sim::Scenario readScenario(const YamlNode& node);  // calls node.finish()
// NAME -> <config>/scenarios/NAME.yaml; anything with a '/' or ending in .yaml is a path.
std::string scenarioPath(const std::string& name_or_file);

}  // namespace aimpc::config
