// WholeBodyController (control/whole_body_controller.h) driven by a test's own loop over the
// simulated world (sim/world.h), as any robot's loop drives it: no allocation per tick after
// warm-up, the grasp follows the mode machine, an abort releases the object and the robot keeps
// balancing, the state estimator follows the truth on a 1 m drive, bad configurations name the
// culprit.
#include "aimpc/control/whole_body_controller.h"

#include <gtest/gtest.h>

#include <sstream>

#include "aimpc/config/controller_settings.h"
#include "aimpc/config/mpc_settings.h"
#include "aimpc/config/robot_spec.h"
#include "aimpc/config/scenario.h"
#include "aimpc/sim/episode.h"
#include "aimpc/sim/world.h"
#include "allocation_counter.h"

namespace aimpc::control {
namespace {

struct Case {
  sim::Scenario scenario;
  sim::RobotSpec robot = config::loadRobotSpec("ballbot");
  sim::SimProfile profile = sim::simProfile("sim");
  ControllerConfig config;
  Case(const std::string& name, const std::string& law) {
    scenario = config::readScenario(config::loadYamlFile(config::scenarioPath(name)).root());
    const mpc::MpcSettings mpc = config::readMpcSettings(
        config::loadYamlFile(config::configDirectory() + "/mpc.yaml").root());
    std::shared_ptr<interaction::InteractionController> c;
    if (law != "none") c = config::loadController(law, 1e-3);
    config = sim::controllerConfig(scenario, robot, mpc, c);
  }
};

// The plain loop: sense, update, act, step; `each` sees every tick.
template <class Each>
void runLoop(sim::World& world, WholeBodyController& controller, double seconds, Each each) {
  const double dt = world.timestep(), t0 = world.time();
  for (long k = 0; k * dt < seconds; ++k) {
    const double t = t0 + k * dt;
    const Command& command = controller.update(t, world.sense());
    each(t, command);
    world.act(command, t - controller.config().task.settle_time);
    ASSERT_EQ(world.step(), "");
  }
}

TEST(WholeBodyController, UpdateAllocatesNothingAfterWarmUpWithEveryController) {
  for (const char* law : {"pd", "miac", "mrac"}) {
    Case s("door_light", law);
    s.config.task.settle_time = 0.2;
    sim::World world(s.scenario, s.profile, s.robot, *s.config.robot,
                     initialState(*s.config.robot, s.config.task), 1);
    s.config.control_period = world.timestep();
    WholeBodyController controller(s.config);
    std::size_t allocations = 0;
    // warm-up: the settle phase, the grasp and 0.1 s of the door; then 0.3 s counted
    runLoop(world, controller, 0.6, [&](double t, const Command& c) {
      EXPECT_NE(c.status, CommandStatus::kNonFinite) << t;
    });
    {
      testing::AllocationScope scope;
      const double dt = world.timestep();
      for (int k = 0; k < 300; ++k) {
        const SensorReadings& r = world.sense();  // the world's own buffers
        const std::size_t before = scope.count();
        const Command& c = controller.update(0.6 + k * dt, r);
        allocations += scope.count() - before;
        world.act(c, 0.4 + k * dt);
        world.step();
      }
    }
    EXPECT_EQ(allocations, 0u) << law;
    EXPECT_EQ(controller.mode(), Mode::kInteract) << law;
  }
}

TEST(WholeBodyController, AbortReleasesTheGraspThenStopsAndTheRobotKeepsBalancing) {
  Case s("push", "miac");
  s.config.task.settle_time = 0.5;
  sim::World world(s.scenario, s.profile, s.robot, *s.config.robot,
                   initialState(*s.config.robot, s.config.task), 1);
  s.config.control_period = world.timestep();
  WholeBodyController controller(s.config);
  bool grasped = false, released = false;
  double max_tilt_after = 0.0;
  runLoop(world, controller, 1.5, [&](double t, const Command& c) {
    if (t < 0.5 - 1e-9) {
      EXPECT_EQ(c.mode, Mode::kBalance) << t;
    }
    if (c.mode == Mode::kInteract) grasped = true;
    if (std::abs(t - 1.0) < 1e-9) controller.abort();
    if (std::abs(t - 1.001) < 1e-9) {
      EXPECT_EQ(c.mode, Mode::kRelease);
      EXPECT_FALSE(c.grasp);
      released = c.mode == Mode::kRelease;
    }
    if (t > 1.0015) {
      EXPECT_EQ(c.mode, Mode::kStop) << t;
      EXPECT_FALSE(c.grasp);
    }
  });
  EXPECT_TRUE(grasped);
  EXPECT_TRUE(released);
  EXPECT_FALSE(world.grasped()) << "the world opened the grasp";
  // two more seconds in stop: it stays upright
  runLoop(world, controller, 2.0, [&](double, const Command& c) {
    EXPECT_EQ(c.status, CommandStatus::kOk);
    max_tilt_after = std::max(max_tilt_after, world.tiltDeg(world.truthState()));
  });
  EXPECT_LT(max_tilt_after, 10.0);
  EXPECT_EQ(controller.diagnostics().environment.damping, 0.0) << "interaction terms cleared";
}

TEST(WholeBodyController, EstimatorFollowsTheTruthOnAOneMetreDrive) {
  for (const char* profile : {"sim", "hardware"}) {
    sim::RunOptions o;
    o.scenario = config::readScenario(config::loadYamlFile(config::scenarioPath("drive")).root());
    o.mpc = config::readMpcSettings(
        config::loadYamlFile(config::configDirectory() + "/mpc.yaml").root());
    o.profile = sim::simProfile(profile);
    o.robot = config::loadRobotSpec("ballbot");
    std::ostringstream log, timing;
    const sim::RunSummary r = sim::runEpisode(o, log, timing);
    ASSERT_TRUE(r.succeeded()) << r.fault;
    EXPECT_GT(r.drift, 0.9) << "it drove";
    if (std::string(profile) == "sim") {  // the figures
      EXPECT_LT(r.estimate_ball_error, 0.01);
      EXPECT_LT(r.estimate_ball_rate_error, 0.02);
    } else {  // 0.5 mm and 5 mm/s noise per reading (sim_profile.h)
      EXPECT_LT(r.estimate_ball_error, 0.01);
      EXPECT_LT(r.estimate_ball_rate_error, 0.05);
    }
    EXPECT_GT(r.estimate_ball_error, 0.0) << "the metric was collected";
  }
}

std::string constructionError(const ControllerConfig& c) {
  try {
    WholeBodyController controller(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(WholeBodyController, BadConfigurationNamesTheCulprit) {
  Case s("balance", "none");
  ControllerConfig c = s.config;
  c.task.initial_pose["elbw"] = 0.3;
  EXPECT_NE(constructionError(c).find("'elbw'"), std::string::npos) << constructionError(c);
  c = s.config;
  c.task.mpc_period = 0.0055;
  EXPECT_NE(constructionError(c).find("not a whole multiple"), std::string::npos)
      << constructionError(c);
  c = s.config;
  c.grasp_frame = "hand";
  EXPECT_NE(constructionError(c).find("'hand'"), std::string::npos) << constructionError(c);
  c = s.config;
  c.robot.reset();
  EXPECT_NE(constructionError(c).find("no robot model"), std::string::npos);
}

TEST(WholeBodyController, NonFiniteReadingsKeepTheLastEstimateAndSaySo) {
  Case s("balance", "none");
  sim::World world(s.scenario, s.profile, s.robot, *s.config.robot,
                   initialState(*s.config.robot, s.config.task), 1);
  s.config.control_period = world.timestep();
  WholeBodyController controller(s.config);
  runLoop(world, controller, 0.1, [](double, const Command&) {});
  const Eigen::VectorXd before = controller.diagnostics().x;
  SensorReadings bad = world.sense();
  bad.wheel_rate[1] = std::numeric_limits<double>::quiet_NaN();
  const Command& c = controller.update(0.1, bad);
  EXPECT_EQ(c.status, CommandStatus::kBadReading);
  EXPECT_TRUE(c.torque.allFinite());
  EXPECT_EQ(controller.diagnostics().x, before);
}

}  // namespace
}  // namespace aimpc::control
