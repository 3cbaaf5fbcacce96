// Scenario files: the shipped interaction scenarios load; a scenario's `profile:` section changes
// the selected profile's mismatch and noise; the door's scene overrides are read; bad values
// are rejected naming the key path.
#include "aimpc/config/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "aimpc/config/mpc_settings.h"

namespace aimpc::config {
namespace {

std::string errorOf(const std::string& text) {
  try {
    readScenario(loadYamlString(text, "s.yaml").root());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

const char* kBase = R"(name: t
task: balance
duration: 1.0
initial: {shoulder_pitch: 0.3, elbow: 0.6, base_pitch: 0.0}
loop: {mpc_period: 0.005, mpc_latency: 0.0, log_period: 0.01, fall_tilt_deg: 30.0,
       offset_observer_gain: 0.0, settle_time: 0.0}
)";

TEST(Scenario, ShippedInteractionScenariosLoad) {
  for (const char* name : {"push", "door_light", "door_heavy", "lift"}) {
    const YamlDocument doc = loadYamlFile(scenarioPath(name));
    const sim::Scenario s = readScenario(doc.root());
    EXPECT_EQ(s.name, name);
  }
  const sim::Scenario heavy = readScenario(loadYamlFile(scenarioPath("door_heavy")).root());
  ASSERT_TRUE(heavy.door_overrides.box_mass.has_value());
  EXPECT_DOUBLE_EQ(*heavy.door_overrides.box_mass, 4.2);
  EXPECT_FALSE(heavy.door_overrides.leaf_mass.has_value());
}

TEST(Scenario, ProfileSectionOverridesTheSelectedProfile) {
  const std::string text = std::string(kBase) +
                           "profile: {base_mass_scale: 1.2, imu_angle_noise: 0.002, "
                           "actuation_latency_ticks: 3}\n";
  const sim::Scenario s = readScenario(loadYamlString(text, "s.yaml").root());
  const sim::SimProfile p = sim::applyOverrides(sim::simProfile("hardware"), s.profile_overrides);
  EXPECT_DOUBLE_EQ(p.base_mass_scale, 1.2);
  EXPECT_DOUBLE_EQ(p.imu_angle_noise, 0.002);
  EXPECT_EQ(p.actuation_latency_ticks, 3);
  EXPECT_DOUBLE_EQ(p.torque_bias, 0.1);  // kept from the hardware profile
  EXPECT_EQ(p.name, "hardware+scenario");
  const sim::SimProfile plain = sim::applyOverrides(sim::simProfile("sim"), {});
  EXPECT_EQ(plain.name, "sim");
}

TEST(Scenario, BadProfileValuesNameTheKey) {
  EXPECT_NE(errorOf(std::string(kBase) + "profile: {base_mass_scale: 7.0}\n")
                .find("profile.base_mass_scale"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kBase) + "profile: {actuation_latency_ticks: 1.5}\n")
                .find("must be an integer"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kBase) + "profile: {imu_noise: 0.1}\n").find("imu_noise"),
            std::string::npos);
}

TEST(Scenario, HandleHeightOfTheSceneAndOfTheTask) {
  const sim::Scenario nominal = readScenario(loadYamlFile(scenarioPath("door_light")).root());
  EXPECT_TRUE(std::isnan(nominal.door_handle_height)) << "the handle is at the gripper";
  EXPECT_FALSE(nominal.door_overrides.handle_height.has_value());
  EXPECT_DOUBLE_EQ(control::graspTime(nominal), 0.0);

  const YamlDocument set =
      loadYamlFile(scenarioPath("door_light"),
                   {"door.handle_height=0.9", "door.approach_time=1.5",
                    "door.scene.handle_height=0.92", "door.scene.handle_radius=0.8"});
  const sim::Scenario s = readScenario(set.root());
  EXPECT_DOUBLE_EQ(s.door_handle_height, 0.9);
  EXPECT_DOUBLE_EQ(s.door_approach_time, 1.5);
  ASSERT_TRUE(s.door_overrides.handle_height.has_value());
  EXPECT_DOUBLE_EQ(*s.door_overrides.handle_height, 0.92);
  EXPECT_DOUBLE_EQ(control::graspTime(s), 1.5);
  ASSERT_TRUE(s.door_overrides.handle_radius.has_value()) << "a door's radius, 0.8 m";
  EXPECT_DOUBLE_EQ(*s.door_overrides.handle_radius, 0.8);

  const auto error = [](const std::vector<std::string>& assignments) {
    try {
      readScenario(loadYamlFile(scenarioPath("door_light"), assignments).root());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_NE(error({"door.handle_height=5"}).find("door.handle_height"), std::string::npos);
  EXPECT_NE(error({"door.approach_time=0"}).find("door.approach_time"), std::string::npos);
  EXPECT_NE(error({"door.scene.handle_height=-1"}).find("door.scene.handle_height"),
            std::string::npos);
}

// Finding: `scene:` loaded any .xml on disk ("models/truth/" + scene + ".xml" with '..' in it).
// It names a model of models/truth; a path is refused, naming the --scene-file option.
TEST(Scenario, SceneIsAModelNameNotAPath) {
  for (const char* path : {"../../../tmp/door", "/etc/door", "sub/door", "..", "..\\door"}) {
    const std::string error = errorOf(std::string(kBase) + "scene: '" + path + "'\n");
    EXPECT_EQ(error.rfind("s.yaml:7: scene: must be a model name in models/truth", 0), 0u)
        << path << ": " << error;
    EXPECT_NE(error.find("--scene-file option of aimpc run"), std::string::npos) << error;
  }
  const std::string missing = errorOf(std::string(kBase) + "scene: no_such_scene\n");
  EXPECT_EQ(missing.rfind("s.yaml:7: scene: no model 'no_such_scene' in models/truth", 0), 0u)
      << missing;
  const sim::Scenario door =
      readScenario(loadYamlString(std::string(kBase) + "scene: door\n", "s.yaml").root());
  EXPECT_EQ(door.scene, "door");
  // Every shipped scenario loads, and names its scene (if any) as a model.
  for (const char* name : {"arm4_push", "arm4_reach", "balance", "door_heavy", "door_light",
                           "drive", "lift", "push", "reach"}) {
    const sim::Scenario s = readScenario(loadYamlFile(scenarioPath(name)).root());
    EXPECT_EQ(s.scene.find_first_of("/\\."), std::string::npos) << name << ": " << s.scene;
  }
}

// Finding: mpc_period 0.0055 was rounded to 6 ticks of the 1 ms timestep without a word. The
// scenario does not know the timestep; checkLoopTiming checks both loop periods against it.
TEST(Scenario, MpcPeriodMustBeAMultipleOfTheTimestep) {
  const auto error = [](double mpc_period, double log_period, double timestep) {
    sim::Scenario s;
    s.mpc_period = mpc_period;
    s.log_period = log_period;
    try {
      checkLoopTiming(s, timestep, "s.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_EQ(error(0.005, 0.01, 0.001), "<no error>");
  EXPECT_EQ(error(0.003, 0.007, 0.001), "<no error>");  // 2.9999999999999996 steps: rounding
  EXPECT_EQ(error(0.004, 0.01, 0.002), "<no error>");
  EXPECT_EQ(error(0.0055, 0.01, 0.001),
            "s.yaml: loop.mpc_period: must be a whole multiple of the control timestep 0.001 s "
            "(the truth model's), got 0.0055 s = 5.5 timesteps");
  EXPECT_EQ(error(0.005, 0.0105, 0.001),
            "s.yaml: loop.log_period: must be a whole multiple of the control timestep 0.001 s "
            "(the truth model's), got 0.0105 s = 10.5 timesteps");
  EXPECT_EQ(error(0.0005, 0.0105, 0.001),
            "s.yaml: loop.mpc_period: must be a whole multiple of the control timestep 0.001 s "
            "(the truth model's), got 0.0005 s = 0.5 timesteps\n"
            "s.yaml: loop.log_period: must be a whole multiple of the control timestep 0.001 s "
            "(the truth model's), got 0.0105 s = 10.5 timesteps");
  EXPECT_NE(error(0.005, 0.01, 0.002).find("loop.mpc_period"), std::string::npos);
  sim::Scenario s;
  EXPECT_THROW(checkLoopTiming(s, 0.0, "s.yaml"), std::invalid_argument);
  EXPECT_THROW(checkLoopTiming(s, std::nan(""), "s.yaml"), std::invalid_argument);
  // The shipped scenarios run on the shipped models' 1 ms step.
  for (const char* name : {"arm4_push", "arm4_reach", "balance", "door_heavy", "door_light",
                           "drive", "lift", "push", "reach"})
    EXPECT_NO_THROW(checkLoopTiming(readScenario(loadYamlFile(scenarioPath(name)).root()), 0.001,
                                    scenarioPath(name)))
        << name;
}

// A scenario file with several errors reports them all at once: the misspelled key first (with
// its suggestion), then the rest in file order.
TEST(Scenario, EveryErrorOfAScenarioIsReported) {
  const std::string text =
      "name: t\n"
      "task: balance\n"
      "durration: 1.0\n"
      "loop: {mpc_period: \"0.005\", mpc_latency: 0.0, log_period: 0.01, fall_tilt_deg: 120,\n"
      "       offset_observer_gain: 0.0, settle_time: 0.0}\n";
  EXPECT_EQ(errorOf(text),
            "s.yaml:3: durration: unknown key (did you mean 'duration'?)\n"
            "s.yaml:4: loop.mpc_period: expected a number, got the quoted string \"0.005\"\n"
            "s.yaml:4: loop.fall_tilt_deg: must be in (0, 90], got 120\n"
            "s.yaml: duration: missing key");
}

}  // namespace
}  // namespace aimpc::config
