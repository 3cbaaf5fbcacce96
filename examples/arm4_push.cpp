// The second shipped robot: a fixed-base 4-joint arm (models/robots/arm4.yaml) pushes a cart of
// unknown mass, damping and friction 0.15 m along a rail, with the interaction controller named
// on the command line. The WholeBodyController is driven from a plain MuJoCo loop; the code is
// the same as for the ballbot (open_door_mrac.cpp): only the robot description differs.
//
//   arm4_push [pd|miac|mrac]     exit 0 when the cart is within 1 cm of 0.15 m
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "aimpc/config/controller_settings.h"
#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/robot_spec.h"
#include "aimpc/config/scenario.h"
#include "aimpc/control/whole_body_controller.h"
#include "aimpc/sim/ballbot_state.h"
#include "aimpc/sim/episode.h"
#include "aimpc/sim/sensor_model.h"
#include "aimpc/sim/world.h"

using namespace aimpc;

int main(int argc, char** argv) try {
  const std::string law = argc > 1 ? argv[1] : "mrac";
  const sim::Scenario task =
      config::readScenario(config::loadYamlFile(config::scenarioPath("arm4_push")).root());
  const sim::RobotSpec robot = config::loadRobotSpec(task.robot);  // "arm4"
  const mpc::MpcSettings mpc =
      config::readMpcSettings(config::loadYamlFile(config::configDirectory() + "/mpc.yaml").root());
  auto controller_law = config::loadController(law, 0.001);
  control::ControllerConfig config = sim::controllerConfig(task, robot, mpc, controller_law);

  sim::installMujocoHandlers();
  sim::MjModelPtr m = sim::loadModel(sim::modelsDirectory() + "/truth/" + task.scene + ".xml");
  sim::MjDataPtr d = sim::makeData(m.get());
  config.control_period = m->opt.timestep;
  control::WholeBodyController controller(config);
  const model::RobotModel& planning = controller.robot();
  sim::BallbotTruthState(m.get(), planning).write(m.get(), d.get(), controller.startState());
  sim::SensorModel sensors(m.get(), planning, sim::simProfile("sim"), 1);
  sensors.reset(d.get());
  control::SensorReadings readings = sensors.makeReadings();
  Eigen::VectorXd applied = Eigen::VectorXd::Zero(planning.nu());
  const int grasp = mj_name2id(m.get(), mjOBJ_EQUALITY, "grasp");
  const int grasp_site = mj_name2id(m.get(), mjOBJ_SITE, robot.grasp_frame.c_str());
  const int cart = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "cart_slide")];

  const double dt = m->opt.timestep;
  const long steps = std::lround((task.settle_time + task.duration) / dt);
  for (long k = 0; k < steps; ++k) {
    sensors.sense(m.get(), d.get(), dt, applied, readings);
    const control::Command& command = controller.update(k * dt, readings);
    if (command.status == control::CommandStatus::kNonFinite) return 1;
    if (command.grasp && !m->eq_active[grasp])
      sim::connectAtCurrentPose(m.get(), d.get(), grasp, grasp_site);
    applied = command.torque;
    for (int i = 0; i < planning.nu(); ++i)
      d->ctrl[i] = applied[i];
    mj_step(m.get(), d.get());
  }
  const model::EnvironmentParameters& env = controller.diagnostics().environment;
  std::printf("%s: cart moved %.4f m (target %.2f); MPC model m %.2f kg, b %.2f N s/m\n",
              law.c_str(), d->qpos[cart], task.push_distance, env.mass, env.damping);
  return std::abs(d->qpos[cart] - task.push_distance) < 0.01 ? 0 : 1;
} catch (const std::exception& e) {
  std::fprintf(stderr, "arm4_push: %s\n", e.what());
  return 2;
}
