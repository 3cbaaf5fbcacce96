// The run options of a shipped scenario (config/scenarios/NAME.yaml) on its robot, with the
// shipped MPC settings, a simulator profile and an interaction controller (pd, miac, mrac or
// none): what `aimpc run --scenario NAME --profile P --controller C --seed S` runs.
#pragma once

#include <string>

#include "aimpc/config/controller_settings.h"
#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/robot_spec.h"
#include "aimpc/config/scenario.h"
#include "aimpc/sim/episode.h"

namespace aimpc::testing {

inline sim::RunOptions shippedScenario(const std::string& scenario, const std::string& profile,
                                       const std::string& controller = "none", unsigned seed = 1) {
  sim::RunOptions o;
  o.scenario = config::readScenario(config::loadYamlFile(config::scenarioPath(scenario)).root());
  o.robot = config::loadRobotSpec(o.scenario.robot);
  o.mpc =
      config::readMpcSettings(config::loadYamlFile(config::configDirectory() + "/mpc.yaml").root());
  o.profile = sim::simProfile(profile);
  o.seed = seed;
  if (controller != "none") o.controller = config::loadController(controller, 0.001);
  return o;
}

}  // namespace aimpc::testing
