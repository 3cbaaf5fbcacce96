// Opens the light door (paper IV.B) with MRAC: aimpc's WholeBodyController driven from a plain
// MuJoCo loop, as a robot's own control loop would drive it. No aimpc runner: this file owns the
// loop, steps MuJoCo, closes the gripper when the controller asks, and reads the door angle.
//
//   open_door_mrac [seconds]     exit 0 when the door reached 70 +- 2 deg
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "aimpc/config/controller_settings.h"
#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/robot_spec.h"
#include "aimpc/config/scenario.h"
#include "aimpc/control/whole_body_controller.h"
#include "aimpc/sim/ballbot_state.h"
#include "aimpc/sim/door_scene.h"
#include "aimpc/sim/episode.h"
#include "aimpc/sim/sensor_model.h"
#include "aimpc/sim/world.h"

using namespace aimpc;

int main(int argc, char** argv) try {
  // 1. The controller, from the shipped configuration files (installed under share/aimpc).
  const sim::Scenario task =
      config::readScenario(config::loadYamlFile(config::scenarioPath("door_light")).root());
  const sim::RobotSpec robot = config::loadRobotSpec("ballbot");
  const mpc::MpcSettings mpc =
      config::readMpcSettings(config::loadYamlFile(config::configDirectory() + "/mpc.yaml").root());
  auto mrac = config::loadController("mrac", 0.001);  // the filter's sample time: 1 ms
  control::ControllerConfig config = sim::controllerConfig(task, robot, mpc, mrac);

  // 2. Our world: the door scene in MuJoCo, with the robot at the controller's start state.
  sim::installMujocoHandlers();
  sim::MjModelPtr m = sim::loadModel(sim::doorModelPath());  // the light door as compiled
  sim::MjDataPtr d = sim::makeData(m.get());
  config.control_period = m->opt.timestep;
  control::WholeBodyController controller(config);
  const model::RobotModel& planning = controller.robot();
  sim::BallbotTruthState(m.get(), planning).write(m.get(), d.get(), controller.startState());

  // 3. Sensors: encoders, IMU and torque sensors without noise (profile "sim").
  sim::SensorModel sensors(m.get(), planning, sim::simProfile("sim"), 1);
  sensors.reset(d.get());
  control::SensorReadings readings = sensors.makeReadings();
  Eigen::VectorXd applied = Eigen::VectorXd::Zero(planning.nu());
  const int grasp = mj_name2id(m.get(), mjOBJ_EQUALITY, "grasp");
  const int grasp_site = mj_name2id(m.get(), mjOBJ_SITE, "grasp");
  const int wrist = mj_name2id(m.get(), mjOBJ_ACTUATOR, "wrist_servo");

  // 4. The loop: sense, update, act, step.
  const double dt = m->opt.timestep;
  const double seconds = argc > 1 ? std::atof(argv[1]) : task.settle_time + task.duration;
  const long steps = std::lround(seconds / dt);
  double angle_deg = 0.0;
  for (long k = 0; k < steps; ++k) {
    const double t = k * dt;
    sensors.sense(m.get(), d.get(), dt, applied, readings);
    const control::Command& command = controller.update(t, readings);
    if (command.status == control::CommandStatus::kNonFinite) {
      std::fprintf(stderr, "non-finite control at t = %.3f s\n", t);
      return 1;
    }
    if (command.grasp && !m->eq_active[grasp])  // the gripper closes on the handle
      sim::connectAtCurrentPose(m.get(), d.get(), grasp, grasp_site);
    applied = command.torque;
    for (int i = 0; i < planning.nu(); ++i)
      d->ctrl[i] = applied[i];
    d->ctrl[wrist] = 0.0;
    mj_step(m.get(), d.get());
    angle_deg = sim::doorTruth(m.get(), d.get()).angle * 180.0 / M_PI;
    if (k % 1000 == 0)
      std::printf("t = %4.1f s  mode %-8s  door %5.1f deg (EKF %5.1f deg)\n", t,
                  control::toString(command.mode), angle_deg,
                  controller.diagnostics().door_estimated * 180.0 / M_PI);
  }
  std::printf("door opened to %.2f deg (target %.1f)\n", angle_deg, task.door_target_deg);
  return std::abs(angle_deg - task.door_target_deg) < 2.0 ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "open_door_mrac: %s\n", e.what());
  return 2;
}
