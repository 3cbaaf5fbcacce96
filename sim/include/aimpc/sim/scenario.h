// A closed-loop scenario: the task the controller is given (control::TaskSettings) and the
// world it is done in (the truth scene and what only the simulator knows). Loaded from YAML by
// aimpc::config::readScenario (config/scenarios/*.yaml, where every key is documented with its
// unit).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "aimpc/control/task_settings.h"
#include "aimpc/sim/door_scene.h"
#include "aimpc/sim/fault_injector.h"
#include "aimpc/sim/sim_profile.h"

namespace aimpc::sim {

using control::TaskType;

struct Scenario : control::TaskSettings {
  std::string name = "balance";
  // The robot description (NAME = models/robots/NAME.yaml, or a file); `aimpc run --robot`
  // overrides it.
  std::string robot = "ballbot";
  // The truth scene: models/truth/<scene>.xml ("" = the robot description's truth model). A
  // scene holds the robot and the object (a cart, a door) and the "grasp" connect equality that
  // the world activates when the controller closes the gripper.
  std::string scene;
  DoorSceneParameters door_overrides;  // door: changes to the truth door (door_scene.h)
  double log_period = 0.01;            // [s] between log.csv rows
  double fall_tilt_deg = 30.0;         // [deg] a true tilt beyond this is a fall (ends the run)
  // A force the truth world applies at the grasp point from disturbance_start on (world frame,
  // [N]); the controller is not told. Used to check the force estimate (optional in YAML).
  Eigen::Vector3d disturbance_force = Eigen::Vector3d::Zero();
  double disturbance_start = 0.0;  // [s] task time
  // Changes to the selected profile's mismatch and noise (optional `profile:` section).
  SimProfileOverrides profile_overrides;
  // A payload rigidly held at the grasp point in the truth model only [kg] (unknown to the
  // controller): grasped with the gripper for a task that grasps, there from t = 0 otherwise.
  double payload_mass = 0.0;
  // Faults the world injects (optional `faults:` list; fault_injector.h). The controller is not
  // told.
  std::vector<Fault> faults;
  // The controller's safety supervisor limits (optional `safety:` section; safety_supervisor.h).
  control::SafetySettings safety;
};

}  // namespace aimpc::sim
