// Reads a closed-loop scenario (sim::Scenario) from strict YAML; the keys, with units, are
// documented in config/scenarios/*.yaml. Sections of other tasks are unknown keys.
#pragma once

#include <string>

#include "aimpc/config/yaml_config.h"
#include "aimpc/sim/scenario.h"

namespace aimpc::config {

// Calls node.finish(); throws one ConfigError listing every error (ErrorCollector). `scene:` is
// a model name (models/truth/<name>.xml, which must exist), never a path: a path is an error
// pointing to the --scene-file option of aimpc run.
sim::Scenario readScenario(const YamlNode& node);
// The loop periods against the control timestep (the truth model's, ControllerConfig::
// control_period; 0.001 s for the shipped models), which the scenario file does not know:
// throws ConfigError at `file` naming loop.mpc_period and / or loop.log_period when one is not a
// whole multiple of control_period (within 1e-9 relative) or shorter than it;
// std::invalid_argument for a control_period that is not finite and > 0. Call it once the
// timestep is known, before anything runs.
void checkLoopTiming(const sim::Scenario& scenario, double control_period, const std::string& file);
// NAME -> <config>/scenarios/NAME.yaml; anything with a '/' or ending in .yaml is a path.
std::string scenarioPath(const std::string& name_or_file);

}  // namespace aimpc::config
